#pragma once
// MP4 encoding through the ffmpeg executable (Debian package ffmpeg): no video library is
// linked; the frames already on disk are the input.
#include <filesystem>
#include <string>

namespace jz::cli {

/// Full path of the ffmpeg executable on PATH; throws jz::Error(Environment, exit 3) with what to install
/// when there is none.
std::filesystem::path findFfmpeg();

/// Encodes pattern (printf-style, e.g. DIR/frame_%05d.png, numbered from 1) frames 1..frames
/// at fps into out (H.264, yuv420p), atomically: ffmpeg writes a temporary beside out, which
/// is renamed on success and removed on failure or interruption. Throws jz::Error(IoError).
void encodeMp4(const std::filesystem::path& ffmpeg, const std::string& pattern, int frames,
               double fps, const std::filesystem::path& out);

}  // namespace jz::cli

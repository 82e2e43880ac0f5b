#pragma once
// PNG writing (stb_image_write). Atomic: written to a temporary beside the target, then renamed.
#include <cstdint>
#include <filesystem>
#include <vector>

namespace jz::io {

/// Write an RGBA8 image (rows from the top, tightly packed). Throws jz::Error(IoError).
void writePng(const std::filesystem::path& path, int width, int height,
              const std::vector<std::uint8_t>& rgba);

/// The same through zlib at compressionLevel (0..9), for frame sequences: stb's encoder
/// (above) tries five row filters per row and costs 120-290 ms for a 1280x720 render; this
/// writes unfiltered rows, RGB when every alpha is 255, and at level 1 costs about 20 ms for
/// a file no larger (bench/bench_animate).
void writePng(const std::filesystem::path& path, int width, int height,
              const std::vector<std::uint8_t>& rgba, int compressionLevel);

/// Read a PNG as RGBA8 (for tests comparing renders). Throws jz::Error(IoError).
std::vector<std::uint8_t> readPng(const std::filesystem::path& path, int* width, int* height);

}  // namespace jz::io

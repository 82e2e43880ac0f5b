#pragma once
// PNG writing (stb_image_write). Atomic: written to a temporary beside the target, then renamed.
#include <cstdint>
#include <filesystem>
#include <vector>

namespace jz::io {

/// Write an RGBA8 image (rows from the top, tightly packed). Throws jz::Error(IoError).
void writePng(const std::filesystem::path& path, int width, int height,
              const std::vector<std::uint8_t>& rgba);

/// Read a PNG as RGBA8 (for tests comparing renders). Throws jz::Error(IoError).
std::vector<std::uint8_t> readPng(const std::filesystem::path& path, int* width, int* height);

}  // namespace jz::io

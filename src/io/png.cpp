#include "io/png.h"

#define STB_IMAGE_WRITE_IMPLEMENTATION
#define STB_IMAGE_IMPLEMENTATION
#define STBI_ONLY_PNG
#include <stb_image.h>
#include <stb_image_write.h>

#include "core/error.h"
#include "io/atomic_file.h"

namespace jz::io {

void writePng(const std::filesystem::path& path, int width, int height,
              const std::vector<std::uint8_t>& rgba) {
  if (width <= 0 || height <= 0 || rgba.size() != std::size_t(width) * height * 4)
    throw Error(ErrorCode::InvalidArgument, path.string() + ": image size does not match data");
  writeAtomically(path, [&](const std::filesystem::path& tmp) {
    if (!stbi_write_png(tmp.c_str(), width, height, 4, rgba.data(), width * 4))
      throw Error(ErrorCode::IoError, path.string() + ": cannot write PNG");
  });
}

std::vector<std::uint8_t> readPng(const std::filesystem::path& path, int* width, int* height) {
  int w = 0, h = 0, n = 0;
  unsigned char* data = stbi_load(path.c_str(), &w, &h, &n, 4);
  if (!data)
    throw Error(ErrorCode::IoError, path.string() + ": cannot read PNG (" +
                                        std::string(stbi_failure_reason()) + ")");
  std::vector<std::uint8_t> out(data, data + std::size_t(w) * h * 4);
  stbi_image_free(data);
  if (width) *width = w;
  if (height) *height = h;
  return out;
}

}  // namespace jz::io

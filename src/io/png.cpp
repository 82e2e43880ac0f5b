#include "io/png.h"

#define STB_IMAGE_WRITE_IMPLEMENTATION
#define STB_IMAGE_IMPLEMENTATION
#define STBI_ONLY_PNG
#include <stb_image.h>
#include <stb_image_write.h>

#include <zlib.h>

#include <algorithm>
#include <cstdio>
#include <string>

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

namespace {

void put32(std::string& out, std::uint32_t v) {
  for (int s = 24; s >= 0; s -= 8) out.push_back(char((v >> s) & 0xFF));
}

// A PNG chunk: length, type, data, CRC of type + data (PNG spec §5.3).
void chunk(std::string& out, const char* type, const std::uint8_t* data, std::size_t size) {
  put32(out, std::uint32_t(size));
  const std::size_t start = out.size();
  out.append(type, 4);
  if (size > 0) out.append(reinterpret_cast<const char*>(data), size);
  const uLong crc = crc32(0L, reinterpret_cast<const Bytef*>(out.data() + start), uInt(size + 4));
  put32(out, std::uint32_t(crc));
}

}  // namespace

void writePng(const std::filesystem::path& path, int width, int height,
              const std::vector<std::uint8_t>& rgba, int compressionLevel) {
  if (width <= 0 || height <= 0 || rgba.size() != std::size_t(width) * height * 4)
    throw Error(ErrorCode::InvalidArgument, path.string() + ": image size does not match data");
  if (compressionLevel < 0 || compressionLevel > 9)
    throw Error(ErrorCode::InvalidArgument, path.string() + ": PNG compression level must be in 0..9");
  bool opaque = true;
  for (std::size_t i = 3; i < rgba.size() && opaque; i += 4) opaque = rgba[i] == 255;
  const std::size_t channels = opaque ? 3 : 4, w = std::size_t(width), h = std::size_t(height);
  // Scanlines with filter type 0 (none) in front of each row.
  std::vector<std::uint8_t> raw(h * (1 + w * channels));
  for (std::size_t y = 0; y < h; ++y) {
    std::uint8_t* row = raw.data() + y * (1 + w * channels);
    row[0] = 0;
    const std::uint8_t* src = rgba.data() + y * w * 4;
    if (!opaque) std::copy(src, src + w * 4, row + 1);
    else
      for (std::size_t x = 0; x < w; ++x)
        for (int c = 0; c < 3; ++c) row[1 + 3 * x + c] = src[4 * x + c];
  }
  uLongf zsize = compressBound(uLong(raw.size()));
  std::vector<std::uint8_t> z(zsize);
  if (compress2(z.data(), &zsize, raw.data(), uLong(raw.size()), compressionLevel) != Z_OK)
    throw Error(ErrorCode::IoError, path.string() + ": cannot compress PNG data");
  std::string png("\x89PNG\r\n\x1a\n", 8);
  std::uint8_t ihdr[13] = {};
  for (int k = 0; k < 4; ++k) {
    ihdr[k] = std::uint8_t(std::uint32_t(width) >> (24 - 8 * k));
    ihdr[4 + k] = std::uint8_t(std::uint32_t(height) >> (24 - 8 * k));
  }
  ihdr[8] = 8;                    // bits per channel
  ihdr[9] = opaque ? 2 : 6;       // colour type: RGB or RGBA
  chunk(png, "IHDR", ihdr, sizeof ihdr);
  chunk(png, "IDAT", z.data(), zsize);
  chunk(png, "IEND", nullptr, 0);
  writeAtomically(path, [&](const std::filesystem::path& tmp) {
    std::FILE* f = std::fopen(tmp.c_str(), "wb");
    if (!f) throw Error(ErrorCode::IoError, path.string() + ": cannot write PNG");
    const bool ok = std::fwrite(png.data(), 1, png.size(), f) == png.size();
    if (std::fclose(f) != 0 || !ok) throw Error(ErrorCode::IoError, path.string() + ": cannot write PNG");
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

#pragma once
// One rendered frame read back to the host: no Vulkan types, so reverse projection and the
// tests can use it without the GPU headers.
#include <cstddef>
#include <cstdint>
#include <vector>

namespace jz::render {

inline constexpr std::uint32_t kBackgroundId = 0xFFFFFFFFu;

struct Frame {
  int width = 0;
  int height = 0;
  std::vector<std::uint8_t> rgba;         // sRGB RGBA8, rows from the top, tightly packed
  std::vector<float> depth;               // depth-buffer value in [0, 1]; 1.0 = background
  std::vector<std::uint32_t> triangleId;  // face index into the soup; kBackgroundId = none

  [[nodiscard]] std::size_t index(int col, int row) const {
    return std::size_t(row) * std::size_t(width) + std::size_t(col);
  }
  [[nodiscard]] bool contains(int col, int row) const {
    return col >= 0 && row >= 0 && col < width && row < height;
  }
};

}  // namespace jz::render

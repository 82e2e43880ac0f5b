#include "render/silhouette_outline.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

#include "core/error.h"

namespace jz::render {

void drawSilhouetteOutline(Frame& frame, float widthPx, const glm::vec3& colour) {
  const std::size_t n = std::size_t(frame.width) * std::size_t(frame.height);
  if (frame.triangleId.size() != n || frame.rgba.size() != 4 * n)
    throw Error(ErrorCode::InvalidArgument, "silhouette outline: the frame needs colour and triangle IDs");
  // The border runs between the centres of two 4-neighbours of different class, half a pixel
  // from each. A pixel is in the band when the nearest pixel of the other class is closer than
  // widthPx / 2 + 0.5; that nearest pixel always has a 4-neighbour of this pixel's class (the
  // step from it towards this pixel), so stamping a disk around every border pixel finds all.
  const double reach = 0.5 * double(widthPx) + 0.5;
  const int r = int(std::ceil(reach));
  const int w = frame.width, h = frame.height;
  auto model = [&](int col, int row) { return frame.triangleId[frame.index(col, row)] != kBackgroundId; };
  std::vector<std::uint8_t> mark(n, 0);
  for (int row = 0; row < h; ++row)
    for (int col = 0; col < w; ++col) {
      const bool m = model(col, row);
      const bool border = (col + 1 < w && model(col + 1, row) != m) || (col > 0 && model(col - 1, row) != m) ||
                          (row + 1 < h && model(col, row + 1) != m) || (row > 0 && model(col, row - 1) != m);
      if (!border) continue;
      for (int dr = -r; dr <= r; ++dr)
        for (int dc = -r; dc <= r; ++dc) {
          const int c = col + dc, q = row + dr;
          if (c < 0 || q < 0 || c >= w || q >= h || model(c, q) == m) continue;
          if (std::sqrt(double(dr * dr + dc * dc)) < reach) mark[frame.index(c, q)] = 1;
        }
    }
  auto byte = [](float v) { return std::uint8_t(std::lround(std::clamp(v, 0.0f, 1.0f) * 255.0f)); };
  const std::uint8_t rgb[3] = {byte(colour.x), byte(colour.y), byte(colour.z)};
  for (std::size_t i = 0; i < n; ++i)
    if (mark[i]) {
      frame.rgba[4 * i] = rgb[0];
      frame.rgba[4 * i + 1] = rgb[1];
      frame.rgba[4 * i + 2] = rgb[2];
      frame.rgba[4 * i + 3] = 255;
    }
}

}  // namespace jz::render

#include "app/screen_rect.h"

#include <algorithm>
#include <cmath>

namespace jz::app {

PixelRect screenRectOf(const TriangleSoup& soup, const Camera& camera, int margin) {
  if (soup.positions.empty() || soup.triangles.empty()) return {};
  const PixelRect all{0, 0, camera.width, camera.height};
  const Mat4 vp = camera.viewProjection();
  double x0 = 1e300, y0 = 1e300, x1 = -1e300, y1 = -1e300;
  for (const glm::vec3& p : soup.positions) {
    const Vec4 h = vp * Vec4(Vec3(p), 1.0);
    if (!(h.w > 1e-12)) return all;
    // Camera::project's pixel coordinates (pixel centres at integers + 0.5 from the edge).
    const double x = (h.x / h.w + 1.0) * 0.5 * camera.width, y = (h.y / h.w + 1.0) * 0.5 * camera.height;
    x0 = std::min(x0, x), x1 = std::max(x1, x), y0 = std::min(y0, y), y1 = std::max(y1, y);
  }
  const int a = std::max(0, int(std::floor(x0)) - margin), b = std::max(0, int(std::floor(y0)) - margin);
  const int c = std::min(camera.width, int(std::ceil(x1)) + margin);
  const int d = std::min(camera.height, int(std::ceil(y1)) + margin);
  if (c <= a || d <= b) return {};
  return {a, b, c - a, d - b};
}

}  // namespace jz::app

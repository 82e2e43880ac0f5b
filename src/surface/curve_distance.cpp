#include "surface/curve_distance.h"

#include <algorithm>
#include <limits>

#include "core/error.h"
#include "surface/segment_triangle_distance.h"
#include "surface/triangle_geometry.h"

namespace jz::surface {

std::vector<float> faceCurveDistances(const TriangleSoup& soup, const std::vector<Vec3>& points) {
  JZ_ASSERT(!points.empty(), "a curve needs at least one point");
  std::vector<float> out(soup.faceCount());
  for (std::size_t f = 0; f < soup.faceCount(); ++f) {
    const auto& t = soup.triangles[f];
    const Vec3 a(soup.positions[t[0]]), b(soup.positions[t[1]]), c(soup.positions[t[2]]);
    double best = std::numeric_limits<double>::max();
    if (points.size() == 1) best = pointTriangleDistance(points[0], a, b, c);
    for (std::size_t s = 0; s + 1 < points.size(); ++s)
      best = std::min(best, segmentTriangleDistance(points[s], points[s + 1], a, b, c));
    out[f] = float(best);
  }
  return out;
}

}  // namespace jz::surface

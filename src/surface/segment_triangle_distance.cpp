#include "surface/segment_triangle_distance.h"

#include <algorithm>
#include <cmath>

#include "surface/triangle_geometry.h"

namespace jz::surface {

double segmentSegmentDistance(const Vec3& p0, const Vec3& p1, const Vec3& q0, const Vec3& q1) {
  const Vec3 d1 = p1 - p0, d2 = q1 - q0, r = p0 - q0;
  const double a = glm::dot(d1, d1), e = glm::dot(d2, d2), f = glm::dot(d2, r);
  double s = 0, t = 0;
  constexpr double eps = 1e-300;
  if (a <= eps && e <= eps) return glm::length(r);
  if (a <= eps) {
    t = std::clamp(f / e, 0.0, 1.0);
  } else {
    const double c = glm::dot(d1, r);
    if (e <= eps) {
      s = std::clamp(-c / a, 0.0, 1.0);
    } else {
      const double b = glm::dot(d1, d2), denom = a * e - b * b;
      s = denom > 0 ? std::clamp((b * f - c * e) / denom, 0.0, 1.0) : 0.0;
      t = (b * s + f) / e;
      if (t < 0) {
        t = 0;
        s = std::clamp(-c / a, 0.0, 1.0);
      } else if (t > 1) {
        t = 1;
        s = std::clamp((b - c) / a, 0.0, 1.0);
      }
    }
  }
  return glm::length((p0 + s * d1) - (q0 + t * d2));
}

double segmentTriangleDistance(const Vec3& p0, const Vec3& p1, const Vec3& a, const Vec3& b,
                               const Vec3& c) {
  const Vec3 d = p1 - p0;
  const double len = glm::length(d);
  if (len > 0)
    if (const auto hit = intersectRayTriangle(p0, d / len, a, b, c); hit && hit->t >= 0 && hit->t <= len)
      return 0.0;
  double best = std::min(pointTriangleDistance(p0, a, b, c), pointTriangleDistance(p1, a, b, c));
  best = std::min(best, segmentSegmentDistance(p0, p1, a, b));
  best = std::min(best, segmentSegmentDistance(p0, p1, b, c));
  best = std::min(best, segmentSegmentDistance(p0, p1, c, a));
  return best;
}

}  // namespace jz::surface

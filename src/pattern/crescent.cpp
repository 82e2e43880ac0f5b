#include "pattern/crescent.h"

#include <cmath>

#include "core/error.h"
#include "pattern/spline.h"

namespace jz::pattern {

geom2::Loop crescent(const CrescentParams& p, double tol) {
  JZ_ASSERT(p.length > 0 && p.width > 0 && p.height >= 0, "crescent needs l_cs > 0, l_w > 0");
  const double half = 0.5 * p.length;
  const double hiAmp = p.height + 0.5 * p.width, loAmp = p.height - 0.5 * p.width;
  auto upper = [&](double x) { return Vec2(x, hiAmp * crescentProfile(x / half)); };
  auto lower = [&](double x) { return Vec2(x, loAmp * crescentProfile(x / half)); };
  // Counter-clockwise: along the lower curve from p1 to p2, back along the upper from p2 to p1.
  // The horns are the exact points (±l/2, 0), shared by both curves.
  geom2::Loop loop = sampleCurve(lower, -half, half, tol);
  const std::vector<Vec2> up = sampleCurve(upper, half, -half, tol);
  loop.front() = Vec2(-half, 0.0);
  loop.back() = Vec2(half, 0.0);
  loop.insert(loop.end(), up.begin() + 1, up.end() - 1);
  return loop;
}

double crescentArea(const CrescentParams& p) { return 0.625 * p.width * p.length; }

geom2::Loop placeOnSegment(const geom2::Loop& local, const Vec2& a, const Vec2& b) {
  const Vec2 d = b - a;
  const double angle = std::atan2(d.y, d.x);
  const Vec2 mid = 0.5 * (a + b);
  geom2::Loop out;
  out.reserve(local.size());
  for (const Vec2& v : local) out.push_back(mid + rotate2(v, angle));
  return out;
}

geom2::Loop crescentOnSegment(const Vec2& a, const Vec2& b, double height, double width,
                              double tol) {
  const double l = glm::length(b - a);
  const geom2::Loop local = crescent({l, height, width}, tol);
  geom2::Loop loop = placeOnSegment(local, a, b);
  // Keep the horns bit-exact at a and b (the rotation may round them).
  for (std::size_t i = 0; i < local.size(); ++i) {
    if (local[i] == Vec2(-0.5 * l, 0.0)) loop[i] = a;
    if (local[i] == Vec2(0.5 * l, 0.0)) loop[i] = b;
  }
  return loop;
}

}  // namespace jz::pattern

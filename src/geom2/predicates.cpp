#include "geom2/predicates.h"

#include <algorithm>
#include <limits>

namespace jz::geom2 {

int orientation(const Vec2& a, const Vec2& b, const Vec2& c, double eps) {
  const double v = cross2(b - a, c - a);
  return v > eps ? 1 : (v < -eps ? -1 : 0);
}

namespace {
// p, collinear with ab, lies on the closed segment: inside its bounding box.
bool inBox(const Vec2& a, const Vec2& b, const Vec2& p) {
  return std::min(a.x, b.x) <= p.x && p.x <= std::max(a.x, b.x) && std::min(a.y, b.y) <= p.y &&
         p.y <= std::max(a.y, b.y);
}
}  // namespace

bool segmentsIntersect(const Vec2& a, const Vec2& b, const Vec2& c, const Vec2& d, double eps) {
  const int o1 = orientation(a, b, c, eps), o2 = orientation(a, b, d, eps);
  const int o3 = orientation(c, d, a, eps), o4 = orientation(c, d, b, eps);
  if (o1 * o2 < 0 && o3 * o4 < 0) return true;
  return (o1 == 0 && inBox(a, b, c)) || (o2 == 0 && inBox(a, b, d)) || (o3 == 0 && inBox(c, d, a)) ||
         (o4 == 0 && inBox(c, d, b));
}

bool segmentsCrossProperly(const Vec2& a, const Vec2& b, const Vec2& c, const Vec2& d) {
  return orientation(a, b, c) * orientation(a, b, d) < 0 && orientation(c, d, a) * orientation(c, d, b) < 0;
}

Vec2 closestPointOnSegment(const Vec2& p, const Vec2& a, const Vec2& b) {
  const Vec2 ab = b - a;
  const double len2 = glm::dot(ab, ab);
  const double t = len2 > 0 ? std::clamp(glm::dot(p - a, ab) / len2, 0.0, 1.0) : 0.0;
  return a + t * ab;
}

double pointSegmentDistance(const Vec2& p, const Vec2& a, const Vec2& b) {
  return glm::length(p - closestPointOnSegment(p, a, b));
}

double segmentSegmentDistance(const Vec2& a, const Vec2& b, const Vec2& c, const Vec2& d, Vec2& p, Vec2& q) {
  if (segmentsCrossProperly(a, b, c, d)) {
    const double d3 = cross2(d - c, a - c), d4 = cross2(d - c, b - c);
    p = q = a + d3 / (d3 - d4) * (b - a);
    return 0.0;
  }
  // Otherwise the closest pair has an end of one segment in it.
  double best = std::numeric_limits<double>::max();
  auto consider = [&](const Vec2& x, const Vec2& y) {
    const double dist = glm::length(x - y);
    if (dist < best) best = dist, p = x, q = y;
  };
  consider(a, closestPointOnSegment(a, c, d));
  consider(b, closestPointOnSegment(b, c, d));
  consider(closestPointOnSegment(c, a, b), c);
  consider(closestPointOnSegment(d, a, b), d);
  return best;
}

}  // namespace jz::geom2

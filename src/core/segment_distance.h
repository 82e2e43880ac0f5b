#pragma once
// Distance from a point to a segment in 3D (the 2D one, with the segment predicates, is
// geom2::pointSegmentDistance).
#include <algorithm>

#include "core/math.h"

namespace jz {

/// Distance from p to segment ab (a degenerate segment: the distance to a).
inline double pointSegmentDistance(const Vec3& p, const Vec3& a, const Vec3& b) {
  const Vec3 e = b - a;
  const double l2 = glm::dot(e, e);
  const double t = l2 > 0 ? std::clamp(glm::dot(p - a, e) / l2, 0.0, 1.0) : 0.0;
  return glm::length(p - (a + t * e));
}

}  // namespace jz

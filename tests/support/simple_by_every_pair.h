// geom2::isSimple as it was first written: every pair of non-adjacent edges, with the same
// tolerance. The reference the sweep in geom2/polygon.cpp is tested against
// (test_geom2_predicates) and the baseline it is measured against (bench_pattern).
#pragma once

#include <algorithm>

#include "geom2/polygon.h"
#include "geom2/predicates.h"

namespace jz::test {

inline bool simpleByEveryPair(const geom2::Loop& loop) {
  const std::size_t n = loop.size();
  if (n < 3) return false;
  const geom2::Box2 box = geom2::bounds(loop);
  const double scale = std::max(box.hi.x - box.lo.x, box.hi.y - box.lo.y);
  if (!(scale > 0)) return false;
  const double eps = 1e-14 * scale * scale;
  for (std::size_t i = 0; i < n; ++i)
    if (glm::length(loop[(i + 1) % n] - loop[i]) <= 1e-12 * scale) return false;
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t j = i + 2; j < n; ++j) {
      if (i == 0 && j == n - 1) continue;
      if (geom2::segmentsIntersect(loop[i], loop[(i + 1) % n], loop[j], loop[(j + 1) % n], eps)) return false;
    }
  return true;
}

}  // namespace jz::test

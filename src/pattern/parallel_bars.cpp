#include "pattern/parallel_bars.h"

#include "pattern/spline.h"

namespace jz::pattern {

std::vector<Bar> parallelBars(const ParallelBars& t, const std::vector<Vec2>& centralLine) {
  std::vector<Bar> bars;
  const double half = 0.5 * t.length;
  auto addBar = [&](const Vec2& c, const Vec2& tangent) {
    const Vec2 dir = rotate2(tangent, t.angle);
    // The bar runs from a to b with the crescent bulging to its left; with θ = 90° the left of
    // a -> b is the central line's forward direction.
    bars.push_back({c + half * dir, c - half * dir});
  };
  if (centralLine.size() < 2) {
    for (int k = 0; k < t.count; ++k)
      addBar(Vec2((k - 0.5 * (t.count - 1)) * t.spacing, 0.0), Vec2(1, 0));
    return bars;
  }
  const NaturalSpline2 line(centralLine);
  const double mid = 0.5 * line.paramLength();
  for (int k = 0; k < t.count; ++k) {
    const double u = mid + (k - 0.5 * (t.count - 1)) * t.spacing;
    if (u < 0 || u > line.paramLength()) continue;
    addBar(line.at(u), line.tangent(u));
  }
  return bars;
}

}  // namespace jz::pattern

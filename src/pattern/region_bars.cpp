#include "pattern/region_bars.h"

#include <algorithm>
#include <cmath>

namespace jz::pattern {

std::vector<Bar> regionBarIntervals(const RegionBars& t, const geom2::Loop& region,
                                    std::vector<int>* barIndex) {
  // Work in the bars' frame: x along the bars, y across.
  std::vector<Vec2> local;
  local.reserve(region.size());
  for (const Vec2& v : region) local.push_back(rotate2(v, -t.angle));
  const geom2::Box2 box = geom2::bounds(local);
  std::vector<Bar> out;
  const int j0 = int(std::ceil(box.lo.y / t.spacing)), j1 = int(std::floor(box.hi.y / t.spacing));
  for (int j = j0; j <= j1; ++j) {
    const double y = j * t.spacing;
    std::vector<double> xs;
    for (std::size_t i = 0, n = local.size(); i < n; ++i) {
      const Vec2 &a = local[i], &b = local[(i + 1) % n];
      if ((a.y > y) != (b.y > y)) xs.push_back(a.x + (y - a.y) * (b.x - a.x) / (b.y - a.y));
    }
    std::sort(xs.begin(), xs.end());
    for (std::size_t k = 0; k + 1 < xs.size(); k += 2) {
      out.push_back({rotate2(Vec2(xs[k], y), t.angle), rotate2(Vec2(xs[k + 1], y), t.angle)});
      if (barIndex) barIndex->push_back(j);
    }
  }
  return out;
}

std::vector<Bar> regionCrescentSlots(const RegionBars& t, const geom2::Loop& region) {
  std::vector<int> index;
  const std::vector<Bar> intervals = regionBarIntervals(t, region, &index);
  std::vector<Bar> slots;
  const Vec2 dir = rotate2(Vec2(1, 0), t.angle);
  for (std::size_t i = 0; i < intervals.size(); ++i) {
    const double x0 = glm::dot(intervals[i].a, dir), x1 = glm::dot(intervals[i].b, dir);
    const Vec2 across = intervals[i].a - x0 * dir;  // the bar's offset from the origin
    const double phase = (index[i] % 2 != 0) ? 0.5 * t.step : 0.0;
    const long k0 = long(std::ceil((x0 - phase) / t.step));
    const long k1 = long(std::floor((x1 - phase) / t.step)) - 1;
    for (long k = k0; k <= k1; ++k) {
      const double s0 = phase + double(k) * t.step + 0.5 * t.gap;
      const double s1 = phase + double(k + 1) * t.step - 0.5 * t.gap;
      slots.push_back({across + s0 * dir, across + s1 * dir});
    }
  }
  return slots;
}

bool loopInside(const geom2::Loop& loop, const geom2::Loop& region) {
  for (const Vec2& v : loop)
    if (!geom2::contains(region, v)) return false;
  for (const Vec2& v : region)
    if (geom2::contains(loop, v)) return false;
  return true;
}

}  // namespace jz::pattern

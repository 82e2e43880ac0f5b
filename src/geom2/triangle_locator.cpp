#include "geom2/triangle_locator.h"

#include <algorithm>
#include <cmath>

namespace jz::geom2 {

TriangleLocator::TriangleLocator(const std::vector<Vec2>& points,
                                 const std::vector<std::array<int, 3>>& triangles)
    : points_(points), triangles_(triangles) {
  for (const auto& t : triangles)
    for (int k : t) box_.extend(points[k]);
  if (box_.empty()) return;
  // About two triangles per cell.
  const Vec2 size = glm::max(box_.hi - box_.lo, Vec2(1e-300));
  const double cells = std::max(1.0, double(triangles.size()) / 2.0);
  const double side = std::sqrt(size.x * size.y / cells);
  nx_ = std::clamp(int(std::ceil(size.x / std::max(side, 1e-300))), 1, 4096);
  ny_ = std::clamp(int(std::ceil(size.y / std::max(side, 1e-300))), 1, 4096);
  cell_ = Vec2(size.x / nx_, size.y / ny_);
  buckets_.assign(std::size_t(nx_) * ny_, {});
  for (std::size_t i = 0; i < triangles.size(); ++i) {
    Box2 tb;
    for (int k : triangles[i]) tb.extend(points[k]);
    const int x0 = std::clamp(int((tb.lo.x - box_.lo.x) / cell_.x), 0, nx_ - 1);
    const int x1 = std::clamp(int((tb.hi.x - box_.lo.x) / cell_.x), 0, nx_ - 1);
    const int y0 = std::clamp(int((tb.lo.y - box_.lo.y) / cell_.y), 0, ny_ - 1);
    const int y1 = std::clamp(int((tb.hi.y - box_.lo.y) / cell_.y), 0, ny_ - 1);
    for (int y = y0; y <= y1; ++y)
      for (int x = x0; x <= x1; ++x) buckets_[std::size_t(y) * nx_ + x].push_back(int(i));
  }
}

std::optional<Location> TriangleLocator::locate(const Vec2& p, double tol) const {
  if (buckets_.empty()) return std::nullopt;
  // The cell in doubles first: a point far outside (or not finite) must not reach the
  // conversion to int, undefined beyond its range (found by fuzz_place_cut at scale 1e307).
  const double fx = std::floor((p.x - box_.lo.x) / cell_.x);
  const double fy = std::floor((p.y - box_.lo.y) / cell_.y);
  if (!(fx >= -1 && fy >= -1 && fx <= nx_ && fy <= ny_)) return std::nullopt;
  const int x = int(fx), y = int(fy);
  std::optional<Location> best;
  double bestMin = -tol;
  // With a tolerance, a point just outside a triangle may fall in the next cell: look at the
  // 3x3 cells around it then.
  const int reach = tol > 0 ? 1 : 0;
  const int cx = std::clamp(x, 0, nx_ - 1), cy = std::clamp(y, 0, ny_ - 1);
  for (int yy = std::max(0, cy - reach); yy <= std::min(ny_ - 1, cy + reach); ++yy) {
    for (int xx = std::max(0, cx - reach); xx <= std::min(nx_ - 1, cx + reach); ++xx) {
      for (int t : buckets_[std::size_t(yy) * nx_ + xx]) {
        const auto& tri = triangles_[t];
        const Vec2 a = points_[tri[0]], b = points_[tri[1]], c = points_[tri[2]];
        const double d = cross2(b - a, c - a);
        if (d == 0) continue;
        const double wb = cross2(p - a, c - a) / d;
        const double wc = cross2(b - a, p - a) / d;
        const double wa = 1 - wb - wc;
        const double m = std::min({wa, wb, wc});
        if (m >= bestMin) {
          bestMin = m;
          best = Location{t, Vec3(wa, wb, wc)};
        }
      }
    }
  }
  return best;
}

}  // namespace jz::geom2

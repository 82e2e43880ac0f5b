#include "geom2/triangle_locator.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "geom2/predicates.h"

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

namespace {

struct Fit {
  double depth = -std::numeric_limits<double>::infinity();
  Vec3 bary{0};
};

// Depth of p in triangle v: inside, the distance to its nearest edge line; outside, minus
// the distance to the triangle (not to the edge lines, which a sliver's far tip would pass).
// Coordinates: of p inside, of the nearest point of the triangle outside, computed so that
// they give p back to round-off in a sliver too: the vertex opposite the nearest edge gets
// (distance to that edge / its height), the edge's two share the rest by the projection.
// (The plain ratio of areas divides round-off by the sliver's width: 2e-9 in a chart 0.1
// across gave a point 8e-11 off when its coordinates were clamped.)
// A p outside deeper than `floor` below any edge line cannot reach it: no distance is computed.
Fit depthAndCoordinates(const Vec2& p, const std::array<Vec2, 3>& v, double floor) {
  const double d = cross2(v[1] - v[0], v[2] - v[0]);
  if (d == 0) return {};
  const double side = d > 0 ? 1.0 : -1.0;
  std::array<double, 3> s{};  // signed distance to edge k (v[k] -> v[k+1]), positive inside
  for (int k = 0; k < 3; ++k) {
    const Vec2 e = v[(k + 1) % 3] - v[k];
    s[std::size_t(k)] = side * cross2(e, p - v[k]) / glm::length(e);
  }
  auto onEdge = [&](int k, double t, double wOpposite) {
    Vec3 w(0);
    w[k] = (1 - wOpposite) * (1 - t);
    w[(k + 1) % 3] = (1 - wOpposite) * t;
    w[(k + 2) % 3] = wOpposite;
    return w;
  };
  auto along = [&](int k, const Vec2& q) {
    const Vec2 a = v[std::size_t(k)], e = v[std::size_t((k + 1) % 3)] - a;
    return std::clamp(glm::dot(q - a, e) / glm::dot(e, e), 0.0, 1.0);
  };
  Fit fit;
  if (s[0] >= 0 && s[1] >= 0 && s[2] >= 0) {
    const int k = int(std::min_element(s.begin(), s.end()) - s.begin());
    const Vec2 e = v[std::size_t((k + 1) % 3)] - v[std::size_t(k)];
    const double height = std::abs(d) / glm::length(e);
    const double w = std::clamp(s[std::size_t(k)] / height, 0.0, 1.0);
    fit.depth = s[std::size_t(k)];
    if (w > 0.5) {  // not near the edge: the plain coordinates are as good
      const double wb = cross2(p - v[0], v[2] - v[0]) / d, wc = cross2(v[1] - v[0], p - v[0]) / d;
      fit.bary = glm::max(Vec3(1 - wb - wc, wb, wc), Vec3(0));
      fit.bary /= fit.bary.x + fit.bary.y + fit.bary.z;
    } else {
      const Vec2 onLine = (p - w * v[std::size_t((k + 2) % 3)]) / (1 - w);
      fit.bary = onEdge(k, along(k, onLine), w);
    }
    return fit;
  }
  // The distance to the triangle is at least that to any edge line p is outside of.
  if (*std::min_element(s.begin(), s.end()) < floor) return {};
  int nearest = 0;
  double best = std::numeric_limits<double>::infinity();
  for (int k = 0; k < 3; ++k)
    if (const double dist = pointSegmentDistance(p, v[std::size_t(k)], v[std::size_t((k + 1) % 3)]); dist < best)
      best = dist, nearest = k;
  fit.depth = -best;
  fit.bary = onEdge(nearest, along(nearest, p), 0.0);
  return fit;
}

}  // namespace

std::optional<Location> TriangleLocator::locate(const Vec2& p, double tol) const {
  if (buckets_.empty()) return std::nullopt;
  // The cell in doubles first: a point far outside (or not finite) must not reach the
  // conversion to int, undefined beyond its range (found by fuzz_place_cut at scale 1e307).
  const double fx = std::floor((p.x - box_.lo.x) / cell_.x);
  const double fy = std::floor((p.y - box_.lo.y) / cell_.y);
  if (!(fx >= -1 && fy >= -1 && fx <= nx_ && fy <= ny_)) return std::nullopt;
  const int x = int(fx), y = int(fy);
  std::optional<Location> best;
  const double reachDist = tol * glm::length(box_.hi - box_.lo);
  double bestDepth = -reachDist;
  // With a tolerance, a point just outside a triangle may fall in the next cell: look at the
  // 3x3 cells around it then.
  const int reach = tol > 0 ? 1 : 0;
  const int cx = std::clamp(x, 0, nx_ - 1), cy = std::clamp(y, 0, ny_ - 1);
  for (int yy = std::max(0, cy - reach); yy <= std::min(ny_ - 1, cy + reach); ++yy) {
    for (int xx = std::max(0, cx - reach); xx <= std::min(nx_ - 1, cx + reach); ++xx) {
      for (int t : buckets_[std::size_t(yy) * nx_ + xx]) {
        const auto& tri = triangles_[t];
        const auto [depth, bary] = depthAndCoordinates(p, {points_[tri[0]], points_[tri[1]], points_[tri[2]]}, bestDepth);
        if (depth >= bestDepth) {
          bestDepth = depth;
          best = Location{t, bary};
        }
      }
    }
  }
  return best;
}

}  // namespace jz::geom2

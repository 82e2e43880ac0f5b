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
  // Clamped as doubles: a flat chart (no height) makes side tiny and the quotient huge.
  auto along = [&](double length) { return int(std::clamp(std::ceil(length / std::max(side, 1e-300)), 1.0, 4096.0)); };
  nx_ = along(size.x);
  ny_ = along(size.y);
  cell_ = Vec2(size.x / nx_, size.y / ny_);
  // Two passes (count, then fill) into one array: one allocation, not one per cell.
  std::vector<std::array<int, 4>> range(triangles.size());
  start_.assign(std::size_t(nx_) * ny_ + 1, 0);
  for (std::size_t i = 0; i < triangles.size(); ++i) {
    Box2 tb;
    for (int k : triangles[i]) tb.extend(points[k]);
    range[i] = {std::clamp(int((tb.lo.x - box_.lo.x) / cell_.x), 0, nx_ - 1),
                std::clamp(int((tb.hi.x - box_.lo.x) / cell_.x), 0, nx_ - 1),
                std::clamp(int((tb.lo.y - box_.lo.y) / cell_.y), 0, ny_ - 1),
                std::clamp(int((tb.hi.y - box_.lo.y) / cell_.y), 0, ny_ - 1)};
    for (int y = range[i][2]; y <= range[i][3]; ++y)
      for (int x = range[i][0]; x <= range[i][1]; ++x) ++start_[std::size_t(y) * nx_ + x + 1];
  }
  for (std::size_t c = 1; c < start_.size(); ++c) start_[c] += start_[c - 1];
  items_.resize(std::size_t(start_.back()));
  std::vector<int> fill(start_.begin(), start_.end() - 1);
  for (std::size_t i = 0; i < triangles.size(); ++i)
    for (int y = range[i][2]; y <= range[i][3]; ++y)
      for (int x = range[i][0]; x <= range[i][1]; ++x) items_[std::size_t(fill[std::size_t(y) * nx_ + x]++)] = int(i);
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
    const double len2 = glm::dot(e, e);
    return len2 > 0 ? std::clamp(glm::dot(q - a, e) / len2, 0.0, 1.0) : 0.0;
  };
  Fit fit;
  if (s[0] >= 0 && s[1] >= 0 && s[2] >= 0) {
    // Each coordinate is (distance to its edge x the edge's length) / (twice the area), so the
    // nearest edge's opposite vertex has at most |e_k| / perimeter < 1/2: 1 - w is never small.
    const int k = int(std::min_element(s.begin(), s.end()) - s.begin());
    const Vec2 e = v[std::size_t((k + 1) % 3)] - v[std::size_t(k)];
    const double height = std::abs(d) / glm::length(e);
    const double w = std::clamp(s[std::size_t(k)] / height, 0.0, 0.5);
    fit.depth = s[std::size_t(k)];
    const Vec2 onLine = (p - w * v[std::size_t((k + 2) % 3)]) / (1 - w);
    fit.bary = onEdge(k, along(k, onLine), w);
    return fit;
  }
  // The distance to the triangle is at least that to any edge line p is outside of.
  if (*std::min_element(s.begin(), s.end()) < floor) return {};
  int nearest = 0;
  double best = std::numeric_limits<double>::infinity();
  for (int k = 0; k < 3; ++k)
    if (const double dist = pointSegmentDistance(p, v[std::size_t(k)], v[std::size_t((k + 1) % 3)]); dist < best)
      best = dist, nearest = k;
  if (!std::isfinite(best)) return {};
  fit.depth = -best;
  fit.bary = onEdge(nearest, along(nearest, p), 0.0);
  return fit;
}

}  // namespace

std::optional<Location> TriangleLocator::locate(const Vec2& p, double tol) const {
  if (start_.empty()) return std::nullopt;
  // The cell in doubles first: a point far outside (or not finite) must not reach the
  // conversion to int, undefined beyond its range (found by fuzz_place_cut at scale 1e307).
  // With a tolerance, a point just outside a triangle may lie in a nearby cell: look as many
  // cells around it as the tolerance spans. (hypot: a diagonal beyond 1e154 must not overflow.)
  const double reachDist = tol * std::hypot(box_.hi.x - box_.lo.x, box_.hi.y - box_.lo.y);
  if (!(reachDist >= 0 && std::isfinite(reachDist))) return std::nullopt;
  // The cells the box of p +- reach overlaps: every triangle within reach is in one of them
  // (each is in every cell its box overlaps).
  const double fx0 = std::floor((p.x - reachDist - box_.lo.x) / cell_.x);
  const double fx1 = std::floor((p.x + reachDist - box_.lo.x) / cell_.x);
  const double fy0 = std::floor((p.y - reachDist - box_.lo.y) / cell_.y);
  const double fy1 = std::floor((p.y + reachDist - box_.lo.y) / cell_.y);
  if (!(fx1 >= 0 && fy1 >= 0 && fx0 <= nx_ && fy0 <= ny_)) return std::nullopt;
  std::optional<Location> best;
  double bestDepth = -reachDist;
  // (Clamped at both ends: a point on the box's far side has x == nx_.)
  const int x0 = int(std::max(fx0, 0.0)), x1 = int(std::min(fx1, double(nx_ - 1)));
  const int y0 = int(std::max(fy0, 0.0)), y1 = int(std::min(fy1, double(ny_ - 1)));
  for (int yy = y0; yy <= y1; ++yy) {
    for (int xx = x0; xx <= x1; ++xx) {
      const std::size_t cell = std::size_t(yy) * nx_ + xx;
      for (int i = start_[cell]; i < start_[cell + 1]; ++i) {
        const int t = items_[std::size_t(i)];
        const auto& tri = triangles_[t];
        // Cheap rejection: p farther than the best depth so far outside the triangle's box.
        const Vec2 &a = points_[tri[0]], &b = points_[tri[1]], &c = points_[tri[2]];
        const double slack = -bestDepth;
        if (p.x < std::min({a.x, b.x, c.x}) - slack || p.x > std::max({a.x, b.x, c.x}) + slack ||
            p.y < std::min({a.y, b.y, c.y}) - slack || p.y > std::max({a.y, b.y, c.y}) + slack)
          continue;
        const auto [depth, bary] = depthAndCoordinates(p, {points_[tri[0]], points_[tri[1]], points_[tri[2]]}, bestDepth);
        // Finite only: at coordinates near the double range, cross products overflow.
        if (depth >= bestDepth && std::isfinite(depth) && std::isfinite(bary.x) &&
            std::isfinite(bary.y) && std::isfinite(bary.z)) {
          bestDepth = depth;
          best = Location{t, bary};
        }
      }
    }
  }
  return best;
}

bool TriangleLocator::containsScaled(const Vec2& p, double scale, double tol) const {
  if (start_.empty() || !(scale > 0) || !std::isfinite(scale)) return false;
  // The scaled triangulation's box is this one's times scale, exactly (rounding is monotone),
  // so the reach is the one a locator on the scaled points computes.
  const double reachDist = tol * std::hypot(box_.hi.x * scale - box_.lo.x * scale, box_.hi.y * scale - box_.lo.y * scale);
  if (!(reachDist >= 0 && std::isfinite(reachDist))) return false;
  // The cells, in unscaled coordinates, of p / scale +- the reach, widened by a margin far
  // above rounding: every triangle within reach of p (scaled) is in one of them.
  const Vec2 q = p / scale;
  const double r = reachDist / scale + 1e-9 * (std::abs(q.x) + std::abs(q.y) + cell_.x + cell_.y);
  const double fx0 = std::floor((q.x - r - box_.lo.x) / cell_.x);
  const double fx1 = std::floor((q.x + r - box_.lo.x) / cell_.x);
  const double fy0 = std::floor((q.y - r - box_.lo.y) / cell_.y);
  const double fy1 = std::floor((q.y + r - box_.lo.y) / cell_.y);
  if (!(fx1 >= 0 && fy1 >= 0 && fx0 <= nx_ && fy0 <= ny_)) return false;
  const int x0 = int(std::max(fx0, 0.0)), x1 = int(std::min(fx1, double(nx_ - 1)));
  const int y0 = int(std::max(fy0, 0.0)), y1 = int(std::min(fy1, double(ny_ - 1)));
  // As locate: a triangle counts when p lies within the reach of it (depth >= -reach).
  double bestDepth = -reachDist;
  bool found = false;
  for (int yy = y0; yy <= y1; ++yy)
    for (int xx = x0; xx <= x1; ++xx) {
      const std::size_t cell = std::size_t(yy) * nx_ + xx;
      for (int i = start_[cell]; i < start_[cell + 1]; ++i) {
        const auto& tri = triangles_[std::size_t(items_[std::size_t(i)])];
        const Vec2 a = points_[tri[0]] * scale, b = points_[tri[1]] * scale, c = points_[tri[2]] * scale;
        const double slack = -bestDepth;
        if (p.x < std::min({a.x, b.x, c.x}) - slack || p.x > std::max({a.x, b.x, c.x}) + slack ||
            p.y < std::min({a.y, b.y, c.y}) - slack || p.y > std::max({a.y, b.y, c.y}) + slack)
          continue;
        const auto [depth, bary] = depthAndCoordinates(p, {a, b, c}, bestDepth);
        if (depth >= bestDepth && std::isfinite(depth) && std::isfinite(bary.x) && std::isfinite(bary.y) &&
            std::isfinite(bary.z)) {
          bestDepth = depth;
          found = true;
        }
      }
    }
  return found;
}

}  // namespace jz::geom2

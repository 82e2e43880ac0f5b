#include "geom2/loop_index.h"

#include <algorithm>
#include <cmath>

namespace jz::geom2 {

LoopIndex::LoopIndex(std::vector<Vec2> loop) : loop_(std::move(loop)) {
  const std::size_t n = loop_.size();
  double twiceArea = 0;
  for (std::size_t i = 0; i < n; ++i) {
    box_.extend(loop_[i]);
    twiceArea += cross2(loop_[i], loop_[(i + 1) % n]);
  }
  orientation_ = twiceArea < 0 ? -1.0 : 1.0;
  if (box_.empty()) return;
  const Vec2 size = box_.hi - box_.lo;
  // A margin far above rounding and far below any feature a pattern has: a triangle that
  // close to an edge is clipped, which is exact, so the margin costs time, never accuracy.
  eps_ = 1e-9 * (glm::length(size) + std::max(glm::length(box_.lo), glm::length(box_.hi)));
  // About one edge per cell (the edges lie along the border, so most cells are empty).
  const Vec2 extent = glm::max(size, Vec2(1e-300));
  const double side = std::sqrt(extent.x * extent.y / std::max<double>(1, double(n)));
  // Clamped as doubles: a flat loop (no height) makes side tiny and the quotient huge.
  auto cells = [&](double length) { return int(std::clamp(std::ceil(length / std::max(side, 1e-300)), 1.0, 1024.0)); };
  nx_ = cells(extent.x);
  ny_ = cells(extent.y);
  cell_ = Vec2(extent.x / nx_, extent.y / ny_);
  // Two passes (count, then fill) into one array, as geom2::TriangleLocator does.
  std::vector<std::array<int, 4>> range(n);
  start_.assign(std::size_t(nx_) * std::size_t(ny_) + 1, 0);
  for (std::size_t i = 0; i < n; ++i) {
    const Vec2 a = loop_[i], b = loop_[(i + 1) % n];
    range[i] = {column(std::min(a.x, b.x)), column(std::max(a.x, b.x)), row(std::min(a.y, b.y)),
                row(std::max(a.y, b.y))};
    for (int y = range[i][2]; y <= range[i][3]; ++y)
      for (int x = range[i][0]; x <= range[i][1]; ++x) ++start_[std::size_t(y) * std::size_t(nx_) + std::size_t(x) + 1];
  }
  for (std::size_t c = 1; c < start_.size(); ++c) start_[c] += start_[c - 1];
  items_.resize(std::size_t(start_.back()));
  std::vector<int> fill(start_.begin(), start_.end() - 1);
  for (std::size_t i = 0; i < n; ++i)
    for (int y = range[i][2]; y <= range[i][3]; ++y)
      for (int x = range[i][0]; x <= range[i][1]; ++x)
        items_[std::size_t(fill[std::size_t(y) * std::size_t(nx_) + std::size_t(x)]++)] = int(i);
}

namespace {

// The cell of coordinate t in a grid of n cells of size `cell` from lo, clamped before the
// conversion (an int from a double outside its range, or from a NaN, is undefined).
int cellOf(double t, double lo, double cell, int n) {
  const double c = (t - lo) / cell;
  if (!(c > 0)) return 0;
  return c >= double(n) ? n - 1 : int(c);
}

}  // namespace

int LoopIndex::column(double x) const { return cellOf(x, box_.lo.x, cell_.x, nx_); }
int LoopIndex::row(double y) const { return cellOf(y, box_.lo.y, cell_.y, ny_); }

namespace {

// Separating axis test of the segment a b against the triangle t (2D convex sets: the boxes,
// the triangle's edge normals and the segment's normal are the axes that can separate them).
bool separated(const Vec2& a, const Vec2& b, const std::array<Vec2, 3>& t, double orientation, double eps) {
  for (int k = 0; k < 3; ++k) {
    const Vec2 p = t[std::size_t(k)], e = t[std::size_t((k + 1) % 3)] - p;
    const double len = glm::length(e);
    if (!(len > 0)) continue;
    // Signed distances from the edge's line, positive on the triangle's side.
    const double da = orientation * cross2(e, a - p) / len, db = orientation * cross2(e, b - p) / len;
    if (da < -eps && db < -eps) return true;
  }
  const Vec2 s = b - a;
  const double len = glm::length(s);
  if (!(len > 0)) return false;
  int above = 0, below = 0;
  for (const Vec2& q : t) {
    const double d = cross2(s, q - a) / len;
    above += d > eps;
    below += d < -eps;
  }
  return above == 3 || below == 3;
}

}  // namespace

bool LoopIndex::mayMeet(const std::array<Vec2, 3>& t) const {
  if (loop_.empty()) return false;
  Box2 tb;
  for (const Vec2& q : t) tb.extend(q);
  if (tb.hi.x < box_.lo.x - eps_ || tb.lo.x > box_.hi.x + eps_ || tb.hi.y < box_.lo.y - eps_ ||
      tb.lo.y > box_.hi.y + eps_)
    return false;
  const double area = cross2(t[1] - t[0], t[2] - t[0]);
  if (!(std::abs(area) > 0)) return true;  // no orientation to test against: let the clip decide
  const double orientation = area > 0 ? 1.0 : -1.0;
  const std::size_t n = loop_.size();
  const int x0 = column(tb.lo.x - eps_), x1 = column(tb.hi.x + eps_);
  const int y0 = row(tb.lo.y - eps_), y1 = row(tb.hi.y + eps_);
  for (int y = y0; y <= y1; ++y)
    for (int x = x0; x <= x1; ++x) {
      const std::size_t c = std::size_t(y) * std::size_t(nx_) + std::size_t(x);
      for (int k = start_[c]; k < start_[c + 1]; ++k) {
        const std::size_t i = std::size_t(items_[std::size_t(k)]);
        const Vec2 a = loop_[i], b = loop_[(i + 1) % n];
        if (std::max(a.x, b.x) < tb.lo.x - eps_ || std::min(a.x, b.x) > tb.hi.x + eps_ ||
            std::max(a.y, b.y) < tb.lo.y - eps_ || std::min(a.y, b.y) > tb.hi.y + eps_)
          continue;
        if (!separated(a, b, t, orientation, eps_)) return true;
      }
    }
  return false;
}

bool LoopIndex::contains(const Vec2& p) const {
  if (loop_.size() < 3 || !box_.contains(p)) return false;
  const std::size_t n = loop_.size();
  const int y = row(p.y);
  bool inside = false;
  // An edge that crosses the ray's line at x is listed in the cell (column(x), y): counted
  // there only, though it may be listed in several cells of the row.
  for (int x = column(p.x); x < nx_; ++x) {
    const std::size_t c = std::size_t(y) * std::size_t(nx_) + std::size_t(x);
    for (int k = start_[c]; k < start_[c + 1]; ++k) {
      const std::size_t i = std::size_t(items_[std::size_t(k)]);
      const Vec2 a = loop_[i], b = loop_[(i + 1) % n];
      if ((a.y > p.y) == (b.y > p.y)) continue;
      // Clamped to the edge's own extent, which rounding could leave: its column is then one
      // the edge is listed in.
      const double cx = std::clamp(a.x + (p.y - a.y) * (b.x - a.x) / (b.y - a.y), std::min(a.x, b.x), std::max(a.x, b.x));
      if (cx > p.x && column(cx) == x) inside = !inside;
    }
  }
  return inside;
}

}  // namespace jz::geom2

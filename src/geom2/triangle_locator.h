#pragma once
// Point location in a 2D triangulation (a chart) through a uniform bucket grid: O(1) average
// per query after O(T) setup, instead of testing every triangle.
#include <array>
#include <optional>
#include <vector>

#include "core/math.h"
#include "geom2/polygon.h"

namespace jz::geom2 {

struct Location {
  int triangle = -1;
  /// Barycentric coordinates in that triangle of p, or of the triangle's point nearest p
  /// when p is outside it (within the tolerance): never negative, summing to 1.
  Vec3 bary{0};
};

class TriangleLocator {
 public:
  TriangleLocator(const std::vector<Vec2>& points, const std::vector<std::array<int, 3>>& triangles);

  /// The triangle containing p, or within tol x (the triangulation's diagonal) of it,
  /// preferring the one in which p lies deepest (distance to its nearest edge); nullopt if
  /// none. The tolerance is a distance, not a barycentric one: in a sliver, barycentric
  /// coordinates of a point on an edge are off by round-off / the sliver's width (found by
  /// fuzz_place_cut: a crossing point 4e-18 from its edge came out 2e-9 outside).
  [[nodiscard]] std::optional<Location> locate(const Vec2& p, double tol = 1e-9) const;

  /// Whether locate would find a triangle for p in the triangulation with every point scaled
  /// by scale (> 0) about the origin, without building a locator on the scaled points: the
  /// triangles are tested in scaled coordinates as that one would, and the grid, unscaled, is
  /// searched with a margin that rounding cannot cross. The same answer for a tolerance above
  /// rounding (patternFitProblem asks with 1e-12); with none, a locator's own grid can miss a
  /// triangle whose box ends on the cell border p lies on, which this one finds.
  [[nodiscard]] bool containsScaled(const Vec2& p, double scale, double tol = 1e-9) const;

 private:
  const std::vector<Vec2>& points_;
  const std::vector<std::array<int, 3>>& triangles_;
  Box2 box_;
  int nx_ = 1, ny_ = 1;
  Vec2 cell_{1};
  // Triangles per cell, cell after cell: cell c holds items_[start_[c] .. start_[c + 1]).
  std::vector<int> start_;
  std::vector<int> items_;
};

}  // namespace jz::geom2

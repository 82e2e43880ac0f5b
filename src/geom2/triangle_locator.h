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
  Vec3 bary{0};  // barycentric coordinates in that triangle
};

class TriangleLocator {
 public:
  TriangleLocator(const std::vector<Vec2>& points, const std::vector<std::array<int, 3>>& triangles);

  /// The triangle containing p (tolerance tol in barycentric units), preferring the one in
  /// which p is deepest; nullopt if none.
  [[nodiscard]] std::optional<Location> locate(const Vec2& p, double tol = 1e-9) const;

 private:
  const std::vector<Vec2>& points_;
  const std::vector<std::array<int, 3>>& triangles_;
  Box2 box_;
  int nx_ = 1, ny_ = 1;
  Vec2 cell_{1};
  std::vector<std::vector<int>> buckets_;
};

}  // namespace jz::geom2

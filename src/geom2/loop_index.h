#pragma once
// A closed loop's edges in a uniform bucket grid, for what a triangle asks of the loop
// (param/distortion.h clips a pattern loop against each chart triangle it covers): does any
// edge of the loop meet the triangle; and where none does, the triangle lies wholly inside or
// wholly outside the loop, which one point of it tells. Only the triangles an edge meets need
// clipping then, not every triangle under the loop.
#include <array>
#include <vector>

#include "core/math.h"
#include "geom2/polygon.h"

namespace jz::geom2 {

class LoopIndex {
 public:
  explicit LoopIndex(std::vector<Vec2> loop);

  [[nodiscard]] const std::vector<Vec2>& points() const { return loop_; }
  [[nodiscard]] const Box2& box() const { return box_; }
  /// +1 for a counter-clockwise loop, -1 for a clockwise one (its signed area's sign).
  [[nodiscard]] double orientation() const { return orientation_; }

  /// False only where no edge of the loop meets the closed triangle t: each edge near it is
  /// separated from it along an axis (the bounding boxes', a triangle edge's normal or the
  /// edge's own normal) by more than rounding; true where that is not certain.
  [[nodiscard]] bool mayMeet(const std::array<Vec2, 3>& t) const;

  /// Whether p lies inside the loop (crossing number of the ray towards +x). Exact for a
  /// point farther from the loop than rounding, as mayMeet's false answer makes every point of
  /// the triangle.
  [[nodiscard]] bool contains(const Vec2& p) const;

 private:
  [[nodiscard]] int column(double x) const;
  [[nodiscard]] int row(double y) const;

  std::vector<Vec2> loop_;
  Box2 box_;
  double orientation_ = 1;
  double eps_ = 0;  // rounding margin of the separation tests, from the loop's extent
  int nx_ = 1, ny_ = 1;
  Vec2 cell_{1};
  // Edge i runs loop_[i] -> loop_[i + 1 mod n]; cell c holds edges items_[start_[c] .. start_[c + 1]).
  std::vector<int> start_;
  std::vector<int> items_;
};

}  // namespace jz::geom2

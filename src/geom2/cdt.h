#pragma once
// Constrained Delaunay triangulation of points and segments (CGAL
// Constrained_Delaunay_triangulation_2, exact predicates). Crossing constraints are split at
// their intersection, which becomes a new vertex. CGAL stays inside cdt.cpp.
#include <array>
#include <utility>
#include <vector>

#include "core/math.h"

namespace jz::geom2 {

struct CdtInput {
  std::vector<Vec2> points;
  std::vector<std::pair<int, int>> constraints;  // indices into points
};

struct CdtResult {
  std::vector<Vec2> vertices;
  /// For each output vertex: the first input point at that position, or -1 for a vertex
  /// created at a constraint intersection.
  std::vector<int> sourcePoint;
  /// For each input point: its output vertex (duplicates share one).
  std::vector<int> pointVertex;
  /// Finite triangles of the convex hull, counter-clockwise.
  std::vector<std::array<int, 3>> triangles;
};

CdtResult constrainedDelaunay(const CdtInput& input);

}  // namespace jz::geom2

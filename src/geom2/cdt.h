#pragma once
// Constrained Delaunay triangulation of points and segments (CGAL
// Constrained_triangulation_plus_2 over an exact-constructions kernel): crossing constraints
// are split exactly where they meet, and the hierarchy remembers which input segments each
// piece belongs to, so regions bounded by tagged constraint loops are marked topologically
// (by parity), never by a tolerance. CGAL stays inside cdt.cpp.
#include <array>
#include <cstdint>
#include <utility>
#include <vector>

#include "core/math.h"

namespace jz::geom2 {

struct CdtInput {
  std::vector<Vec2> points;
  std::vector<std::pair<int, int>> constraints;  // indices into points
  /// Per constraint: a bit mask of tags (0 = structural only). A triangle's parity bit k is
  /// set when an odd number of tag-k segments separate it from the outside of the hull, so
  /// closed loops of tag-k segments mark their inside (and holes in it) exactly.
  std::vector<std::uint32_t> tags;
};

struct CdtResult {
  std::vector<Vec2> vertices;  // rounded to double from the exact constructions
  /// For each output vertex: the first input point at that position, or -1 for a vertex
  /// created where constraints cross.
  std::vector<int> sourcePoint;
  /// For each input point: its output vertex (duplicates share one).
  std::vector<int> pointVertex;
  /// Finite triangles of the convex hull, counter-clockwise.
  std::vector<std::array<int, 3>> triangles;
  std::vector<std::uint32_t> parity;  // per triangle, see CdtInput::tags
  /// Per input constraint: still a single edge of the triangulation (no vertex split it).
  std::vector<char> intact;
};

CdtResult constrainedDelaunay(const CdtInput& input);

}  // namespace jz::geom2

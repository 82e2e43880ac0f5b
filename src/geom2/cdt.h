#pragma once
// Constrained Delaunay triangulation of points and segments with exact crossings: where two
// constraints cross, the triangulation gets a vertex at their exact intersection, and regions
// bounded by tagged constraint loops are marked topologically (by parity), never by a
// tolerance. Two ways to get there, the same answer (tests/test_cdt_split.cpp):
//   - split (geom2/split_cdt.h): every crossing computed exactly once, rounded to doubles, the
//     constraints split there beforehand, and a CDT of the rounded points (exact predicates on
//     doubles, the fast path) certified against the exact crossings; taken whenever the
//     certificate holds, which is the common case;
//   - exact: CGAL's Constrained_triangulation_plus_2 over an exact-constructions kernel, which
//     splits the constraints as they are inserted; the reference, and the fallback for inputs
//     the certificate refuses (touching or overlapping constraints, crossings that round onto
//     each other or fold a triangle).
// CGAL stays inside cdt.cpp and split_cdt.cpp.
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

/// Which way constrainedDelaunay went (CdtResult::method) or is asked to go.
enum class CdtMethod : std::uint8_t {
  Auto,   // split when certified, else exact
  Split,  // split only: constrainedDelaunay returns an empty result (no vertices) if refused
  Exact,  // Constrained_triangulation_plus_2 over exact constructions
};

struct CdtResult {
  std::vector<Vec2> vertices;  // input points as given; crossings rounded to double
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
  CdtMethod method = CdtMethod::Exact;  // Split or Exact: the way this result was made
};

/// Throws jz::Error(InvalidArgument) for a point beyond the exact range (geom2/boolean.h).
CdtResult constrainedDelaunay(const CdtInput& input, CdtMethod method = CdtMethod::Auto);

}  // namespace jz::geom2

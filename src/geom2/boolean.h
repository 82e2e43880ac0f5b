#pragma once
// 2D Boolean union of simple loops (CGAL 2D Regularized Boolean Set-Operations, exact
// constructions). This is the only translation unit of geom2 that includes CGAL's Boolean
// headers: they compile slowly, so everything else talks to it through these plain types.
#include <cmath>
#include <functional>
#include <optional>
#include <utility>
#include <vector>

#include "geom2/polygon.h"

namespace jz::geom2 {

/// The largest coordinate magnitude handed to CGAL's exact kernel. Its filters evaluate
/// predicates of degree up to 5 in the coordinates in double intervals first; far beyond 1e50
/// those overflow to infinities and NaNs, and CGAL's sweep then corrupts its own state
/// (fuzz_svg_path: a path through (6.7e116, 0) wrote a variant that held neither of its
/// types). No pattern or chart comes near: they live within a few hundred units.
inline constexpr double kMaxExactCoordinate = 1e50;
inline constexpr const char* kExactRangeText = "coordinates are limited to +-1e50";
/// Both coordinates finite and within kMaxExactCoordinate: what the Booleans and the CDT take.
inline bool inExactRange(const Vec2& p) {
  return std::abs(p.x) <= kMaxExactCoordinate && std::abs(p.y) <= kMaxExactCoordinate;
}

/// Union of a collection of simple loops (each of any orientation; it is read as the region it
/// bounds). Returns pairwise disjoint polygons: outer loops counter-clockwise, holes clockwise.
/// Loops whose bounding boxes overlap no other loop's box are passed through unchanged (only
/// re-oriented); so are loops whose boxes overlap but whose regions neither cross, touch nor
/// contain each other (checked exactly in double arithmetic), so sets of separate motifs cost
/// no CGAL work. Every loop CGAL gets is checked first in exact arithmetic (relatively simple,
/// enclosing area, holes inside their outer loop and apart): CGAL's precondition, compiled out
/// in release builds. A loop that fails is refused (jz::Error InvalidArgument), and so is one
/// with a coordinate that is not finite or beyond kMaxExactCoordinate. Coordinates are
/// converted to CGAL's exact kernel (Epeck) and the result rounded back to double; vertices that
/// coincide after rounding are merged.
PolygonSet unionOfLoops(const std::vector<Loop>& loops);

/// Union of polygons with holes (holes are honoured). Same output conventions.
PolygonSet unionOfPolygons(const PolygonSet& polygons);

/// Two loops (of three or more vertices) whose regions overlap or touch (i < j), by the same box sweep and exact test in
/// double arithmetic with which the unions find the motifs that meet; nothing if all are apart.
/// No CGAL: a pattern whose motifs must stay separate asks this before any union.
std::optional<std::pair<std::size_t, std::size_t>> firstLoopsThatMeet(const std::vector<Loop>& loops);
/// The same over the pairs keep(i, j) accepts (i < j), e.g. loops of different holes only.
std::optional<std::pair<std::size_t, std::size_t>> firstLoopsThatMeet(
    const std::vector<Loop>& loops, const std::function<bool(std::size_t, std::size_t)>& keep);

/// Intersection of two polygon sets (used by tests and templates that clip to a region).
PolygonSet intersectionOf(const PolygonSet& a, const PolygonSet& b);

/// The region an even-odd fill of these loops paints: the points inside an odd number of them
/// (their symmetric difference, exact throughout, rounded to doubles once at the end).
PolygonSet evenOddRegion(const std::vector<Loop>& loops);

/// a minus b.
PolygonSet differenceOf(const PolygonSet& a, const PolygonSet& b);

}  // namespace jz::geom2

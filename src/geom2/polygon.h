#pragma once
// 2D polygons: the currency between pattern/ (which makes them), trim/ (which cuts them into a
// chart) and io/ (SVG). A Loop is closed implicitly: the last vertex connects to the first and
// is not repeated. Outer loops are counter-clockwise, holes clockwise.
#include <vector>

#include "core/math.h"
#include "geom2/predicates.h"  // pointSegmentDistance and the segment tests

namespace jz::geom2 {

using Loop = std::vector<Vec2>;

struct Polygon {
  Loop outer;               // counter-clockwise
  std::vector<Loop> holes;  // clockwise, strictly inside outer
};

/// A set of pairwise disjoint polygons: what a pattern builds.
using PolygonSet = std::vector<Polygon>;

struct Box2 {
  Vec2 lo{std::numeric_limits<double>::max()};
  Vec2 hi{std::numeric_limits<double>::lowest()};
  void extend(const Vec2& p) {
    lo = glm::min(lo, p);
    hi = glm::max(hi, p);
  }
  [[nodiscard]] bool empty() const { return lo.x > hi.x; }
  [[nodiscard]] bool contains(const Vec2& p) const {
    return p.x >= lo.x && p.x <= hi.x && p.y >= lo.y && p.y <= hi.y;
  }
};

/// Signed area (shoelace): positive for counter-clockwise loops.
double signedArea(const Loop& loop);
/// Area of a polygon: |outer| minus its holes.
double area(const Polygon& polygon);
/// Total area of a set.
double area(const PolygonSet& set);
/// Number of loops (outer + holes) in a set.
std::size_t loopCount(const PolygonSet& set);

/// True if no two non-adjacent edges intersect, no edge is degenerate, >= 3 vertices: a sweep
/// over the edges in x (only pairs whose boxes overlap are tested), with a relative tolerance;
/// used by tests and by pattern validation.
bool isSimple(const Loop& loop);
/// Whether a polygon's boundary (outer loop and holes together) passes through one point
/// twice: a loop pinched at a vertex, or a hole touching the outer loop or another hole
/// (exactly equal vertices; CGAL's Boolean results have such pinches).
bool touchesItself(const Polygon& polygon);

/// Even-odd point-in-loop test.
bool contains(const Loop& loop, const Vec2& p);
/// Inside outer and outside every hole.
bool contains(const Polygon& polygon, const Vec2& p);
/// Inside any polygon of the set.
bool contains(const PolygonSet& set, const Vec2& p);

Box2 bounds(const Loop& loop);
Box2 bounds(const PolygonSet& set);

/// Largest distance from the origin to any vertex (the pattern's radius around its anchor).
double radiusAboutOrigin(const PolygonSet& set);

/// Similarity transform p -> translation + scale * R(rotation) p, applied to every vertex.
PolygonSet transformed(const PolygonSet& set, double scale, double rotation,
                       const Vec2& translation);

/// The reflection x -> -x of every vertex, loops reversed so outer loops stay
/// counter-clockwise and holes clockwise (a mirror partner's pattern, scene/mirror.h).
PolygonSet mirroredX(const PolygonSet& set);

}  // namespace jz::geom2

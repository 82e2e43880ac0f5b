#pragma once
// The 2D predicates every module shares: one source of truth, so that every segment test in
// the project follows the same rules. Plain double arithmetic with
// an optional tolerance; the exact predicates are CGAL's, in cdt.cpp and boolean.cpp.
#include "core/math.h"

namespace jz::geom2 {

/// Sign of the turn a -> b -> c: +1 left (counter-clockwise), -1 right, 0 when
/// |cross(b - a, c - a)| <= eps (eps in area units; 0 = exact sign of the double result).
int orientation(const Vec2& a, const Vec2& b, const Vec2& c, double eps = 0);

/// Closed segments ab and cd meet: crossing, touching at a point, or overlapping when
/// collinear. eps as for orientation().
bool segmentsIntersect(const Vec2& a, const Vec2& b, const Vec2& c, const Vec2& d, double eps = 0);

/// ab and cd cross at one point inside both: each segment's ends lie strictly on opposite
/// sides of the other's line (touching and collinear overlap do not count).
bool segmentsCrossProperly(const Vec2& a, const Vec2& b, const Vec2& c, const Vec2& d);

/// The point of segment ab closest to p (a when the segment has no length).
Vec2 closestPointOnSegment(const Vec2& p, const Vec2& a, const Vec2& b);

/// Distance from p to segment ab.
double pointSegmentDistance(const Vec2& p, const Vec2& a, const Vec2& b);

/// Distance between segments ab and cd (0 where they cross or touch); p (on ab) and q (on
/// cd) receive closest points.
double segmentSegmentDistance(const Vec2& a, const Vec2& b, const Vec2& c, const Vec2& d, Vec2& p, Vec2& q);

}  // namespace jz::geom2

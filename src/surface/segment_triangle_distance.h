#pragma once
// Distance between a segment and a triangle in 3D: what "within w/2 of the curve" means for
// a strip region (the curve is a polyline of dense samples).
#include "core/math.h"

namespace jz::surface {

/// Closest distance between segments [p0, p1] and [q0, q1] (Ericson, Real-Time Collision
/// Detection §5.1.9).
double segmentSegmentDistance(const Vec3& p0, const Vec3& p1, const Vec3& q0, const Vec3& q1);

/// Closest distance between segment [p0, p1] and triangle (a, b, c): 0 if they intersect,
/// else the minimum over the segment's ends against the triangle and the triangle's edges
/// against the segment.
double segmentTriangleDistance(const Vec3& p0, const Vec3& p1, const Vec3& a, const Vec3& b,
                               const Vec3& c);

}  // namespace jz::surface

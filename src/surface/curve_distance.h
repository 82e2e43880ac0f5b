#pragma once
// CPU twin of the curve distance kernel (compute/curve_distance.comp): the distance of every
// face to a polyline, the field a strip region (strip_region.h) is grown in. The strip's own
// growth evaluates it only on the faces it visits; the kernel evaluates it on every face at
// once, which pays on a real GPU (gpu/compute_policy.h chooses).
#include <vector>

#include "core/math.h"
#include "core/triangle_soup.h"

namespace jz::surface {

/// Distance (world units) from each triangle of soup to the polyline through points (>= 1;
/// one point: the point), computed in double by segmentTriangleDistance, stored as float.
std::vector<float> faceCurveDistances(const TriangleSoup& soup, const std::vector<Vec3>& points);

}  // namespace jz::surface

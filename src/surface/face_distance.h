#pragma once
// CPU twin of the distance kernel (compute/face_distance.comp).
#include <vector>

#include "core/math.h"
#include "core/triangle_soup.h"

namespace jz::surface {

/// Exact Euclidean distance from p to every triangle of soup (closest point of Ericson
/// §5.1.5, surface/triangle_geometry.h), computed in double, stored as float.
///   p: query point, world units. Returns one distance per face, world units, in face order.
std::vector<float> faceDistances(const TriangleSoup& soup, const Vec3& p);

}  // namespace jz::surface

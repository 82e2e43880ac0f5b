#pragma once
// CPU twin of the picking kernel (compute/pick.comp): nearest triangle along a ray.
#include <optional>

#include "core/triangle_soup.h"
#include "view/camera.h"
#include "view/pick_hit.h"

namespace jz::surface {

/// Nearest hit of ray against every triangle of soup, both sides (Möller–Trumbore,
/// surface/triangle_geometry.h), in double precision.
///   ray: origin in world units, direction of unit length.
/// Returns the hit with the smallest t > 0; equal t goes to the smallest triangle index
/// (the kernel's rule, so both agree on shared edges). nullopt when nothing is hit.
/// Cost: O(faces), no acceleration structure (one query per click).
std::optional<PickHit> pickRay(const TriangleSoup& soup, const Ray& ray);

}  // namespace jz::surface

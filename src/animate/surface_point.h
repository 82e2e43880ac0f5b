#pragma once
// Moving anchors: an anchor track's keys are surface points (face + barycentric on the base
// mesh). Between keys the 3D positions are interpolated and the result is put back on the
// surface at its closest point, searched locally: only faces connected to the keys' faces
// through faces that come within the search radius (no mesh-wide search, and no jump to
// another part of the model that happens to pass close by).
#include <vector>

#include "core/math.h"
#include "scene/scene.h"
#include "surface/mesh.h"

namespace jz::animate {

/// The 3D point of a surface anchor on mesh.
Vec3 anchorPoint(const surface::Mesh& mesh, const scene::SurfaceAnchor& a);

/// Closest point to p on the faces reachable from seeds across edges whose faces lie within
/// radius of p (radius >= the distance from p to each seed face, so the seeds are reached).
/// Returns it as face + barycentric coordinates of mesh.
scene::SurfaceAnchor closestSurfacePoint(const surface::Mesh& mesh, const Vec3& p,
                                         const std::vector<surface::FaceId>& seeds, double radius);

}  // namespace jz::animate

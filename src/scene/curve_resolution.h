#pragma once
// Curves given as surface points (face + barycentric on the base mesh) become the dense 3D
// samples placement works with (RegionSpec::samples): a spline through the points, sampled
// and projected onto the surface (surface/surface_curve.h). Curves given as pixels need the
// renderer: render/stroke_resolver.h.
#include "scene/scene.h"

namespace jz::scene {

/// True if some placement has a curve or boundary given as pixels.
bool hasPixelCurves(const Scene& s);

/// Fills region.samples of every strip / boundary placement whose points are surface points.
/// Throws jz::Error(InvalidArgument) naming the placement and key path
/// ("placement 1: region.curve: the curve between points 2 and 3 leaves the surface ...").
/// Placements with pixel curves are left for render::resolveStrokes.
/// errors: as render::resolveStrokes' (a failure recorded per placement instead of thrown).
void resolveSurfaceCurves(const surface::Mesh& base, Scene& s, std::vector<std::string>* errors = nullptr);

}  // namespace jz::scene

#pragma once
// Curves given as surface points (face + barycentric on the base mesh) become the dense 3D
// samples placement works with (RegionSpec::samples): a spline through the points, sampled
// and projected onto the surface (surface/surface_curve.h). Curves given as pixels need the
// renderer: render/stroke_resolver.h.
#include <functional>

#include "scene/scene.h"

namespace jz::scene {

/// The drawn curves (a strip's central line, a drawn region's boundary) whose points are
/// pixels (pixels = true) or surface points: resolve(region, points, closed) gives each its
/// dense samples. An error it throws is named after the placement and the key path
/// ("region.curve", "region.boundary") and thrown on; with errors given, a user error is
/// recorded in (*errors)[i] instead (the first one kept) and the loop goes on.
void resolveCurves(Scene& s, bool pixels, std::vector<std::string>* errors,
                   const std::function<std::vector<Vec3>(const RegionSpec& region,
                                                         const std::vector<Anchor>& points, bool closed)>& resolve);

/// True if some placement has a curve or boundary given as pixels.
bool hasPixelCurves(const Scene& s);

/// Fills region.samples of every strip / boundary placement whose points are surface points.
/// Throws jz::Error(InvalidArgument) naming the placement and key path
/// ("placement 1: region.curve: the curve between points 2 and 3 leaves the surface ...").
/// Placements with pixel curves are left for render::resolveStrokes.
/// errors: as render::resolveStrokes' (a failure recorded per placement instead of thrown).
void resolveSurfaceCurves(const surface::Mesh& base, Scene& s, std::vector<std::string>* errors = nullptr);

}  // namespace jz::scene

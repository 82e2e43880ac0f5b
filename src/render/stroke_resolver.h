#pragma once
// Strokes drawn on screen (paper §4.2): a region's curve or boundary given as pixels of the
// scene camera, or of the region's own camera (RegionSpec::camera: drawn where it is visible). The spline through the user's pixels is drawn in screen space (where the user
// drew it), sampled every half pixel, and each sample is reverse-projected through the depth
// and triangle-ID readback (like pixel anchors, anchor_resolver.h): the sample's ray meets the
// triangle under it. Sampling in screen space keeps the curve the user saw; every sample is on
// the surface by construction. A sample on the background means the stroke leaves the model;
// a jump in depth between neighbouring samples larger than the surface's slope allows means
// it crosses a silhouette (onto a part behind): both are errors naming the point index.
#include "render/mesh_renderer.h"
#include "scene/scene.h"
#include "surface/mesh.h"

namespace jz::render {

/// Fills region.samples of every strip / boundary placement of s (surface-point curves through
/// scene::resolveSurfaceCurves). renderer must hold base when s has pixel curves (it renders
/// once). Throws jz::Error naming the placement, key and point ("placement 0: region.curve:
/// the stroke leaves the model between points 1 and 2 (pixel (310.5, 200) is on the
/// background)"); PixelOnBackground for background pixels, InvalidArgument otherwise.
/// errors: when given, a curve that cannot be resolved does not throw: (*errors)[i] says why
/// (without the "placement i: " prefix; entries already set are left as they are) and the
/// placement's samples stay empty.
void resolveStrokes(MeshRenderer* renderer, const surface::Mesh& base, scene::Scene& s,
                    std::vector<std::string>* errors = nullptr);

}  // namespace jz::render

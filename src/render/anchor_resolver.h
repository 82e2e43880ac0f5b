#pragma once
// Screen-space placement (paper §5.3, docs/architecture.md, "Mapping back"): a placement anchored
// at a pixel is resolved by rendering the base mesh at the scene camera and reading back depth and
// triangle ID under that pixel; the reverse-projected point becomes a surface anchor (face +
// barycentric coordinates), which is what the rest of the pipeline works with.
#include <vector>

#include "render/mesh_renderer.h"
#include "scene/scene.h"
#include "surface/mesh.h"

namespace jz::render {

/// One surface anchor per placement of s, on base. The renderer must hold base (upload);
/// it is drawn only if some placement has a pixel anchor, at the scene camera or, for a
/// placement whose region names one (RegionSpec::camera), at that camera. Throws jz::Error
/// (PixelOnBackground: "placement 1: pixel (12, 40) is on the background, not on the model").
/// Surface anchors pass through unchecked: scene::recompute checks their faces.
/// errors: when given, a pixel that cannot be resolved does not throw: (*errors)[i] says why
/// (without the "placement i: " prefix) and anchor i is left as a default SurfaceAnchor.
std::vector<scene::SurfaceAnchor> resolveAnchors(MeshRenderer& renderer, const surface::Mesh& base,
                                                 const scene::Scene& s,
                                                 std::vector<std::string>* errors = nullptr);

}  // namespace jz::render

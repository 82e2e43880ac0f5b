#pragma once
// What was drawn, seen on the image (`render`, `apply --png`, `animate` with --show-strokes):
// the strip curves and drawn boundaries of a scene's placements (their samples on the model,
// mirror partners' reflected ones included) as lines, and every anchor as a ring, drawn over
// the rendered frame at its camera. Lines are drawn over the model, not hidden by it: a
// boundary behind a bulge still shows where it runs.
#include <vector>

#include "render/frame.h"
#include "scene/mirror.h"
#include "surface/mesh.h"
#include "view/camera.h"

namespace jz::cli {

struct StrokeMarks {
  std::vector<std::vector<Vec3>> curves;  // strip central lines (open)
  std::vector<std::vector<Vec3>> loops;   // drawn boundaries (closed)
  std::vector<Vec3> anchors;              // one per placement cut or tried
};

/// The curves, boundaries and anchors of the expanded scene x (its anchors on base).
StrokeMarks strokeMarks(const scene::ExpandedScene& x, const surface::Mesh& base);

/// The colours the marks are drawn in (RGB): curves and boundaries, anchors.
inline constexpr std::uint8_t kStrokeColour[3] = {255, 0, 255};
inline constexpr std::uint8_t kAnchorColour[3] = {0, 255, 255};

/// Draws marks over frame.rgba as camera sees them (lines 2 pixels wide, anchors as rings of
/// radius 5 pixels); points behind the eye are left out.
void drawStrokeMarks(render::Frame& frame, const Camera& camera, const StrokeMarks& marks);

}  // namespace jz::cli

#pragma once
// The outline of a frame's picture (the flat2d look, paper Fig. 11: a paper cut drawn flat
// with its outline): where the model meets the background in the triangle-ID image. Drawn on
// the host after readback, so it follows the silhouette of whatever was drawn, from any view,
// without silhouette edges found per frame on the mesh; where holes show the background
// (flat2d hides back faces) it outlines every cut as well.
#include <glm/vec3.hpp>

#include "render/frame.h"

namespace jz::render {

/// Paints colour (sRGB in [0, 1]) on every pixel whose centre lies within widthPx / 2 of the
/// border between model pixels (triangleId != kBackgroundId) and background pixels: a band
/// centred on the border, widthPx wide. Needs frame.triangleId and frame.rgba; the IDs are
/// left as they are. Costs what the border's length costs (the border pixels are found in one
/// pass, then each stamps a disk).
void drawSilhouetteOutline(Frame& frame, float widthPx, const glm::vec3& colour);

}  // namespace jz::render

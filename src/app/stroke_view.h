#pragma once
// The points of a region being drawn, over the model and under the panels (ImGui's background
// draw list): a polyline, closed for a boundary, with a dot at each point.
#include "app/stroke_tool.h"
#include "view/camera.h"

namespace jz::app {

/// camera: the view's; scaleX, scaleY: framebuffer pixels per screen coordinate.
void drawStrokePoints(const StrokeTool& stroke, const Camera& camera, double scaleX, double scaleY);

}  // namespace jz::app

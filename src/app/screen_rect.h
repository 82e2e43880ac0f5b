#pragma once
// The rectangle of the screen a set of triangles covers: what a frame in which only an
// overlay moves must redraw (the rest comes from the composite of model and UI).
#include <optional>

#include "core/triangle_soup.h"
#include "view/camera.h"

namespace jz::app {

struct PixelRect {
  int x = 0, y = 0, width = 0, height = 0;
  [[nodiscard]] bool empty() const { return width <= 0 || height <= 0; }
};

/// Pixels of camera's image (camera.width x camera.height) that soup's triangles can touch,
/// grown by margin pixels and clipped to the image; the whole image when a vertex lies behind
/// the eye (its projection says nothing), an empty rectangle for an empty soup.
PixelRect screenRectOf(const TriangleSoup& soup, const Camera& camera, int margin = 2);

}  // namespace jz::app

#pragma once
// Reverse projection: a pixel of a rendered frame back to the surface point and triangle under
// it. This is how placements given in screen space (clicks, strokes) are resolved.
#include <cstdint>
#include <optional>

#include "core/math.h"
#include "render/frame.h"
#include "view/camera.h"

namespace jz::render {

struct SurfacePick {
  std::uint32_t triangle = 0;  // face index into the rendered soup
  Vec3 world{0};               // point on that face, world units
  double depth = 1.0;          // depth-buffer value at the pixel, [0, 1)
};

/// The surface under pixel (col, row) (rows from the top) of frame, rendered with camera
/// (same width and height). world = camera.unproject(col, row, depth): the pixel centre at the
/// stored depth, which the rasterizer evaluated on the triangle stored in the ID buffer.
/// nullopt on the background or outside the frame. Needs frame.depth and frame.triangleId;
/// throws jz::Error(InvalidArgument) when they are missing or the sizes differ.
std::optional<SurfacePick> pickPixel(const Frame& frame, const Camera& camera, int col, int row);

}  // namespace jz::render

#pragma once
// A TriangleSoup uploaded for drawing: float positions relative to the bounding-box centre
// (float keeps its precision for meshes far from the origin; the centre goes into the MVP in
// double) and uint32 indices. Face f of the soup is primitive f of the draw.
#include <cstdint>

#include "core/math.h"
#include "core/triangle_soup.h"
#include "gpu/buffer.h"
#include "gpu/context.h"

namespace jz::render {

struct GpuMesh {
  gpu::Buffer positions;  // vertex buffer, vec3 float
  gpu::Buffer indices;    // index buffer, uint32, 3 per face
  Vec3 centre{0};
  std::uint32_t faceCount = 0;
};

/// Throws jz::Error(InvalidArgument) for an index past the vertices, GpuError from Vulkan.
GpuMesh uploadMesh(gpu::Context& ctx, const TriangleSoup& soup);

}  // namespace jz::render

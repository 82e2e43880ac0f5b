#pragma once
// The mesh as the compute kernels read it: three vec4 corners per triangle, relative to the
// bounding-box centre. Un-indexed so a kernel reads 48 contiguous bytes per face instead of
// gathering through indices; centred so float keeps its precision for meshes far from the origin.
#include <cstdint>

#include "core/math.h"
#include "core/triangle_soup.h"
#include "gpu/buffer.h"

namespace jz::gpu {

struct TriangleCorners {
  Buffer buffer;            // faceCount * 3 * vec4, storage buffer, device-local
  Vec3 centre{0};           // subtracted from every corner, world units
  std::uint32_t faceCount = 0;
};

/// Uploads soup once. Throws GpuError when the corners exceed maxStorageBufferRange
/// (128 MiB on lavapipe: about 2.8M faces). An empty soup gives faceCount 0 and no buffer.
TriangleCorners uploadTriangleCorners(Context& ctx, const TriangleSoup& soup);

}  // namespace jz::gpu

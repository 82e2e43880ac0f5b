#pragma once
// A TriangleSoup uploaded for drawing: float positions relative to the bounding-box centre
// (float keeps its precision for meshes far from the origin; the centre goes into the MVP in
// double) and uint32 indices. Face f of the soup is primitive f of the draw. With smooth
// normals the vertices are split at creases (surface/crease_normals.h); the rim edges (edges
// of one face: the boundaries of holes) are kept for the outline.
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
  gpu::Buffer normals;    // vertex buffer, vec3 float, one per position; empty if not asked for
  gpu::Buffer rimEdges;   // per instance: vec3 a, vec3 b (relative to centre), uint32 face
  std::uint32_t rimEdgeCount = 0;
  [[nodiscard]] bool hasNormals() const { return normals.handle() != VK_NULL_HANDLE; }
};

struct UploadOptions {
  bool normals = true;      // crease-split vertex normals for smooth shading
  double creaseDeg = 40.0;  // edges bent more than this stay sharp
  bool rimEdges = true;     // boundary edges for the outline
  /// Where to find the rims instead of soup itself (its faces must be the first faces of
  /// soup, same positions): the paper shell has no boundary, its outer layer's rims are
  /// those of the surface it was made from.
  const TriangleSoup* rimSource = nullptr;
};

/// Throws jz::Error(InvalidArgument) for an index past the vertices, GpuError from Vulkan.
GpuMesh uploadMesh(gpu::Context& ctx, const TriangleSoup& soup, const UploadOptions& options = {});

}  // namespace jz::render

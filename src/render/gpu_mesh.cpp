#include "render/gpu_mesh.h"

#include <string>
#include <vector>

#include "core/error.h"
#include "surface/boundary_edges.h"
#include "surface/crease_normals.h"

namespace jz::render {
namespace {

// One outline instance; matches the vertex input of shaders/outline.vert.
struct RimEdge {
  glm::vec3 a, b;
  std::uint32_t face;
};
static_assert(sizeof(RimEdge) == 28);

gpu::Buffer vertexBuffer(gpu::Context& ctx, const void* data, VkDeviceSize bytes,
                         VkBufferUsageFlags usage) {
  gpu::Buffer b(ctx, bytes, usage, gpu::MemoryUse::DeviceLocal);
  b.write(data, bytes);
  return b;
}

}  // namespace

GpuMesh uploadMesh(gpu::Context& ctx, const TriangleSoup& soup, const UploadOptions& options) {
  GpuMesh mesh;
  if (soup.triangles.empty()) return mesh;
  for (std::size_t f = 0; f < soup.triangles.size(); ++f)
    for (int k = 0; k < 3; ++k)
      if (soup.triangles[f][k] >= soup.positions.size())
        throw Error(ErrorCode::InvalidArgument,
                    "triangle " + std::to_string(f) + " refers to a missing vertex");
  Box3 box;
  for (const glm::vec3& p : soup.positions) box.extend(Vec3(p));
  mesh.centre = box.center();
  auto rel = [&](const glm::vec3& p) { return glm::vec3(Vec3(p) - mesh.centre); };

  surface::CreaseNormals split;
  if (options.normals) split = surface::creaseNormals(soup, options.creaseDeg);
  const TriangleSoup& drawn = options.normals ? split.soup : soup;
  std::vector<glm::vec3> positions(drawn.positions.size());
  for (std::size_t i = 0; i < positions.size(); ++i) positions[i] = rel(drawn.positions[i]);

  mesh.positions = vertexBuffer(ctx, positions.data(), positions.size() * sizeof(glm::vec3),
                                VK_BUFFER_USAGE_VERTEX_BUFFER_BIT);
  mesh.indices = vertexBuffer(ctx, drawn.triangles.data(), drawn.triangles.size() * sizeof(glm::uvec3),
                              VK_BUFFER_USAGE_INDEX_BUFFER_BIT);
  mesh.faceCount = std::uint32_t(drawn.triangles.size());
  if (options.normals)
    mesh.normals = vertexBuffer(ctx, split.normals.data(), split.normals.size() * sizeof(glm::vec3),
                                VK_BUFFER_USAGE_VERTEX_BUFFER_BIT);
  if (options.rimEdges) {
    // On the input soup: its vertex ids are the welded ones (the split soup has seams).
    const TriangleSoup& src = options.rimSource ? *options.rimSource : soup;
    if (src.triangles.size() > soup.triangles.size())
      throw Error(ErrorCode::InvalidArgument, "rim source has more faces than the mesh drawn");
    std::vector<RimEdge> rims;
    for (const surface::BoundaryEdge& e : surface::boundaryEdges(src))
      rims.push_back({rel(src.positions[e.a]), rel(src.positions[e.b]), e.face});
    if (!rims.empty()) {
      mesh.rimEdges = vertexBuffer(ctx, rims.data(), rims.size() * sizeof(RimEdge),
                                   VK_BUFFER_USAGE_VERTEX_BUFFER_BIT);
      mesh.rimEdgeCount = std::uint32_t(rims.size());
    }
  }
  return mesh;
}

}  // namespace jz::render

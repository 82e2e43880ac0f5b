#include "render/gpu_mesh.h"

#include <string>
#include <vector>

#include "core/error.h"

namespace jz::render {

GpuMesh uploadMesh(gpu::Context& ctx, const TriangleSoup& soup) {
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
  std::vector<glm::vec3> rel(soup.positions.size());
  for (std::size_t i = 0; i < rel.size(); ++i)
    rel[i] = glm::vec3(Vec3(soup.positions[i]) - mesh.centre);

  const VkDeviceSize vbytes = rel.size() * sizeof(glm::vec3);
  const VkDeviceSize ibytes = soup.triangles.size() * sizeof(glm::uvec3);
  mesh.positions = gpu::Buffer(ctx, vbytes, VK_BUFFER_USAGE_VERTEX_BUFFER_BIT,
                               gpu::MemoryUse::DeviceLocal);
  mesh.positions.write(rel.data(), vbytes);
  mesh.indices = gpu::Buffer(ctx, ibytes, VK_BUFFER_USAGE_INDEX_BUFFER_BIT,
                             gpu::MemoryUse::DeviceLocal);
  mesh.indices.write(soup.triangles.data(), ibytes);
  mesh.faceCount = std::uint32_t(soup.triangles.size());
  return mesh;
}

}  // namespace jz::render

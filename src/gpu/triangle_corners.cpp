#include "gpu/triangle_corners.h"

#include <string>
#include <vector>

#include "core/error.h"

namespace jz::gpu {

TriangleCorners uploadTriangleCorners(Context& ctx, const TriangleSoup& soup) {
  TriangleCorners out;
  const std::size_t n = soup.triangles.size();
  if (n == 0) return out;
  const VkDeviceSize bytes = VkDeviceSize(n) * 3 * sizeof(glm::vec4);
  if (bytes > ctx.properties().limits.maxStorageBufferRange || n >= 0xFFFFFFFFu)
    throw Error(ErrorCode::GpuError, std::to_string(n) +
                                         " faces exceed the storage-buffer range of " +
                                         ctx.deviceName());
  Box3 box;
  for (const glm::vec3& p : soup.positions) box.extend(Vec3(p));
  out.centre = box.center();
  std::vector<glm::vec4> corners(n * 3);
  for (std::size_t f = 0; f < n; ++f)
    for (int k = 0; k < 3; ++k) {
      const std::uint32_t v = soup.triangles[f][k];
      if (v >= soup.positions.size())
        throw Error(ErrorCode::InvalidArgument, "triangle " + std::to_string(f) +
                                                    " refers to a missing vertex");
      corners[3 * f + k] = glm::vec4(glm::vec3(Vec3(soup.positions[v]) - out.centre), 0.0f);
    }
  out.buffer = Buffer(ctx, bytes, VK_BUFFER_USAGE_STORAGE_BUFFER_BIT, MemoryUse::DeviceLocal);
  out.buffer.write(corners.data(), bytes);
  out.faceCount = std::uint32_t(n);
  return out;
}

}  // namespace jz::gpu

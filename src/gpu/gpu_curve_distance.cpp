#include "gpu/gpu_curve_distance.h"

#include <algorithm>

#include "core/error.h"
#include "spv/curve_distance_comp.h"

namespace jz::gpu {
namespace {

struct Push {
  std::uint32_t triangleCount;
  std::uint32_t pointCount;
};

}  // namespace

GpuCurveDistance::GpuCurveDistance(Context& ctx, const TriangleSoup& soup)
    : ctx_(ctx),
      kernel_(ctx, soup, {JZ_SPIRV(jz_spv_curve_distance_comp), sizeof(Push), 1},
              oneFloatPerFace) {}

std::vector<float> GpuCurveDistance::distances(const std::vector<Vec3>& points) {
  JZ_ASSERT(!points.empty(), "a curve needs at least one point");
  std::vector<float> out(kernel_.faceCount());
  if (out.empty()) return out;
  if (points.size() > pointCapacity_) {
    pointCapacity_ = std::max<std::size_t>(points.size(), 2 * pointCapacity_);
    points_ = Buffer(ctx_, VkDeviceSize(pointCapacity_ * sizeof(glm::vec4)),
                     VK_BUFFER_USAGE_STORAGE_BUFFER_BIT, MemoryUse::Upload);
    kernel_.bindInputs({&points_});
  }
  std::vector<glm::vec4> centred;
  centred.reserve(points.size());
  for (const Vec3& p : points) centred.emplace_back(glm::vec3(p - kernel_.centre()), 0.0f);
  points_.write(centred.data(), centred.size() * sizeof(glm::vec4));
  Push push{kernel_.faceCount(), std::uint32_t(points.size())};
  kernel_.run(&push, out.data(), out.size() * sizeof(float));
  return out;
}

}  // namespace jz::gpu

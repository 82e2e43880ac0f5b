#include "gpu/gpu_curve_distance.h"

#include <algorithm>

#include "core/error.h"
#include "spv/curve_distance_comp.h"

namespace jz::gpu {
namespace {

constexpr std::uint32_t kGroupSize = 256;  // local_size_x in curve_distance.comp

struct Push {
  std::uint32_t triangleCount;
  std::uint32_t pointCount;
};

}  // namespace

GpuCurveDistance::GpuCurveDistance(Context& ctx, const TriangleSoup& soup)
    : ctx_(ctx), mesh_(uploadTriangleCorners(ctx, soup)) {
  if (mesh_.faceCount == 0) return;
  // As GpuFaceDistance: one face per invocation on a GPU, a few groups on lavapipe.
  const std::uint32_t maxGroups =
      ctx.isCpuDevice() ? 64u : ctx.properties().limits.maxComputeWorkGroupCount[0];
  groups_ = std::min((mesh_.faceCount + kGroupSize - 1) / kGroupSize, maxGroups);
  out_ = Buffer(ctx, VkDeviceSize(mesh_.faceCount) * sizeof(float),
                VK_BUFFER_USAGE_STORAGE_BUFFER_BIT, MemoryUse::Readback);
  pipeline_ = std::make_unique<ComputePipeline>(ctx, JZ_SPIRV(jz_spv_curve_distance_comp), 3,
                                                sizeof(Push));
}

std::vector<float> GpuCurveDistance::distances(const std::vector<Vec3>& points) {
  JZ_ASSERT(!points.empty(), "a curve needs at least one point");
  std::vector<float> out(mesh_.faceCount);
  if (mesh_.faceCount == 0) return out;
  if (points.size() > pointCapacity_) {
    pointCapacity_ = std::max<std::size_t>(points.size(), 2 * pointCapacity_);
    points_ = Buffer(ctx_, VkDeviceSize(pointCapacity_ * sizeof(glm::vec4)),
                     VK_BUFFER_USAGE_STORAGE_BUFFER_BIT, MemoryUse::Upload);
    pipeline_->bindBuffers({&mesh_.buffer, &points_, &out_});
  }
  std::vector<glm::vec4> centred;
  centred.reserve(points.size());
  for (const Vec3& p : points) centred.emplace_back(glm::vec3(p - mesh_.centre), 0.0f);
  points_.write(centred.data(), centred.size() * sizeof(glm::vec4));
  Push push{mesh_.faceCount, std::uint32_t(points.size())};
  ctx_.submitAndWait([&](VkCommandBuffer cmd) {
    pipeline_->recordDispatch(cmd, &push, groups_);
    barrierToHost(cmd, out_, VK_PIPELINE_STAGE_COMPUTE_SHADER_BIT, VK_ACCESS_SHADER_WRITE_BIT);
  });
  out_.read(out.data(), out.size() * sizeof(float));
  return out;
}

}  // namespace jz::gpu

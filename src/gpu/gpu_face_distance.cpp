#include "gpu/gpu_face_distance.h"

#include <algorithm>

#include "spv/face_distance_comp.h"

namespace jz::gpu {
namespace {

constexpr std::uint32_t kGroupSize = 256;  // local_size_x in face_distance.comp

struct Push {
  glm::vec4 point;
  std::uint32_t triangleCount;
  std::uint32_t pad[3];
};

}  // namespace

GpuFaceDistance::GpuFaceDistance(Context& ctx, const TriangleSoup& soup)
    : ctx_(ctx), mesh_(uploadTriangleCorners(ctx, soup)) {
  if (mesh_.faceCount == 0) return;
  // One face per invocation on a GPU, up to the dispatch limit; the kernel's grid-stride loop
  // does the rest. lavapipe pays per group, so there a few groups walk all faces (on 10k
  // faces 0.29 ms with 64 groups against 0.53 ms with one per 256 faces).
  const std::uint32_t maxGroups =
      ctx.isCpuDevice() ? 64u : ctx.properties().limits.maxComputeWorkGroupCount[0];
  groups_ = std::min((mesh_.faceCount + kGroupSize - 1) / kGroupSize, maxGroups);
  out_ = Buffer(ctx, VkDeviceSize(mesh_.faceCount) * sizeof(float),
                VK_BUFFER_USAGE_STORAGE_BUFFER_BIT, MemoryUse::Readback);
  pipeline_ = std::make_unique<ComputePipeline>(ctx, JZ_SPIRV(jz_spv_face_distance_comp), 2,
                                                sizeof(Push));
  pipeline_->bindBuffers({&mesh_.buffer, &out_});
}

std::vector<float> GpuFaceDistance::distances(const Vec3& p) {
  std::vector<float> out(mesh_.faceCount);
  if (mesh_.faceCount == 0) return out;
  Push push{};
  push.point = glm::vec4(glm::vec3(p - mesh_.centre), 0.0f);
  push.triangleCount = mesh_.faceCount;
  ctx_.submitAndWait([&](VkCommandBuffer cmd) {
    pipeline_->recordDispatch(cmd, &push, groups_);
    barrierToHost(cmd, out_, VK_PIPELINE_STAGE_COMPUTE_SHADER_BIT, VK_ACCESS_SHADER_WRITE_BIT);
  });
  out_.read(out.data(), out.size() * sizeof(float));
  return out;
}

}  // namespace jz::gpu

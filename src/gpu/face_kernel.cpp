#include "gpu/face_kernel.h"

#include <algorithm>
#include <vector>

#include "core/error.h"

namespace jz::gpu {

FaceKernelGrid oneFloatPerFace(const Context& ctx, std::uint32_t faceCount) {
  constexpr std::uint32_t kGroupSize = 256;
  const std::uint32_t maxGroups =
      ctx.isCpuDevice() ? 64u : ctx.properties().limits.maxComputeWorkGroupCount[0];
  return {std::min((faceCount + kGroupSize - 1) / kGroupSize, maxGroups),
          VkDeviceSize(faceCount) * sizeof(float)};
}

FaceKernel::FaceKernel(Context& ctx, const TriangleSoup& soup, const FaceKernelShape& shape,
                       FaceKernelGridFn grid)
    : ctx_(ctx), mesh_(uploadTriangleCorners(ctx, soup)) {
  if (mesh_.faceCount == 0) return;
  grid_ = grid(ctx, mesh_.faceCount);
  output_ = Buffer(ctx, grid_.outputBytes, VK_BUFFER_USAGE_STORAGE_BUFFER_BIT,
                   MemoryUse::Readback);
  pipeline_ = std::make_unique<ComputePipeline>(ctx, shape.code, shape.inputs + 2,
                                                shape.pushConstantBytes);
  if (shape.inputs == 0) pipeline_->bindBuffers({&mesh_.buffer, &output_});
}

void FaceKernel::bindInputs(std::initializer_list<const Buffer*> inputs) {
  JZ_ASSERT(pipeline_, "a kernel on an empty mesh has nothing to bind");
  std::vector<const Buffer*> all{&mesh_.buffer};
  all.insert(all.end(), inputs.begin(), inputs.end());
  all.push_back(&output_);
  pipeline_->bindBuffers(all);
}

void FaceKernel::run(const void* push, void* out, VkDeviceSize bytes) {
  JZ_ASSERT(pipeline_, "a kernel on an empty mesh has nothing to run");
  ctx_.submitAndWait([&](VkCommandBuffer cmd) {
    pipeline_->recordDispatch(cmd, push, grid_.groups);
    barrierToHost(cmd, output_, VK_PIPELINE_STAGE_COMPUTE_SHADER_BIT, VK_ACCESS_SHADER_WRITE_BIT);
  });
  output_.read(out, bytes);
}

}  // namespace jz::gpu

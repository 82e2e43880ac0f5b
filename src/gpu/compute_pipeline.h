#pragma once
// A compute pipeline whose interface is one descriptor set of storage buffers
// (set 0, bindings 0..N-1) plus a push-constant block: the shape of every kernel in compute/.
#include <vulkan/vulkan.h>

#include <cstdint>
#include <initializer_list>
#include <span>

#include "gpu/buffer.h"
#include "gpu/context.h"
#include "gpu/handle.h"
#include "gpu/shader.h"

namespace jz::gpu {

class ComputePipeline {
 public:
  /// storageBuffers: number of bindings; pushConstantBytes: size of the push-constant block
  /// (multiple of 4, at most the device limit, 128 on lavapipe).
  ComputePipeline(Context& ctx, SpirvCode code, std::uint32_t storageBuffers,
                  std::uint32_t pushConstantBytes);
  ComputePipeline(const ComputePipeline&) = delete;
  ComputePipeline& operator=(const ComputePipeline&) = delete;

  /// Points bindings 0..N-1 at buffers (whole ranges), in order. Not while a dispatch that
  /// uses the set is pending (everything here waits on its fence, so that holds).
  void bindBuffers(std::initializer_list<const Buffer*> buffers) {
    bindBuffers(std::span(buffers.begin(), buffers.size()));
  }
  void bindBuffers(std::span<const Buffer* const> buffers);
  /// Records bind + push constants (pushConstantBytes from push) + dispatch of groupsX groups.
  void recordDispatch(VkCommandBuffer cmd, const void* push, std::uint32_t groupsX) const;

 private:
  Context& ctx_;
  std::uint32_t bindings_;
  std::uint32_t pushBytes_;
  // Destroyed in reverse: the pool (which frees set_), the pipeline, its layouts.
  Handle<vkDestroyDescriptorSetLayout> setLayout_;
  Handle<vkDestroyPipelineLayout> layout_;
  Handle<vkDestroyPipeline> pipeline_;
  Handle<vkDestroyDescriptorPool> pool_;
  VkDescriptorSet set_ = VK_NULL_HANDLE;
};

}  // namespace jz::gpu

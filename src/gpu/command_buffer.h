#pragma once
// An owning, move-only primary command buffer. Not a gpu::Handle: vkFreeCommandBuffers needs
// the pool as well as the device (and takes an array), so this keeps both.
#include <vulkan/vulkan.h>

namespace jz::gpu {

class CommandBuffer {
 public:
  CommandBuffer() = default;
  /// Allocates one primary command buffer from pool (which must outlive it). Throws
  /// jz::Error(GpuError).
  CommandBuffer(VkDevice device, VkCommandPool pool);
  ~CommandBuffer() { reset(); }
  CommandBuffer(CommandBuffer&& o) noexcept;
  CommandBuffer& operator=(CommandBuffer&& o) noexcept;
  CommandBuffer(const CommandBuffer&) = delete;
  CommandBuffer& operator=(const CommandBuffer&) = delete;

  [[nodiscard]] VkCommandBuffer get() const { return cmd_; }
  [[nodiscard]] explicit operator bool() const { return cmd_ != VK_NULL_HANDLE; }
  /// Frees it back to its pool now (if any) and leaves this empty.
  void reset() noexcept;

 private:
  VkDevice device_ = VK_NULL_HANDLE;
  VkCommandPool pool_ = VK_NULL_HANDLE;
  VkCommandBuffer cmd_ = VK_NULL_HANDLE;
};

}  // namespace jz::gpu

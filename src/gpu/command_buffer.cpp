#include "gpu/command_buffer.h"

#include <utility>

#include "gpu/vk_check.h"

namespace jz::gpu {

CommandBuffer::CommandBuffer(VkDevice device, VkCommandPool pool) : device_(device), pool_(pool) {
  VkCommandBufferAllocateInfo alloc{VK_STRUCTURE_TYPE_COMMAND_BUFFER_ALLOCATE_INFO};
  alloc.commandPool = pool;
  alloc.level = VK_COMMAND_BUFFER_LEVEL_PRIMARY;
  alloc.commandBufferCount = 1;
  JZ_VK_CHECK(vkAllocateCommandBuffers(device, &alloc, &cmd_));
}

CommandBuffer::CommandBuffer(CommandBuffer&& o) noexcept
    : device_(std::exchange(o.device_, VK_NULL_HANDLE)),
      pool_(std::exchange(o.pool_, VK_NULL_HANDLE)),
      cmd_(std::exchange(o.cmd_, VK_NULL_HANDLE)) {}

CommandBuffer& CommandBuffer::operator=(CommandBuffer&& o) noexcept {
  if (this != &o) {
    reset();
    device_ = std::exchange(o.device_, VK_NULL_HANDLE);
    pool_ = std::exchange(o.pool_, VK_NULL_HANDLE);
    cmd_ = std::exchange(o.cmd_, VK_NULL_HANDLE);
  }
  return *this;
}

void CommandBuffer::reset() noexcept {
  if (cmd_ != VK_NULL_HANDLE) vkFreeCommandBuffers(device_, pool_, 1, &cmd_);
  cmd_ = VK_NULL_HANDLE;
  device_ = VK_NULL_HANDLE;
  pool_ = VK_NULL_HANDLE;
}

}  // namespace jz::gpu

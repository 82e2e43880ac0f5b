#pragma once
// RAII VkBuffer with its own memory. The memory type is chosen by intended use, not assumed:
// lavapipe has one heap that is device-local and host-visible, a discrete GPU does not, so
// write() goes through a staging buffer when the memory cannot be mapped.
#include <vulkan/vulkan.h>

#include <cstddef>

#include "gpu/context.h"
#include "gpu/handle.h"

namespace jz::gpu {

enum class MemoryUse {
  DeviceLocal,  // read by shaders; mapped directly when the device-local memory is host-visible
  Upload,       // host writes, device reads (staging, per-call parameters)
  Readback,     // device writes, host reads (prefers host-cached memory)
};

class Buffer {
 public:
  Buffer() = default;
  /// size in bytes (> 0). Throws jz::Error(GpuError).
  Buffer(Context& ctx, VkDeviceSize size, VkBufferUsageFlags usage, MemoryUse use);
  Buffer(Buffer&& o) noexcept;
  Buffer& operator=(Buffer&& o) noexcept;
  Buffer(const Buffer&) = delete;
  Buffer& operator=(const Buffer&) = delete;

  [[nodiscard]] VkBuffer handle() const { return buffer_.get(); }
  [[nodiscard]] VkDeviceSize size() const { return size_; }
  [[nodiscard]] bool hostVisible() const { return mapped_ != nullptr; }
  /// Persistent mapping of the whole buffer; throws unless hostVisible().
  [[nodiscard]] void* mapped() const;

  /// Copies bytes [data, data+bytes) to offset. Mapped: memcpy (+ flush if not coherent);
  /// otherwise through a temporary staging buffer and a one-shot copy (waits).
  /// Must not race with device work that uses this buffer (the caller waited on it).
  void write(const void* data, VkDeviceSize bytes, VkDeviceSize offset = 0);
  /// The staging half of write(), public so tests can run it on lavapipe, whose device-local
  /// memory is always mappable: a host-visible staging buffer, a copy and a barrier that makes
  /// the copy visible to every later command. Waits.
  void writeStaged(const void* data, VkDeviceSize bytes, VkDeviceSize offset = 0);
  /// Copies bytes at offset to out; the device work that wrote them must have completed
  /// with a barrier to VK_ACCESS_HOST_READ_BIT. Throws unless hostVisible().
  void read(void* out, VkDeviceSize bytes, VkDeviceSize offset = 0) const;

 private:
  Context* ctx_ = nullptr;
  Handle<vkFreeMemory> memory_;     // freed after the buffer bound to it (unmaps implicitly)
  Handle<vkDestroyBuffer> buffer_;
  VkDeviceSize size_ = 0;
  VkBufferUsageFlags usage_ = 0;
  void* mapped_ = nullptr;
  bool coherent_ = true;
};

/// Barrier making shader/transfer writes to buffer visible to the host (before read()).
void barrierToHost(VkCommandBuffer cmd, const Buffer& buffer, VkPipelineStageFlags srcStage,
                   VkAccessFlags srcAccess);

}  // namespace jz::gpu

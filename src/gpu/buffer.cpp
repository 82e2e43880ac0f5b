#include "gpu/buffer.h"

#include <cstring>
#include <utility>

#include "core/error.h"
#include "gpu/vk_check.h"

namespace jz::gpu {
namespace {

// Non-coherent memory is flushed/invalidated in whole atoms.
VkMappedMemoryRange wholeRange(VkDeviceMemory memory) {
  VkMappedMemoryRange r{VK_STRUCTURE_TYPE_MAPPED_MEMORY_RANGE};
  r.memory = memory;
  r.offset = 0;
  r.size = VK_WHOLE_SIZE;
  return r;
}

}  // namespace

Buffer::Buffer(Context& ctx, VkDeviceSize size, VkBufferUsageFlags usage, MemoryUse use)
    : ctx_(&ctx), size_(size) {
  if (size == 0) throw Error(ErrorCode::Internal, "gpu::Buffer of size 0");
  if (use == MemoryUse::DeviceLocal) usage |= VK_BUFFER_USAGE_TRANSFER_DST_BIT;  // staging path
  usage_ = usage;
  VkBufferCreateInfo info{VK_STRUCTURE_TYPE_BUFFER_CREATE_INFO};
  info.size = size;
  info.usage = usage;
  info.sharingMode = VK_SHARING_MODE_EXCLUSIVE;
  VkDevice dev = ctx.device();
  VkBuffer buffer = VK_NULL_HANDLE;
  JZ_VK_CHECK(vkCreateBuffer(dev, &info, nullptr, &buffer));
  buffer_ = Handle<vkDestroyBuffer>(dev, buffer);
  // A throw from here on destroys what the handles hold (the members are constructed).
  VkMemoryRequirements req;
  vkGetBufferMemoryRequirements(dev, buffer, &req);
  VkMemoryPropertyFlags required = 0, preferred = 0;
  switch (use) {
    case MemoryUse::DeviceLocal:
      required = VK_MEMORY_PROPERTY_DEVICE_LOCAL_BIT;
      preferred = VK_MEMORY_PROPERTY_DEVICE_LOCAL_BIT | VK_MEMORY_PROPERTY_HOST_VISIBLE_BIT |
                  VK_MEMORY_PROPERTY_HOST_COHERENT_BIT;
      break;
    case MemoryUse::Upload:
      required = VK_MEMORY_PROPERTY_HOST_VISIBLE_BIT;
      preferred = VK_MEMORY_PROPERTY_HOST_VISIBLE_BIT | VK_MEMORY_PROPERTY_HOST_COHERENT_BIT;
      break;
    case MemoryUse::Readback:
      required = VK_MEMORY_PROPERTY_HOST_VISIBLE_BIT;
      preferred = VK_MEMORY_PROPERTY_HOST_VISIBLE_BIT | VK_MEMORY_PROPERTY_HOST_CACHED_BIT;
      break;
  }
  const std::uint32_t type = ctx.findMemoryType(req.memoryTypeBits, required, preferred);
  const VkMemoryPropertyFlags flags = ctx.memoryProperties().memoryTypes[type].propertyFlags;
  VkMemoryAllocateInfo alloc{VK_STRUCTURE_TYPE_MEMORY_ALLOCATE_INFO};
  alloc.allocationSize = req.size;
  alloc.memoryTypeIndex = type;
  VkDeviceMemory memory = VK_NULL_HANDLE;
  JZ_VK_CHECK(vkAllocateMemory(dev, &alloc, nullptr, &memory));
  memory_ = Handle<vkFreeMemory>(dev, memory);
  JZ_VK_CHECK(vkBindBufferMemory(dev, buffer, memory, 0));
  if (flags & VK_MEMORY_PROPERTY_HOST_VISIBLE_BIT) {
    JZ_VK_CHECK(vkMapMemory(dev, memory, 0, VK_WHOLE_SIZE, 0, &mapped_));
    coherent_ = (flags & VK_MEMORY_PROPERTY_HOST_COHERENT_BIT) != 0;
  }
}

Buffer::Buffer(Buffer&& o) noexcept { *this = std::move(o); }

Buffer& Buffer::operator=(Buffer&& o) noexcept {
  if (this != &o) {
    buffer_ = std::move(o.buffer_);  // the buffer before its memory, as the destructor does
    memory_ = std::move(o.memory_);
    ctx_ = std::exchange(o.ctx_, nullptr);
    size_ = std::exchange(o.size_, 0);
    usage_ = o.usage_;
    mapped_ = std::exchange(o.mapped_, nullptr);
    coherent_ = o.coherent_;
  }
  return *this;
}

void* Buffer::mapped() const {
  if (!mapped_) throw Error(ErrorCode::Internal, "gpu::Buffer is not host-visible");
  return mapped_;
}

void Buffer::write(const void* data, VkDeviceSize bytes, VkDeviceSize offset) {
  if (offset + bytes > size_) throw Error(ErrorCode::Internal, "gpu::Buffer::write out of range");
  if (bytes == 0) return;
  if (mapped_) {
    std::memcpy(static_cast<char*>(mapped_) + offset, data, bytes);
    if (!coherent_) {
      const VkMappedMemoryRange r = wholeRange(memory_.get());
      JZ_VK_CHECK(vkFlushMappedMemoryRanges(ctx_->device(), 1, &r));
    }
    return;
  }
  writeStaged(data, bytes, offset);
}

void Buffer::writeStaged(const void* data, VkDeviceSize bytes, VkDeviceSize offset) {
  if (offset + bytes > size_) throw Error(ErrorCode::Internal, "gpu::Buffer::write out of range");
  if (bytes == 0) return;
  if (!(usage_ & VK_BUFFER_USAGE_TRANSFER_DST_BIT))
    throw Error(ErrorCode::Internal, "gpu::Buffer::writeStaged needs TRANSFER_DST usage");
  Buffer staging(*ctx_, bytes, VK_BUFFER_USAGE_TRANSFER_SRC_BIT, MemoryUse::Upload);
  staging.write(data, bytes);
  ctx_->submitAndWait([&](VkCommandBuffer cmd) {
    VkBufferCopy copy{0, offset, bytes};
    vkCmdCopyBuffer(cmd, staging.handle(), buffer_.get(), 1, &copy);
    // Later submissions read the copy: make it available to every stage.
    VkMemoryBarrier barrier{VK_STRUCTURE_TYPE_MEMORY_BARRIER};
    barrier.srcAccessMask = VK_ACCESS_TRANSFER_WRITE_BIT;
    barrier.dstAccessMask =
        VK_ACCESS_MEMORY_READ_BIT | VK_ACCESS_MEMORY_WRITE_BIT | VK_ACCESS_HOST_READ_BIT;
    vkCmdPipelineBarrier(cmd, VK_PIPELINE_STAGE_TRANSFER_BIT,
                         VK_PIPELINE_STAGE_ALL_COMMANDS_BIT | VK_PIPELINE_STAGE_HOST_BIT, 0, 1,
                         &barrier, 0, nullptr, 0, nullptr);
  });
}

void Buffer::read(void* out, VkDeviceSize bytes, VkDeviceSize offset) const {
  if (offset + bytes > size_) throw Error(ErrorCode::Internal, "gpu::Buffer::read out of range");
  if (!mapped_) throw Error(ErrorCode::Internal, "gpu::Buffer::read needs a host-visible buffer");
  if (!coherent_) {
    const VkMappedMemoryRange r = wholeRange(memory_.get());
    JZ_VK_CHECK(vkInvalidateMappedMemoryRanges(ctx_->device(), 1, &r));
  }
  std::memcpy(out, static_cast<const char*>(mapped_) + offset, bytes);
}

void barrierToHost(VkCommandBuffer cmd, const Buffer& buffer, VkPipelineStageFlags srcStage,
                   VkAccessFlags srcAccess) {
  VkBufferMemoryBarrier b{VK_STRUCTURE_TYPE_BUFFER_MEMORY_BARRIER};
  b.srcAccessMask = srcAccess;
  b.dstAccessMask = VK_ACCESS_HOST_READ_BIT;
  b.srcQueueFamilyIndex = VK_QUEUE_FAMILY_IGNORED;
  b.dstQueueFamilyIndex = VK_QUEUE_FAMILY_IGNORED;
  b.buffer = buffer.handle();
  b.offset = 0;
  b.size = VK_WHOLE_SIZE;
  vkCmdPipelineBarrier(cmd, srcStage, VK_PIPELINE_STAGE_HOST_BIT, 0, 0, nullptr, 1, &b, 0,
                       nullptr);
}

}  // namespace jz::gpu

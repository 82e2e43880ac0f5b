#include "gpu/image.h"

#include <string>
#include <utility>

#include "core/error.h"
#include "gpu/vk_check.h"

namespace jz::gpu {

void requireFormatFeatures(const Context& ctx, VkFormat format, VkFormatFeatureFlags features,
                           const char* what) {
  VkFormatProperties p;
  vkGetPhysicalDeviceFormatProperties(ctx.physicalDevice(), format, &p);
  if ((p.optimalTilingFeatures & features) != features)
    throw Error(ErrorCode::GpuError, std::string(what) + ": format " + std::to_string(format) +
                                         " lacks the needed features on " + ctx.deviceName());
}

Image::Image(Context& ctx, VkExtent2D extent, VkFormat format, VkImageUsageFlags usage,
             VkImageAspectFlags aspect)
    : ctx_(&ctx), format_(format), extent_(extent), aspect_(aspect) {
  if (extent.width == 0 || extent.height == 0)
    throw Error(ErrorCode::InvalidArgument, "image size must be positive");
  VkDevice dev = ctx.device();
  VkImageCreateInfo info{VK_STRUCTURE_TYPE_IMAGE_CREATE_INFO};
  info.imageType = VK_IMAGE_TYPE_2D;
  info.format = format;
  info.extent = {extent.width, extent.height, 1};
  info.mipLevels = 1;
  info.arrayLayers = 1;
  info.samples = VK_SAMPLE_COUNT_1_BIT;
  info.tiling = VK_IMAGE_TILING_OPTIMAL;
  info.usage = usage;
  info.sharingMode = VK_SHARING_MODE_EXCLUSIVE;
  info.initialLayout = VK_IMAGE_LAYOUT_UNDEFINED;
  JZ_VK_CHECK(vkCreateImage(dev, &info, nullptr, &image_));
  try {
    VkMemoryRequirements req;
    vkGetImageMemoryRequirements(dev, image_, &req);
    VkMemoryAllocateInfo alloc{VK_STRUCTURE_TYPE_MEMORY_ALLOCATE_INFO};
    alloc.allocationSize = req.size;
    alloc.memoryTypeIndex = ctx.findMemoryType(req.memoryTypeBits,
                                               VK_MEMORY_PROPERTY_DEVICE_LOCAL_BIT);
    JZ_VK_CHECK(vkAllocateMemory(dev, &alloc, nullptr, &memory_));
    JZ_VK_CHECK(vkBindImageMemory(dev, image_, memory_, 0));

    VkImageViewCreateInfo viewInfo{VK_STRUCTURE_TYPE_IMAGE_VIEW_CREATE_INFO};
    viewInfo.image = image_;
    viewInfo.viewType = VK_IMAGE_VIEW_TYPE_2D;
    viewInfo.format = format;
    viewInfo.subresourceRange = {aspect, 0, 1, 0, 1};
    JZ_VK_CHECK(vkCreateImageView(dev, &viewInfo, nullptr, &view_));
  } catch (...) {
    release();
    throw;
  }
}

Image::~Image() { release(); }

Image::Image(Image&& o) noexcept { *this = std::move(o); }

Image& Image::operator=(Image&& o) noexcept {
  if (this != &o) {
    release();
    ctx_ = std::exchange(o.ctx_, nullptr);
    image_ = std::exchange(o.image_, VK_NULL_HANDLE);
    memory_ = std::exchange(o.memory_, VK_NULL_HANDLE);
    view_ = std::exchange(o.view_, VK_NULL_HANDLE);
    format_ = o.format_;
    extent_ = o.extent_;
    aspect_ = o.aspect_;
  }
  return *this;
}

void Image::release() {
  if (!ctx_) return;
  VkDevice dev = ctx_->device();
  if (view_) vkDestroyImageView(dev, view_, nullptr);
  if (image_) vkDestroyImage(dev, image_, nullptr);
  if (memory_) vkFreeMemory(dev, memory_, nullptr);
  view_ = VK_NULL_HANDLE;
  image_ = VK_NULL_HANDLE;
  memory_ = VK_NULL_HANDLE;
  ctx_ = nullptr;
}

}  // namespace jz::gpu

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

Image attachmentImage(Context& ctx, VkExtent2D extent, VkFormat format, VkImageUsageFlags extra) {
  switch (format) {
    case VK_FORMAT_D16_UNORM:
    case VK_FORMAT_X8_D24_UNORM_PACK32:
    case VK_FORMAT_D32_SFLOAT:
    case VK_FORMAT_D16_UNORM_S8_UINT:
    case VK_FORMAT_D24_UNORM_S8_UINT:
    case VK_FORMAT_D32_SFLOAT_S8_UINT:
      return Image(ctx, extent, format, extra | VK_IMAGE_USAGE_DEPTH_STENCIL_ATTACHMENT_BIT,
                   VK_IMAGE_ASPECT_DEPTH_BIT);
    default:
      return Image(ctx, extent, format, extra | VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT,
                   VK_IMAGE_ASPECT_COLOR_BIT);
  }
}

Handle<vkDestroyImageView> createImageView(VkDevice device, VkImage image, VkFormat format,
                                           VkImageAspectFlags aspect) {
  VkImageViewCreateInfo info{VK_STRUCTURE_TYPE_IMAGE_VIEW_CREATE_INFO};
  info.image = image;
  info.viewType = VK_IMAGE_VIEW_TYPE_2D;
  info.format = format;
  info.subresourceRange = {aspect, 0, 1, 0, 1};
  VkImageView view = VK_NULL_HANDLE;
  JZ_VK_CHECK(vkCreateImageView(device, &info, nullptr, &view));
  return Handle<vkDestroyImageView>(device, view);
}

Image::Image(Context& ctx, VkExtent2D extent, VkFormat format, VkImageUsageFlags usage,
             VkImageAspectFlags aspect)
    : format_(format), extent_(extent), aspect_(aspect) {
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
  VkImage image = VK_NULL_HANDLE;
  JZ_VK_CHECK(vkCreateImage(dev, &info, nullptr, &image));
  image_ = Handle<vkDestroyImage>(dev, image);
  // A throw from here on destroys what the handles hold (the members are constructed).
  VkMemoryRequirements req;
  vkGetImageMemoryRequirements(dev, image, &req);
  VkMemoryAllocateInfo alloc{VK_STRUCTURE_TYPE_MEMORY_ALLOCATE_INFO};
  alloc.allocationSize = req.size;
  alloc.memoryTypeIndex = ctx.findMemoryType(req.memoryTypeBits,
                                             VK_MEMORY_PROPERTY_DEVICE_LOCAL_BIT);
  VkDeviceMemory memory = VK_NULL_HANDLE;
  JZ_VK_CHECK(vkAllocateMemory(dev, &alloc, nullptr, &memory));
  memory_ = Handle<vkFreeMemory>(dev, memory);
  JZ_VK_CHECK(vkBindImageMemory(dev, image, memory, 0));
  view_ = createImageView(dev, image, format, aspect);
}

Image::Image(Image&& o) noexcept { *this = std::move(o); }

Image& Image::operator=(Image&& o) noexcept {
  if (this != &o) {
    view_ = std::move(o.view_);  // in the destructor's order: view, image, memory
    image_ = std::move(o.image_);
    memory_ = std::move(o.memory_);
    format_ = o.format_;
    extent_ = o.extent_;
    aspect_ = o.aspect_;
  }
  return *this;
}

VkImageMemoryBarrier imageBarrier(VkImage image, VkImageAspectFlags aspect, VkImageLayout from, VkImageLayout to,
                                  VkAccessFlags src, VkAccessFlags dst) {
  VkImageMemoryBarrier b{VK_STRUCTURE_TYPE_IMAGE_MEMORY_BARRIER};
  b.srcAccessMask = src;
  b.dstAccessMask = dst;
  b.oldLayout = from;
  b.newLayout = to;
  b.srcQueueFamilyIndex = b.dstQueueFamilyIndex = VK_QUEUE_FAMILY_IGNORED;
  b.image = image;
  b.subresourceRange = {aspect, 0, 1, 0, 1};
  return b;
}

}  // namespace jz::gpu

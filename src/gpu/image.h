#pragma once
// RAII 2D VkImage in device-local memory with one view over all of it (a render target).
#include <vulkan/vulkan.h>

#include "gpu/context.h"
#include "gpu/handle.h"

namespace jz::gpu {

class Image {
 public:
  Image() = default;
  /// Throws jz::Error(GpuError), also when format cannot be used with usage (optimal tiling).
  Image(Context& ctx, VkExtent2D extent, VkFormat format, VkImageUsageFlags usage,
        VkImageAspectFlags aspect);
  Image(Image&& o) noexcept;
  Image& operator=(Image&& o) noexcept;
  Image(const Image&) = delete;
  Image& operator=(const Image&) = delete;

  [[nodiscard]] VkImage handle() const { return image_.get(); }
  [[nodiscard]] VkImageView view() const { return view_.get(); }
  [[nodiscard]] VkFormat format() const { return format_; }
  [[nodiscard]] VkExtent2D extent() const { return extent_; }
  [[nodiscard]] VkImageAspectFlags aspect() const { return aspect_; }

 private:
  // Destroyed bottom-up: the view, the image, then its memory.
  Handle<vkFreeMemory> memory_;
  Handle<vkDestroyImage> image_;
  Handle<vkDestroyImageView> view_;
  VkFormat format_ = VK_FORMAT_UNDEFINED;
  VkExtent2D extent_{0, 0};
  VkImageAspectFlags aspect_ = 0;
};

/// A 2D view of all of image (one mip level, one layer). Throws jz::Error(GpuError).
Handle<vkDestroyImageView> createImageView(VkDevice device, VkImage image, VkFormat format,
                                           VkImageAspectFlags aspect);

/// An image a render pass draws into (a colour attachment, or a depth attachment with the
/// depth aspect for a depth format) with usage extra besides (transfers). Throws as Image.
Image attachmentImage(Context& ctx, VkExtent2D extent, VkFormat format, VkImageUsageFlags extra);

/// A layout transition (and access hand-over) of the one mip level and layer of image, queue
/// families ignored: what every copy to and from the viewer's and renderer's images records.
VkImageMemoryBarrier imageBarrier(VkImage image, VkImageAspectFlags aspect, VkImageLayout from, VkImageLayout to,
                                  VkAccessFlags src, VkAccessFlags dst);

/// Throws GpuError unless format supports every feature in features with optimal tiling.
void requireFormatFeatures(const Context& ctx, VkFormat format, VkFormatFeatureFlags features,
                           const char* what);

}  // namespace jz::gpu

#pragma once
// RAII 2D VkImage in device-local memory with one view over all of it (a render target).
#include <vulkan/vulkan.h>

#include "gpu/context.h"

namespace jz::gpu {

class Image {
 public:
  Image() = default;
  /// Throws jz::Error(GpuError), also when format cannot be used with usage (optimal tiling).
  Image(Context& ctx, VkExtent2D extent, VkFormat format, VkImageUsageFlags usage,
        VkImageAspectFlags aspect);
  ~Image();
  Image(Image&& o) noexcept;
  Image& operator=(Image&& o) noexcept;
  Image(const Image&) = delete;
  Image& operator=(const Image&) = delete;

  [[nodiscard]] VkImage handle() const { return image_; }
  [[nodiscard]] VkImageView view() const { return view_; }
  [[nodiscard]] VkFormat format() const { return format_; }
  [[nodiscard]] VkExtent2D extent() const { return extent_; }
  [[nodiscard]] VkImageAspectFlags aspect() const { return aspect_; }

 private:
  void release();

  Context* ctx_ = nullptr;
  VkImage image_ = VK_NULL_HANDLE;
  VkDeviceMemory memory_ = VK_NULL_HANDLE;
  VkImageView view_ = VK_NULL_HANDLE;
  VkFormat format_ = VK_FORMAT_UNDEFINED;
  VkExtent2D extent_{0, 0};
  VkImageAspectFlags aspect_ = 0;
};

/// Throws GpuError unless format supports every feature in features with optimal tiling.
void requireFormatFeatures(const Context& ctx, VkFormat format, VkFormatFeatureFlags features,
                           const char* what);

}  // namespace jz::gpu

#pragma once
// A swapchain on the context's presentation surface (ContextOptions::createSurface). Each
// image gets its own render-finished semaphore: a semaphore signalled for image i may still be
// waited on by the presentation engine when another image is acquired.
// FIFO is requested, but some presentation engines (Xvfb) do not hold it to the refresh rate,
// so the caller caps its frame rate itself.
#include <vulkan/vulkan.h>

#include <cstdint>
#include <optional>
#include <vector>

#include "gpu/context.h"
#include "gpu/handle.h"

namespace jz::gpu {

class Swapchain {
 public:
  /// extent: the window's framebuffer size in pixels (clamped to what the surface allows).
  /// Throws jz::Error(GpuError) when the context has no surface or no usable format.
  Swapchain(Context& ctx, VkExtent2D extent);
  ~Swapchain();
  Swapchain(const Swapchain&) = delete;
  Swapchain& operator=(const Swapchain&) = delete;

  /// Remakes the swapchain (window resized, or out of date). Waits for the device.
  void recreate(VkExtent2D extent);

  [[nodiscard]] VkFormat format() const { return format_; }
  [[nodiscard]] VkExtent2D extent() const { return extent_; }
  [[nodiscard]] std::uint32_t imageCount() const { return std::uint32_t(images_.size()); }
  [[nodiscard]] std::uint32_t minImageCount() const { return minImageCount_; }
  [[nodiscard]] VkImage image(std::uint32_t i) const { return images_[i]; }
  [[nodiscard]] VkImageView view(std::uint32_t i) const { return views_[i].get(); }
  /// Whether images can be copied out (screenshots).
  [[nodiscard]] bool canCopyOut() const { return transferSrc_; }
  /// Whether images can be copied into (the viewer's cached frame).
  [[nodiscard]] bool canCopyIn() const { return transferDst_; }
  /// Increases on every recreate(): framebuffers built on the old images must be remade.
  [[nodiscard]] std::uint64_t generation() const { return generation_; }

  /// Acquires the next image, signalling imageAvailable. nullopt when the swapchain is out of
  /// date (recreate and try again).
  std::optional<std::uint32_t> acquire(VkSemaphore imageAvailable);
  /// The semaphore the frame's submission signals and presentation waits on, for image i.
  [[nodiscard]] VkSemaphore renderFinished(std::uint32_t i) const {
    return renderFinished_[i].get();
  }
  /// Presents image i after renderFinished(i). false when out of date or suboptimal.
  bool present(std::uint32_t i);

 private:
  void create(VkExtent2D extent, VkSwapchainKHR old);
  void destroyImages();

  Context& ctx_;
  Handle<vkDestroySwapchainKHR> swapchain_;  // destroyed after the views of its images
  VkFormat format_ = VK_FORMAT_UNDEFINED;
  VkExtent2D extent_{0, 0};
  std::uint32_t minImageCount_ = 2;
  bool transferSrc_ = false;
  bool transferDst_ = false;
  std::uint64_t generation_ = 0;
  std::vector<VkImage> images_;  // owned by the swapchain
  std::vector<Handle<vkDestroyImageView>> views_;
  std::vector<Handle<vkDestroySemaphore>> renderFinished_;
};

}  // namespace jz::gpu

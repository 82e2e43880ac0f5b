#pragma once
// The mesh pass drawn straight into swapchain images (the viewer): the colour attachment is
// the swapchain image, triangle ID and depth are shared images (one frame in flight) copied
// into host-visible buffers after each frame, so a click is resolved by the same reverse
// projection as the headless path (render/reverse_projection.h) against what is on screen.
#include <vulkan/vulkan.h>

#include <vector>

#include "gpu/buffer.h"
#include "gpu/context.h"
#include "gpu/image.h"
#include "gpu/swapchain.h"
#include "render/frame.h"
#include "render/mesh_pass.h"

namespace jz::render {

/// Formats of a mesh pass that draws into a swapchain of colour format colorFormat: colour
/// stays a colour attachment (the UI is drawn over it next), ID and depth end ready to copy.
/// load: the pass draws over contents restored by ScreenTarget::recordRestore.
MeshPassFormats screenPassFormats(VkFormat colorFormat, bool load = false);
/// Formats of the pass that draws the cached frame (ScreenTarget::cacheFramebuffer).
MeshPassFormats cachePassFormats(VkFormat colorFormat);

class ScreenTarget {
 public:
  /// pass must be made with screenPassFormats(swapchain.format()). With cachePass (made with
  /// cachePassFormats), the target also keeps a cached frame: colour, ID and depth drawn once
  /// and copied onto the screen each frame while only an overlay changes (needs a swapchain
  /// that can be copied into).
  ScreenTarget(gpu::Context& ctx, const MeshPass& pass, const gpu::Swapchain& swapchain,
               const MeshPass* cachePass = nullptr);
  ~ScreenTarget();
  ScreenTarget(const ScreenTarget&) = delete;
  ScreenTarget& operator=(const ScreenTarget&) = delete;

  [[nodiscard]] VkExtent2D extent() const { return extent_; }
  [[nodiscard]] std::uint64_t swapchainGeneration() const { return generation_; }
  [[nodiscard]] VkFramebuffer framebuffer(std::uint32_t image) const { return framebuffers_[image]; }
  /// After the mesh pass ended: copy triangle ID and depth out (and make them host-visible).
  void recordCopyOut(VkCommandBuffer cmd) const;
  /// After that copy completed: depth and triangle IDs into frame (rgba left empty).
  void read(Frame& frame) const;

  [[nodiscard]] bool hasCache() const { return cacheFramebuffer_ != VK_NULL_HANDLE; }
  /// The framebuffer of the cached frame (for the cache pass).
  [[nodiscard]] VkFramebuffer cacheFramebuffer() const { return cacheFramebuffer_; }
  /// After the cache pass (in this or an earlier submission): copies the cached colour, ID
  /// and depth into swapchain image `image` and the screen's ID and depth images, leaving them
  /// in TRANSFER_DST_OPTIMAL for a pass made with screenPassFormats(format, true).
  void recordRestore(VkCommandBuffer cmd, VkImage image) const;

 private:
  gpu::Context& ctx_;
  VkExtent2D extent_;
  std::uint64_t generation_ = 0;
  gpu::Image triangleId_, depth_;
  gpu::Buffer triangleIdOut_, depthOut_;
  std::vector<VkFramebuffer> framebuffers_;
  gpu::Image cacheColor_, cacheId_, cacheDepth_;
  VkFramebuffer cacheFramebuffer_ = VK_NULL_HANDLE;
};

}  // namespace jz::render

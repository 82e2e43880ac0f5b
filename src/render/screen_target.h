#pragma once
// The mesh pass drawn straight into swapchain images (the viewer): the colour attachment is
// the swapchain image, triangle ID and depth are shared images (one frame in flight) copied
// into host-visible buffers after each frame, so a click is resolved by the same reverse
// projection as the headless path (render/reverse_projection.h) against what is on screen.
#include <vulkan/vulkan.h>

#include <vector>

#include "gpu/buffer.h"
#include "gpu/context.h"
#include "gpu/handle.h"
#include "gpu/image.h"
#include "gpu/swapchain.h"
#include "render/frame.h"
#include "render/mesh_pass.h"

namespace jz::render {

/// Formats of a mesh pass that draws into a swapchain of colour format colorFormat: colour
/// stays a colour attachment (the UI is drawn over it next), ID and depth end ready to copy.
/// load: the pass draws over contents restored by ScreenTarget::recordRestore.
MeshPassFormats screenPassFormats(VkFormat colorFormat, bool load = false);
/// Formats of the pass that draws the cached frame (ScreenTarget::cacheFramebuffer), and of
/// the reduced frame from a clear (ScreenTarget::reducedFramebuffer).
MeshPassFormats cachePassFormats(VkFormat colorFormat);

class ScreenTarget {
 public:
  /// pass must be made with screenPassFormats(swapchain.format()). With cachePass (made with
  /// cachePassFormats), the target also keeps a cached frame: colour, ID and depth drawn once
  /// and copied onto the screen each frame while only an overlay changes (needs a swapchain
  /// that can be copied into).
  ///
  /// Adaptive resolution (reducedScale < 1, with a cachePass): while something moves the 3D
  /// pass is drawn into a frame of its own at reducedScale of the screen's size (colour, ID,
  /// depth), blitted with a linear filter onto the swapchain image; ID and
  /// depth are copied out at the reduced size for picking. Needs a swapchain that can be
  /// blitted into; hasReduced() says whether it is there.
  ScreenTarget(gpu::Context& ctx, const MeshPass& pass, const gpu::Swapchain& swapchain,
               const MeshPass* cachePass = nullptr, double reducedScale = 1.0);
  ScreenTarget(const ScreenTarget&) = delete;
  ScreenTarget& operator=(const ScreenTarget&) = delete;

  [[nodiscard]] VkExtent2D extent() const { return extent_; }
  [[nodiscard]] std::uint64_t swapchainGeneration() const { return generation_; }
  [[nodiscard]] VkFramebuffer framebuffer(std::uint32_t image) const { return framebuffers_[image].get(); }
  /// After the mesh pass ended: copy triangle ID and depth out (and make them host-visible):
  /// those of the screen, of the reduced frame, or of the cached frame (the model without the
  /// overlays drawn over it: what a drag picks on).
  enum class CopyFrom { Screen, Reduced, Cache };
  void recordCopyOut(VkCommandBuffer cmd, CopyFrom from = CopyFrom::Screen);
  /// After that copy completed: depth and triangle IDs into frame (rgba left empty), at the
  /// size of what was copied out.
  void read(Frame& frame) const;

  [[nodiscard]] bool hasCache() const { return static_cast<bool>(cacheFramebuffer_); }
  /// The framebuffer of the cached frame (for the cache pass).
  [[nodiscard]] VkFramebuffer cacheFramebuffer() const { return cacheFramebuffer_.get(); }
  /// The cached colour image (TRANSFER_SRC_OPTIMAL between passes, TRANSFER_DST usage): the
  /// viewer draws the look's host parts on it (render/host_look.h).
  [[nodiscard]] VkImage cacheColorImage() const { return cacheColor_.handle(); }
  /// After the cache pass (in this or an earlier submission): copies the cached colour, ID
  /// and depth into swapchain image `image` and the screen's ID and depth images, leaving them
  /// in TRANSFER_DST_OPTIMAL for a pass made with screenPassFormats(format, true).
  /// restoreId false: the ID image is only made ready, its contents left undefined (nothing
  /// reads the IDs of an overlay frame when picking reads the cached frame's).
  void recordRestore(VkCommandBuffer cmd, VkImage image, bool restoreId = true) const;

  /// The composite: the cached frame with the UI drawn over it once (by the caller, into
  /// compositeView() after recordCompositeFromCache), so that a frame in which only an overlay
  /// moves redraws overlay and UI inside the overlay's rectangle only. Needs hasCache().
  [[nodiscard]] VkImageView compositeView() const { return compositeColor_.view(); }
  /// The cached colour into the composite, left in COLOR_ATTACHMENT_OPTIMAL for the UI pass
  /// (which must end it in TRANSFER_SRC_OPTIMAL).
  void recordCompositeFromCache(VkCommandBuffer cmd) const;
  /// The composite into swapchain image `image`, and inside `dirty` (the rectangle the overlays
  /// will cover) the cached colour and depth again (the model without the UI), into `image`
  /// and the screen's depth image; ID made ready, undefined. Leaves them as recordRestore does.
  /// Outside `dirty` the screen's depth is undefined: draw only inside it.
  void recordDirtyRestore(VkCommandBuffer cmd, VkImage image, const VkRect2D& dirty) const;

  [[nodiscard]] bool hasReduced() const { return static_cast<bool>(reducedFramebuffer_); }
  [[nodiscard]] VkExtent2D reducedExtent() const { return reducedExtent_; }
  /// The reduced frame (for the cache pass, from a clear).
  [[nodiscard]] VkFramebuffer reducedFramebuffer() const { return reducedFramebuffer_.get(); }
  /// After a pass into the reduced frame: its colour scaled onto swapchain image `image`, left
  /// in COLOR_ATTACHMENT_OPTIMAL for the UI pass (its old contents are discarded).
  void recordReducedBlit(VkCommandBuffer cmd, VkImage image) const;

 private:
  // Each framebuffer is declared after the images it views, so it is destroyed before them.
  using Framebuffer = gpu::Handle<vkDestroyFramebuffer>;
  VkExtent2D extent_;
  std::uint64_t generation_ = 0;
  gpu::Image triangleId_, depth_;
  gpu::Buffer triangleIdOut_, depthOut_;
  std::vector<Framebuffer> framebuffers_;  // one a swapchain image
  gpu::Image cacheColor_, cacheId_, cacheDepth_, compositeColor_;
  Framebuffer cacheFramebuffer_;
  VkExtent2D reducedExtent_{0, 0};
  gpu::Image reducedColor_, reducedId_, reducedDepth_;
  Framebuffer reducedFramebuffer_;
  VkExtent2D outExtent_{0, 0};  // of the last copy out
};

}  // namespace jz::render

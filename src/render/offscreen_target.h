#pragma once
// Offscreen attachments of the mesh pass (colour, triangle ID, depth) with a framebuffer and
// host-visible buffers they are copied into. Copying through buffers with bufferRowLength 0
// packs rows tightly, so the host never sees a driver's rowPitch (a linear image mapped
// directly would have to honour it, as Sascha Willems' renderheadless does).
#include <vulkan/vulkan.h>

#include "gpu/buffer.h"
#include "gpu/context.h"
#include "gpu/handle.h"
#include "gpu/image.h"
#include "render/frame.h"
#include "render/mesh_pass.h"

namespace jz::render {

struct FrameParts {
  bool color = true;
  bool depth = true;
  bool triangleId = true;
};

class OffscreenTarget {
 public:
  OffscreenTarget(gpu::Context& ctx, const MeshPass& pass, VkExtent2D extent);
  OffscreenTarget(const OffscreenTarget&) = delete;
  OffscreenTarget& operator=(const OffscreenTarget&) = delete;

  [[nodiscard]] VkExtent2D extent() const { return extent_; }
  [[nodiscard]] VkFramebuffer framebuffer() const { return framebuffer_.get(); }
  /// After the render pass ended (attachments in TRANSFER_SRC_OPTIMAL): copy the wanted
  /// attachments into the readback buffers and make them visible to the host.
  void recordCopyOut(VkCommandBuffer cmd, const FrameParts& parts) const;
  /// After the copy completed: fill the wanted parts of frame (resized to the extent, so a
  /// frame of the same size keeps its storage); parts not wanted are emptied.
  void read(Frame& frame, const FrameParts& parts) const;

 private:
  VkExtent2D extent_;
  gpu::Image color_, triangleId_, depth_;
  gpu::Buffer colorOut_, triangleIdOut_, depthOut_;
  gpu::Handle<vkDestroyFramebuffer> framebuffer_;  // last: destroyed before the images
};

}  // namespace jz::render

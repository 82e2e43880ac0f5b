#pragma once
// The parts of a look that `jianzhi render` draws on the host after readback (the background
// image and the silhouette outline, RenderOptions::backgroundImage and silhouetteOutline) on
// a frame kept on the GPU (the viewer's cached frame): its colour read back, the same host
// functions applied (compositeBackground, drawSilhouetteOutline: no second implementation),
// the result copied back into the image.
#include <vulkan/vulkan.h>

#include "gpu/buffer.h"
#include "gpu/context.h"
#include "render/frame.h"
#include "render/mesh_renderer.h"

namespace jz::render {

/// Whether options has parts drawn on the host.
[[nodiscard]] inline bool hasHostLook(const RenderOptions& options) {
  return options.backgroundImage != nullptr || options.silhouetteOutline;
}

class HostLook {
 public:
  explicit HostLook(gpu::Context& ctx) : ctx_(ctx) {}

  /// After a pass that left `image` (8-bit RGBA or BGRA colour, bgra saying which) in
  /// TRANSFER_SRC_OPTIMAL: its colour into a host-visible buffer.
  void recordReadColour(VkCommandBuffer cmd, VkImage image, VkExtent2D extent, bool bgra);
  /// After that copy completed: frame.rgba from it (frame.triangleId must hold the same
  /// frame's IDs), options' host parts drawn on it as MeshRenderer::renderInto draws them,
  /// and the result staged for recordWriteColour.
  void apply(Frame& frame, const RenderOptions& options);
  /// The staged result into `image`, which is left in TRANSFER_SRC_OPTIMAL (needs
  /// TRANSFER_DST usage), visible to later transfers.
  void recordWriteColour(VkCommandBuffer cmd, VkImage image) const;

 private:
  gpu::Context& ctx_;
  gpu::Buffer buffer_;  // the colour both ways
  VkExtent2D extent_{0, 0};
  bool bgra_ = false;
};

}  // namespace jz::render

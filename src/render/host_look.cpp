#include "render/host_look.h"

#include <utility>

#include "core/error.h"
#include "gpu/image.h"
#include "render/silhouette_outline.h"

namespace jz::render {
namespace {

VkBufferImageCopy wholeImage(VkExtent2D e) {
  VkBufferImageCopy region{};
  region.imageSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, 1};
  region.imageExtent = {e.width, e.height, 1};
  return region;
}

}  // namespace

void HostLook::recordReadColour(VkCommandBuffer cmd, VkImage image, VkExtent2D extent, bool bgra) {
  const VkDeviceSize bytes = VkDeviceSize(extent.width) * extent.height * 4;
  if (buffer_.size() != bytes)
    buffer_ = gpu::Buffer(ctx_, bytes, VK_BUFFER_USAGE_TRANSFER_DST_BIT | VK_BUFFER_USAGE_TRANSFER_SRC_BIT,
                          gpu::MemoryUse::Readback);
  extent_ = extent;
  bgra_ = bgra;
  const VkBufferImageCopy region = wholeImage(extent);
  vkCmdCopyImageToBuffer(cmd, image, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, buffer_.handle(), 1, &region);
  VkMemoryBarrier b{VK_STRUCTURE_TYPE_MEMORY_BARRIER};
  b.srcAccessMask = VK_ACCESS_TRANSFER_WRITE_BIT;
  b.dstAccessMask = VK_ACCESS_HOST_READ_BIT;
  vkCmdPipelineBarrier(cmd, VK_PIPELINE_STAGE_TRANSFER_BIT, VK_PIPELINE_STAGE_HOST_BIT, 0, 1, &b, 0, nullptr, 0,
                       nullptr);
}

void HostLook::apply(Frame& frame, const RenderOptions& options) {
  const std::size_t n = std::size_t(extent_.width) * extent_.height;
  if (frame.width != int(extent_.width) || frame.height != int(extent_.height) || frame.triangleId.size() != n)
    throw Error(ErrorCode::Internal, "host look: the triangle IDs are not those of the colour read back");
  frame.rgba.resize(4 * n);
  buffer_.read(frame.rgba.data(), 4 * n);
  auto swizzle = [&] {
    if (bgra_)
      for (std::size_t i = 0; i < 4 * n; i += 4) std::swap(frame.rgba[i], frame.rgba[i + 2]);
  };
  swizzle();
  // As MeshRenderer::renderInto: the background image, then the outline over it.
  if (options.backgroundImage) compositeBackground(frame, *options.backgroundImage);
  if (options.silhouetteOutline)
    drawSilhouetteOutline(frame, options.shading.outlineWidthPx, options.shading.outlineColour);
  swizzle();
  buffer_.write(frame.rgba.data(), 4 * n);
  swizzle();  // frame.rgba stays RGBA
}

void HostLook::recordWriteColour(VkCommandBuffer cmd, VkImage image) const {
  // The host's write is made visible by the submission itself; the copies out of the image
  // (earlier in this submission or before) are done first.
  VkImageMemoryBarrier b =
      gpu::imageBarrier(image, VK_IMAGE_ASPECT_COLOR_BIT, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL,
                        VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, 0, VK_ACCESS_TRANSFER_WRITE_BIT);
  vkCmdPipelineBarrier(cmd, VK_PIPELINE_STAGE_TRANSFER_BIT, VK_PIPELINE_STAGE_TRANSFER_BIT, 0, 0, nullptr, 0,
                       nullptr, 1, &b);
  const VkBufferImageCopy region = wholeImage(extent_);
  vkCmdCopyBufferToImage(cmd, buffer_.handle(), image, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, 1, &region);
  b = gpu::imageBarrier(image, VK_IMAGE_ASPECT_COLOR_BIT, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL,
                        VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, VK_ACCESS_TRANSFER_WRITE_BIT, VK_ACCESS_TRANSFER_READ_BIT);
  vkCmdPipelineBarrier(cmd, VK_PIPELINE_STAGE_TRANSFER_BIT, VK_PIPELINE_STAGE_TRANSFER_BIT, 0, 0, nullptr, 0,
                       nullptr, 1, &b);
}

}  // namespace jz::render

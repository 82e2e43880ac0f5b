#include "render/offscreen_target.h"

#include <string>

#include "core/error.h"
#include "gpu/framebuffer.h"

namespace jz::render {
namespace {

void copyImage(VkCommandBuffer cmd, const gpu::Image& image, VkImageAspectFlags aspect,
               const gpu::Buffer& out) {
  VkBufferImageCopy region{};
  region.bufferRowLength = 0;  // tightly packed rows
  region.bufferImageHeight = 0;
  region.imageSubresource = {aspect, 0, 0, 1};
  region.imageExtent = {image.extent().width, image.extent().height, 1};
  vkCmdCopyImageToBuffer(cmd, image.handle(), VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, out.handle(),
                         1, &region);
}

}  // namespace

OffscreenTarget::OffscreenTarget(gpu::Context& ctx, const MeshPass& pass, VkExtent2D extent)
    : extent_(extent) {
  const MeshPassFormats& f = pass.formats();
  if (f.colorFinalLayout != VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL ||
      f.triangleIdFinalLayout != VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL ||
      f.depthFinalLayout != VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL)
    throw Error(ErrorCode::Internal, "offscreen target needs a pass ending in TRANSFER_SRC");
  // The readback below assumes 4 bytes per texel in this channel order.
  if ((f.color != VK_FORMAT_R8G8B8A8_SRGB && f.color != VK_FORMAT_R8G8B8A8_UNORM) ||
      f.triangleId != VK_FORMAT_R32_UINT || f.depth != VK_FORMAT_D32_SFLOAT)
    throw Error(ErrorCode::Internal, "offscreen target reads back RGBA8, R32_UINT and D32 only");
  const auto& limits = ctx.properties().limits;
  if (extent.width == 0 || extent.height == 0 || extent.width > limits.maxFramebufferWidth ||
      extent.height > limits.maxFramebufferHeight)
    throw Error(ErrorCode::InvalidArgument,
                "render size " + std::to_string(extent.width) + "x" +
                    std::to_string(extent.height) + " is not supported by " + ctx.deviceName());
  gpu::requireFormatFeatures(ctx, f.color, VK_FORMAT_FEATURE_TRANSFER_SRC_BIT, "colour readback");
  gpu::requireFormatFeatures(ctx, f.triangleId, VK_FORMAT_FEATURE_TRANSFER_SRC_BIT,
                             "triangle-id readback");
  gpu::requireFormatFeatures(ctx, f.depth, VK_FORMAT_FEATURE_TRANSFER_SRC_BIT, "depth readback");

  const VkImageUsageFlags usage = VK_IMAGE_USAGE_TRANSFER_SRC_BIT;
  color_ = gpu::attachmentImage(ctx, extent, f.color, usage);
  triangleId_ = gpu::attachmentImage(ctx, extent, f.triangleId, usage);
  depth_ = gpu::attachmentImage(ctx, extent, f.depth, usage);
  // 4 bytes per texel for each: RGBA8, R32_UINT, and the depth aspect of D32_SFLOAT.
  const VkDeviceSize bytes = VkDeviceSize(extent.width) * extent.height * 4;
  const VkBufferUsageFlags dst = VK_BUFFER_USAGE_TRANSFER_DST_BIT;
  colorOut_ = gpu::Buffer(ctx, bytes, dst, gpu::MemoryUse::Readback);
  triangleIdOut_ = gpu::Buffer(ctx, bytes, dst, gpu::MemoryUse::Readback);
  depthOut_ = gpu::Buffer(ctx, bytes, dst, gpu::MemoryUse::Readback);

  framebuffer_ = gpu::makeFramebuffer(ctx.device(), pass.renderPass(), extent,
                                      {color_.view(), triangleId_.view(), depth_.view()});
}

void OffscreenTarget::recordCopyOut(VkCommandBuffer cmd, const FrameParts& parts) const {
  if (parts.color) copyImage(cmd, color_, VK_IMAGE_ASPECT_COLOR_BIT, colorOut_);
  if (parts.triangleId) copyImage(cmd, triangleId_, VK_IMAGE_ASPECT_COLOR_BIT, triangleIdOut_);
  if (parts.depth) copyImage(cmd, depth_, VK_IMAGE_ASPECT_DEPTH_BIT, depthOut_);
  // One barrier for all copies: lavapipe waits for idle at each barrier.
  VkMemoryBarrier b{VK_STRUCTURE_TYPE_MEMORY_BARRIER};
  b.srcAccessMask = VK_ACCESS_TRANSFER_WRITE_BIT;
  b.dstAccessMask = VK_ACCESS_HOST_READ_BIT;
  vkCmdPipelineBarrier(cmd, VK_PIPELINE_STAGE_TRANSFER_BIT, VK_PIPELINE_STAGE_HOST_BIT, 0, 1, &b,
                       0, nullptr, 0, nullptr);
}

void OffscreenTarget::read(Frame& frame, const FrameParts& parts) const {
  const std::size_t n = std::size_t(extent_.width) * extent_.height;
  frame.width = int(extent_.width);
  frame.height = int(extent_.height);
  frame.rgba.resize(parts.color ? n * 4 : 0);
  frame.depth.resize(parts.depth ? n : 0);
  frame.triangleId.resize(parts.triangleId ? n : 0);
  if (parts.color) colorOut_.read(frame.rgba.data(), n * 4);
  if (parts.depth) depthOut_.read(frame.depth.data(), n * 4);
  if (parts.triangleId) triangleIdOut_.read(frame.triangleId.data(), n * 4);
}

}  // namespace jz::render

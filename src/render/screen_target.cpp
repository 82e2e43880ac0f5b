#include "render/screen_target.h"

#include <algorithm>
#include <cmath>

#include "core/error.h"
#include "gpu/framebuffer.h"

namespace jz::render {

MeshPassFormats screenPassFormats(VkFormat colorFormat, bool load) {
  MeshPassFormats f;
  f.color = colorFormat;
  f.colorFinalLayout = VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL;
  f.loadContents = load;
  return f;
}

MeshPassFormats cachePassFormats(VkFormat colorFormat) {
  MeshPassFormats f;  // every attachment ends ready to be copied from
  f.color = colorFormat;
  return f;
}

namespace {

bool canBlit(gpu::Context& ctx, VkFormat format) {
  VkFormatProperties props{};
  vkGetPhysicalDeviceFormatProperties(ctx.physicalDevice(), format, &props);
  const VkFormatFeatureFlags need = VK_FORMAT_FEATURE_BLIT_SRC_BIT | VK_FORMAT_FEATURE_BLIT_DST_BIT |
                                    VK_FORMAT_FEATURE_SAMPLED_IMAGE_FILTER_LINEAR_BIT;
  return (props.optimalTilingFeatures & need) == need;
}

// Colour, ID and depth into TRANSFER_DST_OPTIMAL, old contents discarded (UNDEFINED), once
// the work of the stages `after` is done.
void discardToTransferDst(VkCommandBuffer cmd, VkPipelineStageFlags after, VkImage color, VkImage id,
                          VkImage depth) {
  const VkImageLayout U = VK_IMAGE_LAYOUT_UNDEFINED, D = VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL;
  const VkImageMemoryBarrier barriers[3] = {
      gpu::imageBarrier(color, VK_IMAGE_ASPECT_COLOR_BIT, U, D, 0, VK_ACCESS_TRANSFER_WRITE_BIT),
      gpu::imageBarrier(id, VK_IMAGE_ASPECT_COLOR_BIT, U, D, 0, VK_ACCESS_TRANSFER_WRITE_BIT),
      gpu::imageBarrier(depth, VK_IMAGE_ASPECT_DEPTH_BIT, U, D, 0, VK_ACCESS_TRANSFER_WRITE_BIT)};
  vkCmdPipelineBarrier(cmd, after, VK_PIPELINE_STAGE_TRANSFER_BIT, 0, 0, nullptr, 0, nullptr, 3, barriers);
}

// The texels of rect from `from` (TRANSFER_SRC_OPTIMAL) into the same place of `to`
// (TRANSFER_DST_OPTIMAL).
void copyRect(VkCommandBuffer cmd, VkImage from, VkImage to, VkImageAspectFlags aspect, const VkRect2D& rect) {
  VkImageCopy region{};
  region.srcSubresource = {aspect, 0, 0, 1};
  region.dstSubresource = {aspect, 0, 0, 1};
  region.srcOffset = region.dstOffset = {rect.offset.x, rect.offset.y, 0};
  region.extent = {rect.extent.width, rect.extent.height, 1};
  vkCmdCopyImage(cmd, from, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, to, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, 1,
                 &region);
}

}  // namespace

ScreenTarget::ScreenTarget(gpu::Context& ctx, const MeshPass& pass, const gpu::Swapchain& swapchain,
                           const MeshPass* cachePass, double reducedScale)
    : extent_(swapchain.extent()), generation_(swapchain.generation()) {
  const MeshPassFormats& f = pass.formats();
  if (f.color != swapchain.format() || f.triangleId != VK_FORMAT_R32_UINT ||
      f.depth != VK_FORMAT_D32_SFLOAT ||
      f.triangleIdFinalLayout != VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL ||
      f.depthFinalLayout != VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL)
    throw Error(ErrorCode::Internal, "screen target needs a pass from screenPassFormats");
  const VkImageUsageFlags usage = VK_IMAGE_USAGE_TRANSFER_SRC_BIT | VK_IMAGE_USAGE_TRANSFER_DST_BIT;
  triangleId_ = gpu::attachmentImage(ctx, extent_, f.triangleId, usage);
  depth_ = gpu::attachmentImage(ctx, extent_, f.depth, usage);
  const VkDeviceSize bytes = VkDeviceSize(extent_.width) * extent_.height * 4;
  triangleIdOut_ = gpu::Buffer(ctx, bytes, VK_BUFFER_USAGE_TRANSFER_DST_BIT, gpu::MemoryUse::Readback);
  depthOut_ = gpu::Buffer(ctx, bytes, VK_BUFFER_USAGE_TRANSFER_DST_BIT, gpu::MemoryUse::Readback);
  const VkDevice dev = ctx.device();
  for (std::uint32_t i = 0; i < swapchain.imageCount(); ++i)
    framebuffers_.push_back(gpu::makeFramebuffer(dev, pass.renderPass(), extent_,
                                                 {swapchain.view(i), triangleId_.view(), depth_.view()}));
  if (cachePass && swapchain.canCopyIn()) {
    const VkImageUsageFlags src = VK_IMAGE_USAGE_TRANSFER_SRC_BIT;
    cacheColor_ = gpu::attachmentImage(ctx, extent_, f.color, src | VK_IMAGE_USAGE_TRANSFER_DST_BIT);  // host_look
    cacheId_ = gpu::attachmentImage(ctx, extent_, f.triangleId, src);
    cacheDepth_ = gpu::attachmentImage(ctx, extent_, f.depth, src);
    compositeColor_ = gpu::attachmentImage(ctx, extent_, f.color, src | VK_IMAGE_USAGE_TRANSFER_DST_BIT);
    cacheFramebuffer_ = gpu::makeFramebuffer(dev, cachePass->renderPass(), extent_,
                                             {cacheColor_.view(), cacheId_.view(), cacheDepth_.view()});
    if (reducedScale < 1 && reducedScale > 0 && canBlit(ctx, f.color)) {
      reducedExtent_ = {std::max(1u, std::uint32_t(std::lround(extent_.width * reducedScale))),
                        std::max(1u, std::uint32_t(std::lround(extent_.height * reducedScale)))};
      reducedColor_ = gpu::attachmentImage(ctx, reducedExtent_, f.color, src);
      reducedId_ = gpu::attachmentImage(ctx, reducedExtent_, f.triangleId, src);
      reducedDepth_ = gpu::attachmentImage(ctx, reducedExtent_, f.depth, src);
      reducedFramebuffer_ = gpu::makeFramebuffer(dev, cachePass->renderPass(), reducedExtent_,
                                                 {reducedColor_.view(), reducedId_.view(), reducedDepth_.view()});
    }
  }
}

void ScreenTarget::recordReducedBlit(VkCommandBuffer cmd, VkImage image) const {
  VkImageMemoryBarrier b = gpu::imageBarrier(image, VK_IMAGE_ASPECT_COLOR_BIT, VK_IMAGE_LAYOUT_UNDEFINED,
                                        VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, 0, VK_ACCESS_TRANSFER_WRITE_BIT);
  vkCmdPipelineBarrier(cmd, VK_PIPELINE_STAGE_COLOR_ATTACHMENT_OUTPUT_BIT | VK_PIPELINE_STAGE_TRANSFER_BIT,
                       VK_PIPELINE_STAGE_TRANSFER_BIT, 0, 0, nullptr, 0, nullptr, 1, &b);
  VkImageBlit blit{};
  blit.srcSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, 1};
  blit.dstSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, 1};
  blit.srcOffsets[1] = {int(reducedExtent_.width), int(reducedExtent_.height), 1};
  blit.dstOffsets[1] = {int(extent_.width), int(extent_.height), 1};
  vkCmdBlitImage(cmd, reducedColor_.handle(), VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, image,
                 VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, 1, &blit, VK_FILTER_LINEAR);
  b = gpu::imageBarrier(image, VK_IMAGE_ASPECT_COLOR_BIT, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL,
                   VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL, VK_ACCESS_TRANSFER_WRITE_BIT,
                   VK_ACCESS_COLOR_ATTACHMENT_READ_BIT | VK_ACCESS_COLOR_ATTACHMENT_WRITE_BIT);
  vkCmdPipelineBarrier(cmd, VK_PIPELINE_STAGE_TRANSFER_BIT, VK_PIPELINE_STAGE_COLOR_ATTACHMENT_OUTPUT_BIT,
                       0, 0, nullptr, 0, nullptr, 1, &b);
}

void ScreenTarget::recordRestore(VkCommandBuffer cmd, VkImage image, bool restoreId) const {
  // Old contents are discarded (UNDEFINED): the swapchain image after its acquire (the
  // submission waits for that at COLOR_ATTACHMENT_OUTPUT, chained here), ID and depth after
  // the last frame's copy out.
  discardToTransferDst(cmd, VK_PIPELINE_STAGE_COLOR_ATTACHMENT_OUTPUT_BIT | VK_PIPELINE_STAGE_TRANSFER_BIT, image,
                       triangleId_.handle(), depth_.handle());
  auto copy = [&](const gpu::Image& from, VkImage to, VkImageAspectFlags aspect) {
    copyRect(cmd, from.handle(), to, aspect, {{0, 0}, extent_});
  };
  copy(cacheColor_, image, VK_IMAGE_ASPECT_COLOR_BIT);
  if (restoreId) copy(cacheId_, triangleId_.handle(), VK_IMAGE_ASPECT_COLOR_BIT);
  copy(cacheDepth_, depth_.handle(), VK_IMAGE_ASPECT_DEPTH_BIT);
}

void ScreenTarget::recordCompositeFromCache(VkCommandBuffer cmd) const {
  // The composite's old contents are discarded; the last frames' copies out of it are done
  // first (the barrier's source stage).
  VkImageMemoryBarrier b = gpu::imageBarrier(compositeColor_.handle(), VK_IMAGE_ASPECT_COLOR_BIT, VK_IMAGE_LAYOUT_UNDEFINED,
                                        VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, 0, VK_ACCESS_TRANSFER_WRITE_BIT);
  vkCmdPipelineBarrier(cmd, VK_PIPELINE_STAGE_TRANSFER_BIT, VK_PIPELINE_STAGE_TRANSFER_BIT, 0, 0, nullptr, 0,
                       nullptr, 1, &b);
  copyRect(cmd, cacheColor_.handle(), compositeColor_.handle(), VK_IMAGE_ASPECT_COLOR_BIT, {{0, 0}, extent_});
  b = gpu::imageBarrier(compositeColor_.handle(), VK_IMAGE_ASPECT_COLOR_BIT, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL,
                   VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL, VK_ACCESS_TRANSFER_WRITE_BIT,
                   VK_ACCESS_COLOR_ATTACHMENT_READ_BIT | VK_ACCESS_COLOR_ATTACHMENT_WRITE_BIT);
  vkCmdPipelineBarrier(cmd, VK_PIPELINE_STAGE_TRANSFER_BIT, VK_PIPELINE_STAGE_COLOR_ATTACHMENT_OUTPUT_BIT, 0, 0,
                       nullptr, 0, nullptr, 1, &b);
}

void ScreenTarget::recordDirtyRestore(VkCommandBuffer cmd, VkImage image, const VkRect2D& dirty) const {
  discardToTransferDst(cmd, VK_PIPELINE_STAGE_COLOR_ATTACHMENT_OUTPUT_BIT | VK_PIPELINE_STAGE_TRANSFER_BIT, image,
                       triangleId_.handle(), depth_.handle());
  auto copy = [&](const gpu::Image& from, VkImage to, VkImageAspectFlags aspect, const VkRect2D& r) {
    copyRect(cmd, from.handle(), to, aspect, r);
  };
  copy(compositeColor_, image, VK_IMAGE_ASPECT_COLOR_BIT, {{0, 0}, extent_});
  if (dirty.extent.width == 0 || dirty.extent.height == 0) return;
  // The model without the UI under the rectangle: the copy above wrote there first.
  VkMemoryBarrier m{VK_STRUCTURE_TYPE_MEMORY_BARRIER};
  m.srcAccessMask = VK_ACCESS_TRANSFER_WRITE_BIT;
  m.dstAccessMask = VK_ACCESS_TRANSFER_WRITE_BIT;
  vkCmdPipelineBarrier(cmd, VK_PIPELINE_STAGE_TRANSFER_BIT, VK_PIPELINE_STAGE_TRANSFER_BIT, 0, 1, &m, 0, nullptr,
                       0, nullptr);
  copy(cacheColor_, image, VK_IMAGE_ASPECT_COLOR_BIT, dirty);
  copy(cacheDepth_, depth_.handle(), VK_IMAGE_ASPECT_DEPTH_BIT, dirty);
}

void ScreenTarget::recordCopyOut(VkCommandBuffer cmd, CopyFrom from) {
  if (from == CopyFrom::Reduced && !hasReduced()) from = CopyFrom::Screen;
  if (from == CopyFrom::Cache && !hasCache()) from = CopyFrom::Screen;
  const bool reduced = from == CopyFrom::Reduced;
  outExtent_ = reduced ? reducedExtent_ : extent_;
  auto copy = [&](const gpu::Image& image, VkImageAspectFlags aspect, const gpu::Buffer& out) {
    VkBufferImageCopy region{};
    region.imageSubresource = {aspect, 0, 0, 1};
    region.imageExtent = {outExtent_.width, outExtent_.height, 1};
    vkCmdCopyImageToBuffer(cmd, image.handle(), VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL,
                           out.handle(), 1, &region);
  };
  copy(reduced ? reducedId_ : from == CopyFrom::Cache ? cacheId_ : triangleId_, VK_IMAGE_ASPECT_COLOR_BIT,
       triangleIdOut_);
  copy(reduced ? reducedDepth_ : from == CopyFrom::Cache ? cacheDepth_ : depth_, VK_IMAGE_ASPECT_DEPTH_BIT,
       depthOut_);
  VkMemoryBarrier b{VK_STRUCTURE_TYPE_MEMORY_BARRIER};
  b.srcAccessMask = VK_ACCESS_TRANSFER_WRITE_BIT;
  b.dstAccessMask = VK_ACCESS_HOST_READ_BIT;
  vkCmdPipelineBarrier(cmd, VK_PIPELINE_STAGE_TRANSFER_BIT, VK_PIPELINE_STAGE_HOST_BIT, 0, 1, &b,
                       0, nullptr, 0, nullptr);
}

void ScreenTarget::read(Frame& frame) const {
  const VkExtent2D e = outExtent_.width ? outExtent_ : extent_;
  const std::size_t n = std::size_t(e.width) * e.height;
  frame.width = int(e.width);
  frame.height = int(e.height);
  frame.rgba.clear();
  frame.depth.resize(n);
  frame.triangleId.resize(n);
  depthOut_.read(frame.depth.data(), n * 4);
  triangleIdOut_.read(frame.triangleId.data(), n * 4);
}

}  // namespace jz::render

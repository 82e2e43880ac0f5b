#include "render/screen_target.h"

#include <algorithm>
#include <cmath>

#include "core/error.h"
#include "gpu/vk_check.h"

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

MeshPassFormats reducedLoadPassFormats(VkFormat colorFormat) {
  MeshPassFormats f = cachePassFormats(colorFormat);
  f.loadContents = true;
  return f;
}

namespace {

VkFramebuffer makeFramebuffer(gpu::Context& ctx, VkRenderPass pass, VkExtent2D extent,
                              const gpu::Image& color, const gpu::Image& id, const gpu::Image& depth) {
  const VkImageView views[3] = {color.view(), id.view(), depth.view()};
  VkFramebufferCreateInfo info{VK_STRUCTURE_TYPE_FRAMEBUFFER_CREATE_INFO};
  info.renderPass = pass;
  info.attachmentCount = 3;
  info.pAttachments = views;
  info.width = extent.width;
  info.height = extent.height;
  info.layers = 1;
  VkFramebuffer fb = VK_NULL_HANDLE;
  JZ_VK_CHECK(vkCreateFramebuffer(ctx.device(), &info, nullptr, &fb));
  return fb;
}

bool canBlit(gpu::Context& ctx, VkFormat format) {
  VkFormatProperties props{};
  vkGetPhysicalDeviceFormatProperties(ctx.physicalDevice(), format, &props);
  const VkFormatFeatureFlags need = VK_FORMAT_FEATURE_BLIT_SRC_BIT | VK_FORMAT_FEATURE_BLIT_DST_BIT |
                                    VK_FORMAT_FEATURE_SAMPLED_IMAGE_FILTER_LINEAR_BIT;
  return (props.optimalTilingFeatures & need) == need;
}

VkImageMemoryBarrier imageBarrier(VkImage img, VkImageAspectFlags aspect, VkImageLayout from,
                                  VkImageLayout to, VkAccessFlags src, VkAccessFlags dst) {
  VkImageMemoryBarrier b{VK_STRUCTURE_TYPE_IMAGE_MEMORY_BARRIER};
  b.srcAccessMask = src;
  b.dstAccessMask = dst;
  b.oldLayout = from;
  b.newLayout = to;
  b.srcQueueFamilyIndex = b.dstQueueFamilyIndex = VK_QUEUE_FAMILY_IGNORED;
  b.image = img;
  b.subresourceRange = {aspect, 0, 1, 0, 1};
  return b;
}

}  // namespace

ScreenTarget::ScreenTarget(gpu::Context& ctx, const MeshPass& pass, const gpu::Swapchain& swapchain,
                           const MeshPass* cachePass, double reducedScale)
    : ctx_(ctx), extent_(swapchain.extent()), generation_(swapchain.generation()) {
  const MeshPassFormats& f = pass.formats();
  if (f.color != swapchain.format() || f.triangleId != VK_FORMAT_R32_UINT ||
      f.depth != VK_FORMAT_D32_SFLOAT ||
      f.triangleIdFinalLayout != VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL ||
      f.depthFinalLayout != VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL)
    throw Error(ErrorCode::Internal, "screen target needs a pass from screenPassFormats");
  const VkImageUsageFlags usage = VK_IMAGE_USAGE_TRANSFER_SRC_BIT | VK_IMAGE_USAGE_TRANSFER_DST_BIT;
  triangleId_ = gpu::Image(ctx, extent_, f.triangleId, usage | VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT,
                           VK_IMAGE_ASPECT_COLOR_BIT);
  depth_ = gpu::Image(ctx, extent_, f.depth, usage | VK_IMAGE_USAGE_DEPTH_STENCIL_ATTACHMENT_BIT,
                      VK_IMAGE_ASPECT_DEPTH_BIT);
  const VkDeviceSize bytes = VkDeviceSize(extent_.width) * extent_.height * 4;
  triangleIdOut_ = gpu::Buffer(ctx, bytes, VK_BUFFER_USAGE_TRANSFER_DST_BIT, gpu::MemoryUse::Readback);
  depthOut_ = gpu::Buffer(ctx, bytes, VK_BUFFER_USAGE_TRANSFER_DST_BIT, gpu::MemoryUse::Readback);
  try {
    for (std::uint32_t i = 0; i < swapchain.imageCount(); ++i) {
      const VkImageView views[3] = {swapchain.view(i), triangleId_.view(), depth_.view()};
      VkFramebufferCreateInfo info{VK_STRUCTURE_TYPE_FRAMEBUFFER_CREATE_INFO};
      info.renderPass = pass.renderPass();
      info.attachmentCount = 3;
      info.pAttachments = views;
      info.width = extent_.width;
      info.height = extent_.height;
      info.layers = 1;
      VkFramebuffer fb = VK_NULL_HANDLE;
      JZ_VK_CHECK(vkCreateFramebuffer(ctx.device(), &info, nullptr, &fb));
      framebuffers_.push_back(fb);
    }
    if (cachePass && swapchain.canCopyIn()) {
      const VkImageUsageFlags src = VK_IMAGE_USAGE_TRANSFER_SRC_BIT;
      cacheColor_ = gpu::Image(ctx, extent_, f.color, src | VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT,
                               VK_IMAGE_ASPECT_COLOR_BIT);
      cacheId_ = gpu::Image(ctx, extent_, f.triangleId, src | VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT,
                            VK_IMAGE_ASPECT_COLOR_BIT);
      cacheDepth_ = gpu::Image(ctx, extent_, f.depth, src | VK_IMAGE_USAGE_DEPTH_STENCIL_ATTACHMENT_BIT,
                               VK_IMAGE_ASPECT_DEPTH_BIT);
      compositeColor_ = gpu::Image(ctx, extent_, f.color,
                                   src | VK_IMAGE_USAGE_TRANSFER_DST_BIT | VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT,
                                   VK_IMAGE_ASPECT_COLOR_BIT);
      const VkImageView views[3] = {cacheColor_.view(), cacheId_.view(), cacheDepth_.view()};
      VkFramebufferCreateInfo info{VK_STRUCTURE_TYPE_FRAMEBUFFER_CREATE_INFO};
      info.renderPass = cachePass->renderPass();
      info.attachmentCount = 3;
      info.pAttachments = views;
      info.width = extent_.width;
      info.height = extent_.height;
      info.layers = 1;
      JZ_VK_CHECK(vkCreateFramebuffer(ctx.device(), &info, nullptr, &cacheFramebuffer_));
      if (reducedScale < 1 && reducedScale > 0 && canBlit(ctx, f.color)) {
        reducedExtent_ = {std::max(1u, std::uint32_t(std::lround(extent_.width * reducedScale))),
                          std::max(1u, std::uint32_t(std::lround(extent_.height * reducedScale)))};
        const VkImageUsageFlags both = src | VK_IMAGE_USAGE_TRANSFER_DST_BIT;
        const VkImageUsageFlags color = VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT;
        const VkImageUsageFlags depth = VK_IMAGE_USAGE_DEPTH_STENCIL_ATTACHMENT_BIT;
        reducedColor_ = gpu::Image(ctx, reducedExtent_, f.color, both | color, VK_IMAGE_ASPECT_COLOR_BIT);
        reducedId_ = gpu::Image(ctx, reducedExtent_, f.triangleId, both | color, VK_IMAGE_ASPECT_COLOR_BIT);
        reducedDepth_ = gpu::Image(ctx, reducedExtent_, f.depth, both | depth, VK_IMAGE_ASPECT_DEPTH_BIT);
        reducedCacheColor_ = gpu::Image(ctx, reducedExtent_, f.color, src | color, VK_IMAGE_ASPECT_COLOR_BIT);
        reducedCacheId_ = gpu::Image(ctx, reducedExtent_, f.triangleId, src | color, VK_IMAGE_ASPECT_COLOR_BIT);
        reducedCacheDepth_ = gpu::Image(ctx, reducedExtent_, f.depth, src | depth, VK_IMAGE_ASPECT_DEPTH_BIT);
        reducedFramebuffer_ = makeFramebuffer(ctx, cachePass->renderPass(), reducedExtent_, reducedColor_,
                                              reducedId_, reducedDepth_);
        reducedCacheFramebuffer_ = makeFramebuffer(ctx, cachePass->renderPass(), reducedExtent_,
                                                   reducedCacheColor_, reducedCacheId_, reducedCacheDepth_);
      }
    }
  } catch (...) {
    for (VkFramebuffer fb : framebuffers_) vkDestroyFramebuffer(ctx.device(), fb, nullptr);
    if (cacheFramebuffer_) vkDestroyFramebuffer(ctx.device(), cacheFramebuffer_, nullptr);
    if (reducedFramebuffer_) vkDestroyFramebuffer(ctx.device(), reducedFramebuffer_, nullptr);
    throw;
  }
}

ScreenTarget::~ScreenTarget() {
  for (VkFramebuffer fb : framebuffers_) vkDestroyFramebuffer(ctx_.device(), fb, nullptr);
  if (cacheFramebuffer_) vkDestroyFramebuffer(ctx_.device(), cacheFramebuffer_, nullptr);
  if (reducedFramebuffer_) vkDestroyFramebuffer(ctx_.device(), reducedFramebuffer_, nullptr);
  if (reducedCacheFramebuffer_) vkDestroyFramebuffer(ctx_.device(), reducedCacheFramebuffer_, nullptr);
}

void ScreenTarget::recordReducedRestore(VkCommandBuffer cmd) const {
  // The reduced frame's old contents are discarded (UNDEFINED); the last frame's copies and
  // blits out of it are done first (the barrier's source stage).
  const VkImageLayout U = VK_IMAGE_LAYOUT_UNDEFINED, D = VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL;
  const VkImageMemoryBarrier barriers[3] = {
      imageBarrier(reducedColor_.handle(), VK_IMAGE_ASPECT_COLOR_BIT, U, D, 0, VK_ACCESS_TRANSFER_WRITE_BIT),
      imageBarrier(reducedId_.handle(), VK_IMAGE_ASPECT_COLOR_BIT, U, D, 0, VK_ACCESS_TRANSFER_WRITE_BIT),
      imageBarrier(reducedDepth_.handle(), VK_IMAGE_ASPECT_DEPTH_BIT, U, D, 0, VK_ACCESS_TRANSFER_WRITE_BIT)};
  vkCmdPipelineBarrier(cmd, VK_PIPELINE_STAGE_TRANSFER_BIT, VK_PIPELINE_STAGE_TRANSFER_BIT, 0, 0,
                       nullptr, 0, nullptr, 3, barriers);
  auto copy = [&](const gpu::Image& from, const gpu::Image& to, VkImageAspectFlags aspect) {
    VkImageCopy region{};
    region.srcSubresource = {aspect, 0, 0, 1};
    region.dstSubresource = {aspect, 0, 0, 1};
    region.extent = {reducedExtent_.width, reducedExtent_.height, 1};
    vkCmdCopyImage(cmd, from.handle(), VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, to.handle(),
                   VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, 1, &region);
  };
  copy(reducedCacheColor_, reducedColor_, VK_IMAGE_ASPECT_COLOR_BIT);
  copy(reducedCacheId_, reducedId_, VK_IMAGE_ASPECT_COLOR_BIT);
  copy(reducedCacheDepth_, reducedDepth_, VK_IMAGE_ASPECT_DEPTH_BIT);
}

void ScreenTarget::recordReducedBlit(VkCommandBuffer cmd, VkImage image) const {
  VkImageMemoryBarrier b = imageBarrier(image, VK_IMAGE_ASPECT_COLOR_BIT, VK_IMAGE_LAYOUT_UNDEFINED,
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
  b = imageBarrier(image, VK_IMAGE_ASPECT_COLOR_BIT, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL,
                   VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL, VK_ACCESS_TRANSFER_WRITE_BIT,
                   VK_ACCESS_COLOR_ATTACHMENT_READ_BIT | VK_ACCESS_COLOR_ATTACHMENT_WRITE_BIT);
  vkCmdPipelineBarrier(cmd, VK_PIPELINE_STAGE_TRANSFER_BIT, VK_PIPELINE_STAGE_COLOR_ATTACHMENT_OUTPUT_BIT,
                       0, 0, nullptr, 0, nullptr, 1, &b);
}

void ScreenTarget::recordRestore(VkCommandBuffer cmd, VkImage image, bool restoreId) const {
  // Old contents are discarded (UNDEFINED): the swapchain image after its acquire (the
  // submission waits for that at COLOR_ATTACHMENT_OUTPUT, chained here), ID and depth after
  // the last frame's copy out.
  auto toDst = [](VkImage img, VkImageAspectFlags aspect) {
    VkImageMemoryBarrier b{VK_STRUCTURE_TYPE_IMAGE_MEMORY_BARRIER};
    b.srcAccessMask = 0;
    b.dstAccessMask = VK_ACCESS_TRANSFER_WRITE_BIT;
    b.oldLayout = VK_IMAGE_LAYOUT_UNDEFINED;
    b.newLayout = VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL;
    b.srcQueueFamilyIndex = b.dstQueueFamilyIndex = VK_QUEUE_FAMILY_IGNORED;
    b.image = img;
    b.subresourceRange = {aspect, 0, 1, 0, 1};
    return b;
  };
  const VkImageMemoryBarrier barriers[3] = {toDst(image, VK_IMAGE_ASPECT_COLOR_BIT),
                                            toDst(triangleId_.handle(), VK_IMAGE_ASPECT_COLOR_BIT),
                                            toDst(depth_.handle(), VK_IMAGE_ASPECT_DEPTH_BIT)};
  vkCmdPipelineBarrier(cmd, VK_PIPELINE_STAGE_COLOR_ATTACHMENT_OUTPUT_BIT | VK_PIPELINE_STAGE_TRANSFER_BIT,
                       VK_PIPELINE_STAGE_TRANSFER_BIT, 0, 0, nullptr, 0, nullptr, 3, barriers);
  auto copy = [&](const gpu::Image& from, VkImage to, VkImageAspectFlags aspect) {
    VkImageCopy region{};
    region.srcSubresource = {aspect, 0, 0, 1};
    region.dstSubresource = {aspect, 0, 0, 1};
    region.extent = {extent_.width, extent_.height, 1};
    vkCmdCopyImage(cmd, from.handle(), VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, to,
                   VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, 1, &region);
  };
  copy(cacheColor_, image, VK_IMAGE_ASPECT_COLOR_BIT);
  if (restoreId) copy(cacheId_, triangleId_.handle(), VK_IMAGE_ASPECT_COLOR_BIT);
  copy(cacheDepth_, depth_.handle(), VK_IMAGE_ASPECT_DEPTH_BIT);
}

void ScreenTarget::recordCompositeFromCache(VkCommandBuffer cmd) const {
  // The composite's old contents are discarded; the last frames' copies out of it are done
  // first (the barrier's source stage).
  VkImageMemoryBarrier b = imageBarrier(compositeColor_.handle(), VK_IMAGE_ASPECT_COLOR_BIT, VK_IMAGE_LAYOUT_UNDEFINED,
                                        VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, 0, VK_ACCESS_TRANSFER_WRITE_BIT);
  vkCmdPipelineBarrier(cmd, VK_PIPELINE_STAGE_TRANSFER_BIT, VK_PIPELINE_STAGE_TRANSFER_BIT, 0, 0, nullptr, 0,
                       nullptr, 1, &b);
  VkImageCopy region{};
  region.srcSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, 1};
  region.dstSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, 1};
  region.extent = {extent_.width, extent_.height, 1};
  vkCmdCopyImage(cmd, cacheColor_.handle(), VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, compositeColor_.handle(),
                 VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, 1, &region);
  b = imageBarrier(compositeColor_.handle(), VK_IMAGE_ASPECT_COLOR_BIT, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL,
                   VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL, VK_ACCESS_TRANSFER_WRITE_BIT,
                   VK_ACCESS_COLOR_ATTACHMENT_READ_BIT | VK_ACCESS_COLOR_ATTACHMENT_WRITE_BIT);
  vkCmdPipelineBarrier(cmd, VK_PIPELINE_STAGE_TRANSFER_BIT, VK_PIPELINE_STAGE_COLOR_ATTACHMENT_OUTPUT_BIT, 0, 0,
                       nullptr, 0, nullptr, 1, &b);
}

void ScreenTarget::recordDirtyRestore(VkCommandBuffer cmd, VkImage image, const VkRect2D& dirty) const {
  const VkImageLayout U = VK_IMAGE_LAYOUT_UNDEFINED, D = VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL;
  const VkImageMemoryBarrier barriers[3] = {
      imageBarrier(image, VK_IMAGE_ASPECT_COLOR_BIT, U, D, 0, VK_ACCESS_TRANSFER_WRITE_BIT),
      imageBarrier(triangleId_.handle(), VK_IMAGE_ASPECT_COLOR_BIT, U, D, 0, VK_ACCESS_TRANSFER_WRITE_BIT),
      imageBarrier(depth_.handle(), VK_IMAGE_ASPECT_DEPTH_BIT, U, D, 0, VK_ACCESS_TRANSFER_WRITE_BIT)};
  vkCmdPipelineBarrier(cmd, VK_PIPELINE_STAGE_COLOR_ATTACHMENT_OUTPUT_BIT | VK_PIPELINE_STAGE_TRANSFER_BIT,
                       VK_PIPELINE_STAGE_TRANSFER_BIT, 0, 0, nullptr, 0, nullptr, 3, barriers);
  auto copy = [&](const gpu::Image& from, VkImage to, VkImageAspectFlags aspect, const VkRect2D& r) {
    VkImageCopy region{};
    region.srcSubresource = {aspect, 0, 0, 1};
    region.dstSubresource = {aspect, 0, 0, 1};
    region.srcOffset = region.dstOffset = {r.offset.x, r.offset.y, 0};
    region.extent = {r.extent.width, r.extent.height, 1};
    vkCmdCopyImage(cmd, from.handle(), VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, to,
                   VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, 1, &region);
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

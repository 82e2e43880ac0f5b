#include "render/screen_target.h"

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

ScreenTarget::ScreenTarget(gpu::Context& ctx, const MeshPass& pass, const gpu::Swapchain& swapchain,
                           const MeshPass* cachePass)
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
      const VkImageView views[3] = {cacheColor_.view(), cacheId_.view(), cacheDepth_.view()};
      VkFramebufferCreateInfo info{VK_STRUCTURE_TYPE_FRAMEBUFFER_CREATE_INFO};
      info.renderPass = cachePass->renderPass();
      info.attachmentCount = 3;
      info.pAttachments = views;
      info.width = extent_.width;
      info.height = extent_.height;
      info.layers = 1;
      JZ_VK_CHECK(vkCreateFramebuffer(ctx.device(), &info, nullptr, &cacheFramebuffer_));
    }
  } catch (...) {
    for (VkFramebuffer fb : framebuffers_) vkDestroyFramebuffer(ctx.device(), fb, nullptr);
    throw;
  }
}

ScreenTarget::~ScreenTarget() {
  for (VkFramebuffer fb : framebuffers_) vkDestroyFramebuffer(ctx_.device(), fb, nullptr);
  if (cacheFramebuffer_) vkDestroyFramebuffer(ctx_.device(), cacheFramebuffer_, nullptr);
}

void ScreenTarget::recordRestore(VkCommandBuffer cmd, VkImage image) const {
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
  copy(cacheId_, triangleId_.handle(), VK_IMAGE_ASPECT_COLOR_BIT);
  copy(cacheDepth_, depth_.handle(), VK_IMAGE_ASPECT_DEPTH_BIT);
}

void ScreenTarget::recordCopyOut(VkCommandBuffer cmd) const {
  auto copy = [&](const gpu::Image& image, VkImageAspectFlags aspect, const gpu::Buffer& out) {
    VkBufferImageCopy region{};
    region.imageSubresource = {aspect, 0, 0, 1};
    region.imageExtent = {extent_.width, extent_.height, 1};
    vkCmdCopyImageToBuffer(cmd, image.handle(), VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL,
                           out.handle(), 1, &region);
  };
  copy(triangleId_, VK_IMAGE_ASPECT_COLOR_BIT, triangleIdOut_);
  copy(depth_, VK_IMAGE_ASPECT_DEPTH_BIT, depthOut_);
  VkMemoryBarrier b{VK_STRUCTURE_TYPE_MEMORY_BARRIER};
  b.srcAccessMask = VK_ACCESS_TRANSFER_WRITE_BIT;
  b.dstAccessMask = VK_ACCESS_HOST_READ_BIT;
  vkCmdPipelineBarrier(cmd, VK_PIPELINE_STAGE_TRANSFER_BIT, VK_PIPELINE_STAGE_HOST_BIT, 0, 1, &b,
                       0, nullptr, 0, nullptr);
}

void ScreenTarget::read(Frame& frame) const {
  const std::size_t n = std::size_t(extent_.width) * extent_.height;
  frame.width = int(extent_.width);
  frame.height = int(extent_.height);
  frame.rgba.clear();
  frame.depth.resize(n);
  frame.triangleId.resize(n);
  depthOut_.read(frame.depth.data(), n * 4);
  triangleIdOut_.read(frame.triangleId.data(), n * 4);
}

}  // namespace jz::render

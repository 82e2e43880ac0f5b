#include "gpu/framebuffer.h"

#include <cstdint>

#include "gpu/vk_check.h"

namespace jz::gpu {

Handle<vkDestroyFramebuffer> makeFramebuffer(VkDevice device, VkRenderPass pass, VkExtent2D extent,
                                             std::initializer_list<VkImageView> views) {
  VkFramebufferCreateInfo info{VK_STRUCTURE_TYPE_FRAMEBUFFER_CREATE_INFO};
  info.renderPass = pass;
  info.attachmentCount = std::uint32_t(views.size());
  info.pAttachments = views.begin();
  info.width = extent.width;
  info.height = extent.height;
  info.layers = 1;
  VkFramebuffer fb = VK_NULL_HANDLE;
  JZ_VK_CHECK(vkCreateFramebuffer(device, &info, nullptr, &fb));
  return Handle<vkDestroyFramebuffer>(device, fb);
}

}  // namespace jz::gpu

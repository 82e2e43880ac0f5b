#pragma once
// A framebuffer over image views, owned as a gpu::Handle: the one way the render targets and
// the UI layer make theirs (mesh pass attachments, swapchain images, the composite).
#include <vulkan/vulkan.h>

#include <initializer_list>

#include "gpu/handle.h"

namespace jz::gpu {

/// One layer of extent over views, in the order of pass's attachments. Throws
/// jz::Error(GpuError).
Handle<vkDestroyFramebuffer> makeFramebuffer(VkDevice device, VkRenderPass pass, VkExtent2D extent,
                                             std::initializer_list<VkImageView> views);

}  // namespace jz::gpu

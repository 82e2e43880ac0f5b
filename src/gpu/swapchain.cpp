#include "gpu/swapchain.h"

#include <algorithm>
#include <utility>

#include "core/error.h"
#include "gpu/image.h"
#include "gpu/vk_check.h"

namespace jz::gpu {
namespace {

VkSurfaceFormatKHR chooseFormat(VkPhysicalDevice pd, VkSurfaceKHR surface) {
  std::uint32_t n = 0;
  JZ_VK_CHECK(vkGetPhysicalDeviceSurfaceFormatsKHR(pd, surface, &n, nullptr));
  std::vector<VkSurfaceFormatKHR> formats(n);
  if (n) JZ_VK_CHECK(vkGetPhysicalDeviceSurfaceFormatsKHR(pd, surface, &n, formats.data()));
  if (formats.empty()) throw Error(ErrorCode::GpuError, "the window surface offers no format");
  // sRGB: the mesh shader writes linear colour, like the offscreen RGBA8_SRGB target.
  for (VkFormat want : {VK_FORMAT_B8G8R8A8_SRGB, VK_FORMAT_R8G8B8A8_SRGB})
    for (const auto& f : formats)
      if (f.format == want && f.colorSpace == VK_COLOR_SPACE_SRGB_NONLINEAR_KHR) return f;
  return formats[0];
}

}  // namespace

Swapchain::Swapchain(Context& ctx, VkExtent2D extent) : ctx_(ctx) {
  if (!ctx.surface()) throw Error(ErrorCode::GpuError, "swapchain needs a context with a surface");
  create(extent, VK_NULL_HANDLE);
}

// The members then destroy the semaphores and views, then the swapchain.
Swapchain::~Swapchain() { vkDeviceWaitIdle(ctx_.device()); }

void Swapchain::destroyImages() {
  views_.clear();
  renderFinished_.clear();
  images_.clear();
}

void Swapchain::recreate(VkExtent2D extent) {
  JZ_VK_CHECK(vkDeviceWaitIdle(ctx_.device()));
  destroyImages();
  // Retired once the new one exists, or when create throws.
  const Handle<vkDestroySwapchainKHR> old = std::move(swapchain_);
  create(extent, old.get());
}

void Swapchain::create(VkExtent2D want, VkSwapchainKHR old) {
  VkPhysicalDevice pd = ctx_.physicalDevice();
  VkSurfaceKHR surface = ctx_.surface();
  VkSurfaceCapabilitiesKHR caps;
  JZ_VK_CHECK(vkGetPhysicalDeviceSurfaceCapabilitiesKHR(pd, surface, &caps));
  const VkSurfaceFormatKHR format = chooseFormat(pd, surface);
  if (caps.currentExtent.width != 0xFFFFFFFFu) {
    extent_ = caps.currentExtent;
  } else {
    extent_.width = std::clamp(want.width, caps.minImageExtent.width, caps.maxImageExtent.width);
    extent_.height =
        std::clamp(want.height, caps.minImageExtent.height, caps.maxImageExtent.height);
  }
  extent_.width = std::max(extent_.width, 1u);
  extent_.height = std::max(extent_.height, 1u);
  minImageCount_ = std::max(2u, caps.minImageCount);
  std::uint32_t count = std::max(minImageCount_, 3u);
  if (caps.maxImageCount > 0) count = std::min(count, caps.maxImageCount);
  transferSrc_ = (caps.supportedUsageFlags & VK_IMAGE_USAGE_TRANSFER_SRC_BIT) != 0;
  transferDst_ = (caps.supportedUsageFlags & VK_IMAGE_USAGE_TRANSFER_DST_BIT) != 0;

  VkSwapchainCreateInfoKHR info{VK_STRUCTURE_TYPE_SWAPCHAIN_CREATE_INFO_KHR};
  info.surface = surface;
  info.minImageCount = count;
  info.imageFormat = format.format;
  info.imageColorSpace = format.colorSpace;
  info.imageExtent = extent_;
  info.imageArrayLayers = 1;
  info.imageUsage = VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT |
                    (transferSrc_ ? VkImageUsageFlags(VK_IMAGE_USAGE_TRANSFER_SRC_BIT) : 0u) |
                    (transferDst_ ? VkImageUsageFlags(VK_IMAGE_USAGE_TRANSFER_DST_BIT) : 0u);
  info.imageSharingMode = VK_SHARING_MODE_EXCLUSIVE;
  info.preTransform = caps.currentTransform;
  info.compositeAlpha = VK_COMPOSITE_ALPHA_OPAQUE_BIT_KHR;
  if (!(caps.supportedCompositeAlpha & VK_COMPOSITE_ALPHA_OPAQUE_BIT_KHR))
    info.compositeAlpha = VK_COMPOSITE_ALPHA_INHERIT_BIT_KHR;
  info.presentMode = VK_PRESENT_MODE_FIFO_KHR;  // always supported
  info.clipped = VK_TRUE;
  info.oldSwapchain = old;
  VkSwapchainKHR swapchain = VK_NULL_HANDLE;
  JZ_VK_CHECK(vkCreateSwapchainKHR(ctx_.device(), &info, nullptr, &swapchain));
  swapchain_ = Handle<vkDestroySwapchainKHR>(ctx_.device(), swapchain);
  format_ = format.format;
  ++generation_;

  std::uint32_t n = 0;
  JZ_VK_CHECK(vkGetSwapchainImagesKHR(ctx_.device(), swapchain, &n, nullptr));
  images_.resize(n);
  JZ_VK_CHECK(vkGetSwapchainImagesKHR(ctx_.device(), swapchain, &n, images_.data()));
  for (VkImage image : images_) {
    views_.push_back(createImageView(ctx_.device(), image, format_, VK_IMAGE_ASPECT_COLOR_BIT));
    VkSemaphoreCreateInfo s{VK_STRUCTURE_TYPE_SEMAPHORE_CREATE_INFO};
    VkSemaphore sem = VK_NULL_HANDLE;
    JZ_VK_CHECK(vkCreateSemaphore(ctx_.device(), &s, nullptr, &sem));
    renderFinished_.emplace_back(ctx_.device(), sem);
  }
}

std::optional<std::uint32_t> Swapchain::acquire(VkSemaphore imageAvailable) {
  std::uint32_t index = 0;
  const VkResult r = vkAcquireNextImageKHR(ctx_.device(), swapchain_.get(), UINT64_MAX,
                                           imageAvailable, VK_NULL_HANDLE, &index);
  if (r == VK_ERROR_OUT_OF_DATE_KHR) return std::nullopt;
  if (r != VK_SUBOPTIMAL_KHR) vkCheck(r, "vkAcquireNextImageKHR");
  return index;
}

bool Swapchain::present(std::uint32_t i) {
  VkPresentInfoKHR info{VK_STRUCTURE_TYPE_PRESENT_INFO_KHR};
  const VkSemaphore wait = renderFinished_[i].get();
  const VkSwapchainKHR swapchain = swapchain_.get();
  info.waitSemaphoreCount = 1;
  info.pWaitSemaphores = &wait;
  info.swapchainCount = 1;
  info.pSwapchains = &swapchain;
  info.pImageIndices = &i;
  const VkResult r = vkQueuePresentKHR(ctx_.queue(), &info);
  if (r == VK_ERROR_OUT_OF_DATE_KHR || r == VK_SUBOPTIMAL_KHR) return false;
  vkCheck(r, "vkQueuePresentKHR");
  return true;
}

}  // namespace jz::gpu

#pragma once
// Dear ImGui 1.86 (Debian's libimgui, with its GLFW and Vulkan backends) drawn over the mesh
// pass in a second render pass that loads the swapchain image and ends ready to present.
#include <vulkan/vulkan.h>

#include <optional>
#include <vector>

#include "gpu/context.h"
#include "gpu/handle.h"
#include "gpu/swapchain.h"

struct GLFWwindow;

namespace jz::app {

class ImGuiLayer {
 public:
  /// Installs ImGui's GLFW callbacks (chained to any the caller set before). uiScale: the
  /// window's content scale (HiDPI).
  ImGuiLayer(gpu::Context& ctx, const gpu::Swapchain& swapchain, GLFWwindow* window, float uiScale);
  ~ImGuiLayer();
  ImGuiLayer(const ImGuiLayer&) = delete;
  ImGuiLayer& operator=(const ImGuiLayer&) = delete;

  /// After the swapchain was recreated.
  void onSwapchainRecreated(const gpu::Swapchain& swapchain);
  /// Records ImGui's draw data into cmd: a render pass over swapchain image `image`; with
  /// `only`, drawn inside that rectangle (framebuffer pixels) alone.
  void record(VkCommandBuffer cmd, std::uint32_t image, VkExtent2D extent,
              const std::optional<VkRect2D>& only = std::nullopt);
  /// The same over an image of the swapchain's format in COLOR_ATTACHMENT_OPTIMAL (the
  /// composite), left in TRANSFER_SRC_OPTIMAL. The view's framebuffer is made on first use.
  void recordInto(VkCommandBuffer cmd, VkImageView view, VkExtent2D extent);

 private:
  void makeRenderPasses(VkDevice dev, VkFormat format);
  void makeDescriptorPool(VkDevice dev);
  void startImGui(const gpu::Swapchain& swapchain, GLFWwindow* window, float uiScale);
  void makeFramebuffers(const gpu::Swapchain& swapchain);
  void destroyFramebuffers();
  /// ImGui's backends and context, before the members they use are destroyed.
  void shutdownImGui();

  // Destroyed bottom-up, after shutdownImGui: the framebuffers, then the passes they were
  // made for and the descriptor pool (the device is the context's, which outlives this).
  gpu::Context& ctx_;
  gpu::Handle<vkDestroyDescriptorPool> pool_;
  gpu::Handle<vkDestroyRenderPass> renderPass_, offscreenPass_;
  std::vector<gpu::Handle<vkDestroyFramebuffer>> framebuffers_;  // one a swapchain image
  gpu::Handle<vkDestroyFramebuffer> offscreenFramebuffer_;
  VkImageView offscreenView_ = VK_NULL_HANDLE;
  VkExtent2D offscreenExtent_{0, 0};
  bool vulkanInit_ = false, glfwInit_ = false;
};

}  // namespace jz::app

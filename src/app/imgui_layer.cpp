#include "app/imgui_layer.h"

#include <imgui.h>
#include <backends/imgui_impl_glfw.h>
#include <backends/imgui_impl_vulkan.h>

#include <algorithm>

#include "core/error.h"
#include "gpu/framebuffer.h"
#include "gpu/vk_check.h"

namespace jz::app {
namespace {

void checkImGuiVk(VkResult r) { jz::gpu::vkCheck(r, "Dear ImGui Vulkan backend"); }

}  // namespace

// Two compatible passes over the swapchain's format: onto the swapchain image (ending ready to
// present) and into the composite (ending ready to be copied from).
void ImGuiLayer::makeRenderPasses(VkDevice dev, VkFormat format) {
  VkAttachmentDescription att{};
  att.format = format;
  att.samples = VK_SAMPLE_COUNT_1_BIT;
  att.loadOp = VK_ATTACHMENT_LOAD_OP_LOAD;  // the mesh pass drew the model already
  att.storeOp = VK_ATTACHMENT_STORE_OP_STORE;
  att.stencilLoadOp = VK_ATTACHMENT_LOAD_OP_DONT_CARE;
  att.stencilStoreOp = VK_ATTACHMENT_STORE_OP_DONT_CARE;
  att.initialLayout = VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL;
  att.finalLayout = VK_IMAGE_LAYOUT_PRESENT_SRC_KHR;
  const VkAttachmentReference ref{0, VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL};
  VkSubpassDescription subpass{};
  subpass.pipelineBindPoint = VK_PIPELINE_BIND_POINT_GRAPHICS;
  subpass.colorAttachmentCount = 1;
  subpass.pColorAttachments = &ref;
  VkSubpassDependency deps[2]{};
  // The mesh pass's colour writes come before the UI reads and blends over them.
  deps[0].srcSubpass = VK_SUBPASS_EXTERNAL;
  deps[0].dstSubpass = 0;
  deps[0].srcStageMask = VK_PIPELINE_STAGE_COLOR_ATTACHMENT_OUTPUT_BIT;
  deps[0].srcAccessMask = VK_ACCESS_COLOR_ATTACHMENT_WRITE_BIT;
  deps[0].dstStageMask = VK_PIPELINE_STAGE_COLOR_ATTACHMENT_OUTPUT_BIT;
  deps[0].dstAccessMask = VK_ACCESS_COLOR_ATTACHMENT_READ_BIT | VK_ACCESS_COLOR_ATTACHMENT_WRITE_BIT;
  // A screenshot copies the image after the UI is drawn.
  deps[1].srcSubpass = 0;
  deps[1].dstSubpass = VK_SUBPASS_EXTERNAL;
  deps[1].srcStageMask = VK_PIPELINE_STAGE_COLOR_ATTACHMENT_OUTPUT_BIT;
  deps[1].srcAccessMask = VK_ACCESS_COLOR_ATTACHMENT_WRITE_BIT;
  deps[1].dstStageMask = VK_PIPELINE_STAGE_TRANSFER_BIT;
  deps[1].dstAccessMask = VK_ACCESS_TRANSFER_READ_BIT;
  VkRenderPassCreateInfo rp{VK_STRUCTURE_TYPE_RENDER_PASS_CREATE_INFO};
  rp.attachmentCount = 1;
  rp.pAttachments = &att;
  rp.subpassCount = 1;
  rp.pSubpasses = &subpass;
  rp.dependencyCount = 2;
  rp.pDependencies = deps;
  VkRenderPass pass = VK_NULL_HANDLE;
  JZ_VK_CHECK(vkCreateRenderPass(dev, &rp, nullptr, &pass));
  renderPass_ = gpu::Handle<vkDestroyRenderPass>(dev, pass);
  // The same pass into an image that is copied from afterwards (the composite): compatible
  // with the first, so ImGui's pipeline serves both.
  att.finalLayout = VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL;
  JZ_VK_CHECK(vkCreateRenderPass(dev, &rp, nullptr, &pass));
  offscreenPass_ = gpu::Handle<vkDestroyRenderPass>(dev, pass);
}

void ImGuiLayer::makeDescriptorPool(VkDevice dev) {
  VkDescriptorPoolSize size{VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, 16};
  VkDescriptorPoolCreateInfo dp{VK_STRUCTURE_TYPE_DESCRIPTOR_POOL_CREATE_INFO};
  dp.flags = VK_DESCRIPTOR_POOL_CREATE_FREE_DESCRIPTOR_SET_BIT;
  dp.maxSets = 16;
  dp.poolSizeCount = 1;
  dp.pPoolSizes = &size;
  VkDescriptorPool pool = VK_NULL_HANDLE;
  JZ_VK_CHECK(vkCreateDescriptorPool(dev, &dp, nullptr, &pool));
  pool_ = gpu::Handle<vkDestroyDescriptorPool>(dev, pool);
}

// ImGui's context (light style, scaled for HiDPI, no ini file) and its GLFW and Vulkan
// backends, with the font texture uploaded.
void ImGuiLayer::startImGui(const gpu::Swapchain& swapchain, GLFWwindow* window, float uiScale) {
  IMGUI_CHECKVERSION();
  ImGui::CreateContext();
  ImGuiIO& io = ImGui::GetIO();
  io.IniFilename = nullptr;  // the layout is the program's, not a file's next to the cwd
  ImGui::StyleColorsLight();
  ImGui::GetStyle().ScaleAllSizes(uiScale);
  io.FontGlobalScale = uiScale;
  if (!ImGui_ImplGlfw_InitForVulkan(window, true))
    throw Error(ErrorCode::GpuError, "Dear ImGui: GLFW backend failed to start");
  glfwInit_ = true;

  ImGui_ImplVulkan_InitInfo info{};
  info.Instance = ctx_.instance();
  info.PhysicalDevice = ctx_.physicalDevice();
  info.Device = ctx_.device();
  info.QueueFamily = ctx_.queueFamily();
  info.Queue = ctx_.queue();
  info.DescriptorPool = pool_.get();
  info.Subpass = 0;
  info.MinImageCount = swapchain.minImageCount();
  info.ImageCount = swapchain.imageCount();
  info.MSAASamples = VK_SAMPLE_COUNT_1_BIT;
  info.CheckVkResultFn = checkImGuiVk;
  if (!ImGui_ImplVulkan_Init(&info, renderPass_.get()))
    throw Error(ErrorCode::GpuError, "Dear ImGui: Vulkan backend failed to start");
  vulkanInit_ = true;
  ctx_.submitAndWait([](VkCommandBuffer cmd) { ImGui_ImplVulkan_CreateFontsTexture(cmd); });
  ImGui_ImplVulkan_DestroyFontUploadObjects();
}

ImGuiLayer::ImGuiLayer(gpu::Context& ctx, const gpu::Swapchain& swapchain, GLFWwindow* window,
                       float uiScale)
    : ctx_(ctx) {
  try {
    makeRenderPasses(ctx.device(), swapchain.format());
    makeDescriptorPool(ctx.device());
    startImGui(swapchain, window, uiScale);
    makeFramebuffers(swapchain);
  } catch (...) {
    shutdownImGui();  // the members made so far destroy themselves
    throw;
  }
}

ImGuiLayer::~ImGuiLayer() { shutdownImGui(); }

void ImGuiLayer::shutdownImGui() {
  // Before the members go: ImGui's pipeline was made with renderPass_ and its font's
  // descriptor set comes from pool_.
  if (ctx_.device()) vkDeviceWaitIdle(ctx_.device());
  if (vulkanInit_) ImGui_ImplVulkan_Shutdown();
  if (glfwInit_) ImGui_ImplGlfw_Shutdown();
  if (ImGui::GetCurrentContext()) ImGui::DestroyContext();
  vulkanInit_ = glfwInit_ = false;
}

void ImGuiLayer::makeFramebuffers(const gpu::Swapchain& swapchain) {
  for (std::uint32_t i = 0; i < swapchain.imageCount(); ++i)
    framebuffers_.push_back(
        gpu::makeFramebuffer(ctx_.device(), renderPass_.get(), swapchain.extent(), {swapchain.view(i)}));
}

void ImGuiLayer::destroyFramebuffers() {
  framebuffers_.clear();
  offscreenFramebuffer_.reset();
  offscreenView_ = VK_NULL_HANDLE;
}

void ImGuiLayer::onSwapchainRecreated(const gpu::Swapchain& swapchain) {
  destroyFramebuffers();
  ImGui_ImplVulkan_SetMinImageCount(swapchain.minImageCount());
  makeFramebuffers(swapchain);
}

void ImGuiLayer::record(VkCommandBuffer cmd, std::uint32_t image, VkExtent2D extent,
                        const std::optional<VkRect2D>& only) {
  VkRenderPassBeginInfo begin{VK_STRUCTURE_TYPE_RENDER_PASS_BEGIN_INFO};
  begin.renderPass = renderPass_.get();
  begin.framebuffer = framebuffers_[image].get();
  begin.renderArea = only.value_or(VkRect2D{{0, 0}, extent});
  ImDrawData* data = ImGui::GetDrawData();
  std::vector<ImVec4> clips;
  if (only) {
    // Every draw command clipped to the rectangle (in ImGui's coordinates): commands outside
    // it are skipped by the backend; the rest rasterize only there.
    const ImVec2 s = data->FramebufferScale;
    const float x0 = float(only->offset.x) / s.x, y0 = float(only->offset.y) / s.y;
    const float x1 = float(only->offset.x + int(only->extent.width)) / s.x;
    const float y1 = float(only->offset.y + int(only->extent.height)) / s.y;
    for (int n = 0; n < data->CmdListsCount; ++n)
      for (ImDrawCmd& c : data->CmdLists[n]->CmdBuffer) {
        clips.push_back(c.ClipRect);
        c.ClipRect = ImVec4(std::max(c.ClipRect.x, x0), std::max(c.ClipRect.y, y0), std::min(c.ClipRect.z, x1),
                            std::min(c.ClipRect.w, y1));
      }
  }
  vkCmdBeginRenderPass(cmd, &begin, VK_SUBPASS_CONTENTS_INLINE);
  ImGui_ImplVulkan_RenderDrawData(data, cmd);
  vkCmdEndRenderPass(cmd);
  std::size_t k = 0;  // the draw data as ImGui made it, for another pass this frame
  if (only)
    for (int n = 0; n < data->CmdListsCount; ++n)
      for (ImDrawCmd& c : data->CmdLists[n]->CmdBuffer) c.ClipRect = clips[k++];
}

void ImGuiLayer::recordInto(VkCommandBuffer cmd, VkImageView view, VkExtent2D extent) {
  if (view != offscreenView_ || extent.width != offscreenExtent_.width || extent.height != offscreenExtent_.height) {
    vkDeviceWaitIdle(ctx_.device());  // the old framebuffer may be in use
    offscreenFramebuffer_.reset();
    offscreenFramebuffer_ = gpu::makeFramebuffer(ctx_.device(), offscreenPass_.get(), extent, {view});
    offscreenView_ = view;
    offscreenExtent_ = extent;
  }
  VkRenderPassBeginInfo begin{VK_STRUCTURE_TYPE_RENDER_PASS_BEGIN_INFO};
  begin.renderPass = offscreenPass_.get();
  begin.framebuffer = offscreenFramebuffer_.get();
  begin.renderArea = {{0, 0}, extent};
  vkCmdBeginRenderPass(cmd, &begin, VK_SUBPASS_CONTENTS_INLINE);
  ImGui_ImplVulkan_RenderDrawData(ImGui::GetDrawData(), cmd);
  vkCmdEndRenderPass(cmd);
}

}  // namespace jz::app

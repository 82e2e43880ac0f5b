#include "app/frame_renderer.h"

#define GLFW_INCLUDE_VULKAN
#include <GLFW/glfw3.h>
#include <imgui.h>

#include <cmath>
#include <string_view>

#include "app/frame_times.h"
#include "app/screen_picker.h"
#include "core/log.h"
#include "gpu/vk_check.h"

namespace jz::app {
namespace {

float srgbToLinear(float c) { return c <= 0.04045f ? c / 12.92f : std::pow((c + 0.055f) / 1.055f, 2.4f); }

bool sameCamera(const Camera& a, const Camera& b) {
  return a.eye == b.eye && a.target == b.target && a.up == b.up && a.fovYDeg == b.fovYDeg && a.width == b.width &&
         a.height == b.height && a.nearPlane == b.nearPlane && a.farPlane == b.farPlane;
}

// What ImGui drew this frame (vertices, indices, commands): equal hashes, same pixels.
std::uint64_t drawDataHash() {
  const ImDrawData* d = ImGui::GetDrawData();
  std::uint64_t h = 1469598103934665603ull;
  auto mix = [&h](const void* p, std::size_t n) {
    h ^= std::hash<std::string_view>{}(std::string_view(static_cast<const char*>(p), n)) + 0x9e3779b97f4a7c15ull +
         (h << 6) + (h >> 2);
  };
  if (!d) return h;
  mix(&d->DisplaySize, sizeof d->DisplaySize);
  for (int n = 0; n < d->CmdListsCount; ++n) {
    const ImDrawList* l = d->CmdLists[n];
    mix(l->VtxBuffer.Data, std::size_t(l->VtxBuffer.Size) * sizeof(ImDrawVert));
    mix(l->IdxBuffer.Data, std::size_t(l->IdxBuffer.Size) * sizeof(ImDrawIdx));
    for (const ImDrawCmd& c : l->CmdBuffer) {
      mix(&c.ClipRect, sizeof c.ClipRect);
      mix(&c.TextureId, sizeof c.TextureId);
      const unsigned counts[3] = {c.ElemCount, c.IdxOffset, c.VtxOffset};
      mix(counts, sizeof counts);
    }
  }
  return h;
}

bool isBgra(VkFormat f) { return f == VK_FORMAT_B8G8R8A8_SRGB || f == VK_FORMAT_B8G8R8A8_UNORM; }

VkRenderPassBeginInfo passBegin(VkRenderPass pass, VkFramebuffer framebuffer, VkRect2D area,
                                const VkClearValue* clears) {
  VkRenderPassBeginInfo rp{VK_STRUCTURE_TYPE_RENDER_PASS_BEGIN_INFO};
  rp.renderPass = pass;
  rp.framebuffer = framebuffer;
  rp.renderArea = area;
  rp.clearValueCount = clears ? 3 : 0;
  rp.pClearValues = clears;
  return rp;
}

}  // namespace

// One frame's draws: the model as `jianzhi render` draws it (MeshRenderer: smooth crease
// normals, the look's outline) and the overlays, at the view's extent and camera.
struct FrameRenderer::Draw {
  const SceneMeshes& meshes;
  const render::RenderOptions& look;
  VkExtent2D viewExtent;
  Camera viewCamera;
  VkClearValue clears[3]{};
  render::PaperShading stencil;  // the pattern before trimming: gold paper over red
  render::PaperShading marked;   // could not be cut: grey-blue, stays a preview

  Draw(const SceneMeshes& m, const render::RenderOptions& l, VkExtent2D extent, const Camera& camera)
      : meshes(m), look(l), viewExtent(extent), viewCamera(camera) {
    clears[0].color = {{srgbToLinear(look.background.x), srgbToLinear(look.background.y),
                        srgbToLinear(look.background.z), 1.0f}};
    clears[1].color.uint32[0] = render::kBackgroundId;
    clears[2].depthStencil = {1.0f, 0};
    stencil.front = stencil.back = {1.0f, 0.78f, 0.25f};
    stencil.ambient = 0.6f;
    marked.front = marked.back = {0.45f, 0.55f, 0.7f};
    marked.ambient = 0.6f;
  }
  [[nodiscard]] VkRect2D area() const { return {{0, 0}, viewExtent}; }
  void model(VkCommandBuffer cmd, const render::MeshPass& pass) const {
    const render::GpuMesh& live = meshes.live();
    pass.recordDraw(cmd, viewExtent, live, render::meshPushConstants(viewCamera, live.centre, look.shading, 0),
                    look.shading.outline);
  }
  void overlay(VkCommandBuffer cmd, const render::MeshPass& pass, const render::GpuMesh& m,
               const render::PaperShading& shade, std::uint32_t idBase) const {
    if (!m.faceCount) return;
    pass.recordDraw(cmd, viewExtent, m.positions.handle(), m.indices.handle(), m.faceCount * 3,
                    render::meshPushConstants(viewCamera, m.centre, shade, idBase));
  }
};

FrameRenderer::FrameRenderer(gpu::Context& ctx, GLFWwindow* window, const WindowEvents& events,
                             double movingScale, bool partialRedraw)
    : ctx_(ctx), window_(window), events_(events), movingScale_(movingScale), partialRedraw_(partialRedraw),
      capture_(ctx) {
  const int fw = events_.framebufferWidth, fh = events_.framebufferHeight;
  swapchain_ = std::make_unique<gpu::Swapchain>(ctx_, VkExtent2D{std::uint32_t(fw), std::uint32_t(fh)});
  pass_ = std::make_unique<render::MeshPass>(ctx_, render::screenPassFormats(swapchain_->format()));
  cachePass_ = std::make_unique<render::MeshPass>(ctx_, render::cachePassFormats(swapchain_->format()));
  loadPass_ = std::make_unique<render::MeshPass>(ctx_, render::screenPassFormats(swapchain_->format(), true));
  screen_ = std::make_unique<render::ScreenTarget>(ctx_, *pass_, *swapchain_, cachePass_.get(), movingScale_);
  float sx = 1, sy = 1;
  glfwGetWindowContentScale(window_, &sx, &sy);
  imgui_ = std::make_unique<ImGuiLayer>(ctx_, *swapchain_, window_, std::max(1.0f, sx));

  cmd_ = gpu::CommandBuffer(ctx_.device(), ctx_.commandPool());
  VkSemaphoreCreateInfo si{VK_STRUCTURE_TYPE_SEMAPHORE_CREATE_INFO};
  VkSemaphore imageAvailable = VK_NULL_HANDLE;
  JZ_VK_CHECK(vkCreateSemaphore(ctx_.device(), &si, nullptr, &imageAvailable));
  imageAvailable_ = gpu::Handle<vkDestroySemaphore>(ctx_.device(), imageAvailable);
  VkFenceCreateInfo fi{VK_STRUCTURE_TYPE_FENCE_CREATE_INFO};
  VkFence fence = VK_NULL_HANDLE;
  JZ_VK_CHECK(vkCreateFence(ctx_.device(), &fi, nullptr, &fence));
  fence_ = gpu::Handle<vkDestroyFence>(ctx_.device(), fence);
}

FrameRenderer::~FrameRenderer() {
  vkDeviceWaitIdle(ctx_.device());
  imgui_.reset();
}

void FrameRenderer::forgetCache() {
  cacheValid_ = false;
  compositeValid_ = false;
}

bool FrameRenderer::fitWindow() {
  const int fw = events_.framebufferWidth, fh = events_.framebufferHeight;
  if (!needRecreate_ && std::uint32_t(fw) == swapchain_->extent().width &&
      std::uint32_t(fh) == swapchain_->extent().height)
    return false;
  recreateSwapchain();
  return true;
}

void FrameRenderer::recreateSwapchain() {
  while ((events_.framebufferWidth == 0 || events_.framebufferHeight == 0) &&
         !glfwWindowShouldClose(window_))  // minimized
    glfwWaitEvents();
  const int fw = events_.framebufferWidth, fh = events_.framebufferHeight;
  screen_.reset();
  swapchain_->recreate({std::uint32_t(std::max(fw, 1)), std::uint32_t(std::max(fh, 1))});
  screen_ = std::make_unique<render::ScreenTarget>(ctx_, *pass_, *swapchain_, cachePass_.get(), movingScale_);
  cacheValid_ = false;
  compositeValid_ = false;
  imgui_->onSwapchainRecreated(*swapchain_);
  needRecreate_ = false;
}

bool FrameRenderer::cacheCurrent(const FrameRequest& request, const render::RenderOptions& look,
                                 const SceneMeshes& meshes, const Camera& camera) const {
  return cacheValid_ && cachedRevision_ == meshes.liveRevision() && sameCamera(cachedCamera_, camera) &&
         !cachedReduced_ && cachedFailed_ == meshes.failedRevision() && cachedLook_ == *request.documentLook &&
         cachedLookImage_ == look.backgroundImage.get();
}

void FrameRenderer::drawCache(VkCommandBuffer cmd, const Draw& d) {
  const VkRenderPassBeginInfo rp = passBegin(cachePass_->renderPass(), screen_->cacheFramebuffer(), d.area(), d.clears);
  vkCmdBeginRenderPass(cmd, &rp, VK_SUBPASS_CONTENTS_INLINE);
  d.model(cmd, *cachePass_);
  d.overlay(cmd, *cachePass_, d.meshes.failed(), d.marked, kFailedIdBase);
  vkCmdEndRenderPass(cmd);
}

void FrameRenderer::drawCacheWithHostLook(VkCommandBuffer cmd, const Draw& d, VkExtent2D extent) {
  // The cached frame drawn and read back first (colour and IDs), the look's host parts drawn
  // on it by the functions `jianzhi render` uses, and the result copied back into the cached
  // frame: every frame that copies the cache carries it.
  const auto tl = Clock::now();
  if (!hostLook_) hostLook_ = std::make_unique<render::HostLook>(ctx_);
  ctx_.submitAndWait([&](VkCommandBuffer c) {
    drawCache(c, d);
    screen_->recordCopyOut(c, render::ScreenTarget::CopyFrom::Cache);
    hostLook_->recordReadColour(c, screen_->cacheColorImage(), extent, isBgra(swapchain_->format()));
  });
  const auto tr = Clock::now();
  screen_->read(lookFrame_);
  const auto th = Clock::now();
  hostLook_->apply(lookFrame_, d.look);
  hostLook_->recordWriteColour(cmd, screen_->cacheColorImage());
  costs_.lookMs = seconds(tl, Clock::now()) * 1e3;
  log::info("look drawn on the cached frame: ", costs_.lookMs, " ms (draw and read back ", seconds(tl, tr) * 1e3,
            " ms, image and outline ", seconds(th, Clock::now()) * 1e3, " ms)");
}

bool FrameRenderer::drawOverCache(VkCommandBuffer cmd, const Draw& d, std::uint32_t image, VkExtent2D extent,
                                  bool cacheDrawn, const FrameRequest& request) {
  // Model and panels once into the composite (again when the panels change); each frame copies
  // it onto the screen and redraws, inside the preview's rectangle only, the cached model, the
  // preview and the panels over them: the panels are most of what lavapipe rasterizes.
  const bool partial = partialRedraw_;  // else the cached frame, preview and panels whole
  const std::uint64_t ui = partial ? drawDataHash() : 0;
  const bool uiRedrawn = !partial || cacheDrawn || !compositeValid_ || ui != compositeHash_;
  if (partial && uiRedrawn) {
    screen_->recordCompositeFromCache(cmd);
    imgui_->recordInto(cmd, screen_->compositeView(), extent);
    compositeValid_ = true;
    compositeHash_ = ui;
  }
  if (dirtyOverlay_ != d.meshes.previewRevision() || !sameCamera(dirtyCamera_, d.viewCamera)) {
    dirty_ = screenRectOf(*request.preview, d.viewCamera);
    dirtyOverlay_ = d.meshes.previewRevision();
    dirtyCamera_ = d.viewCamera;
  }
  // At least a pixel: the passes below bring the image to where the UI pass expects it.
  const VkRect2D r = dirty_.empty() ? VkRect2D{{0, 0}, {1, 1}}
                                    : VkRect2D{{dirty_.x, dirty_.y}, {std::uint32_t(dirty_.width),
                                                                      std::uint32_t(dirty_.height)}};
  const VkImage swapImage = swapchain_->image(image);
  if (partial)
    screen_->recordDirtyRestore(cmd, swapImage, r);
  else
    screen_->recordRestore(cmd, swapImage, /*restoreId=*/false);
  const VkRenderPassBeginInfo rp =
      passBegin(loadPass_->renderPass(), screen_->framebuffer(image), partial ? r : VkRect2D{{0, 0}, extent}, nullptr);
  vkCmdBeginRenderPass(cmd, &rp, VK_SUBPASS_CONTENTS_INLINE);
  d.overlay(cmd, *loadPass_, d.meshes.preview(), d.stencil, kPreviewIdBase);
  vkCmdEndRenderPass(cmd);
  // Picking reads the model: while the preview moves over the cached frame, its ID and
  // depth (copied out once, when it is drawn) stay what a pick sees.
  if (cacheDrawn) screen_->recordCopyOut(cmd, render::ScreenTarget::CopyFrom::Cache);
  imgui_->record(cmd, image, extent, partial ? std::optional<VkRect2D>(r) : std::nullopt);
  return uiRedrawn;
}

void FrameRenderer::drawWhole(VkCommandBuffer cmd, const Draw& d, std::uint32_t image, VkExtent2D extent,
                              bool reduced) {
  compositeValid_ = false;  // the cached frame may be drawn again before the next gesture
  const render::MeshPass& over = reduced ? *cachePass_ : *pass_;
  const VkRenderPassBeginInfo rp = passBegin(
      over.renderPass(), reduced ? screen_->reducedFramebuffer() : screen_->framebuffer(image), d.area(), d.clears);
  vkCmdBeginRenderPass(cmd, &rp, VK_SUBPASS_CONTENTS_INLINE);
  d.model(cmd, over);
  d.overlay(cmd, over, d.meshes.preview(), d.stencil, kPreviewIdBase);
  d.overlay(cmd, over, d.meshes.failed(), d.marked, kFailedIdBase);
  vkCmdEndRenderPass(cmd);
  if (reduced) screen_->recordReducedBlit(cmd, swapchain_->image(image));
  using CopyFrom = render::ScreenTarget::CopyFrom;
  screen_->recordCopyOut(cmd, reduced ? CopyFrom::Reduced : CopyFrom::Screen);
  imgui_->record(cmd, image, extent);
}

DrawnFrame FrameRenderer::draw(const FrameRequest& request, const SceneMeshes& meshes) {
  DrawnFrame drawn;
  const auto start = Clock::now();
  costs_.lookMs = 0;
  const auto index = swapchain_->acquire(imageAvailable_.get());
  costs_.acquireMs = seconds(start, Clock::now()) * 1e3;
  if (!index) {
    needRecreate_ = true;
    return drawn;
  }
  drawn.acquired = true;
  const VkExtent2D extent = swapchain_->extent();
  const bool capture = !request.capture.empty() && swapchain_->canCopyOut();
  const VkCommandBuffer cmd = cmd_.get();
  JZ_VK_CHECK(vkResetCommandBuffer(cmd, 0));
  VkCommandBufferBeginInfo bi{VK_STRUCTURE_TYPE_COMMAND_BUFFER_BEGIN_INFO};
  bi.flags = VK_COMMAND_BUFFER_USAGE_ONE_TIME_SUBMIT_BIT;
  JZ_VK_CHECK(vkBeginCommandBuffer(cmd, &bi));
  // The scene's look, as `jianzhi render` draws it: the background image and the silhouette
  // outline are drawn on the host (render/host_look.h), on the cached frame.
  const render::RenderOptions look = request.look(int(extent.height));
  // Adaptive resolution while the camera moves: the 3D view into the reduced frame, scaled
  // onto the screen; picking reads the reduced frame. While a pattern is dragged the model
  // comes from the cached frame, and scaling up cost lavapipe more than the copy it saves.
  const bool reduced = request.moving && !request.editing && !capture && screen_->hasReduced();
  const VkExtent2D viewExtent = reduced ? screen_->reducedExtent() : extent;
  Camera viewCamera = request.camera;
  viewCamera.width = int(viewExtent.width);
  viewCamera.height = int(viewExtent.height);
  // With a look drawn on the host every frame but those of a moving camera comes from the
  // cached frame, which carries it; while the camera orbits or pans the frames show the
  // look's flat colour, and the frame after the camera stops draws them.
  const bool hostLook = render::hasHostLook(look) && screen_->hasCache();
  const bool overlayOnly = screen_->hasCache() && (request.editing || (hostLook && !request.moving));
  const Draw d(meshes, look, viewExtent, viewCamera);
  bool cacheDrawn = false;
  if (overlayOnly) {
    if (!cacheCurrent(request, look, meshes, request.camera)) {
      if (hostLook)
        drawCacheWithHostLook(cmd, d, extent);
      else
        drawCache(cmd, d);
      cachedLook_ = *request.documentLook;
      cachedLookImage_ = look.backgroundImage.get();
      cacheValid_ = true;
      cachedRevision_ = meshes.liveRevision();
      cachedFailed_ = meshes.failedRevision();
      cachedCamera_ = request.camera;
      cachedReduced_ = false;
      cacheDrawn = true;
    }
    drawn.uiRedrawn = drawOverCache(cmd, d, *index, extent, cacheDrawn, request);
  } else {
    drawWhole(cmd, d, *index, extent, reduced);
  }
  if (capture) capture_.record(cmd, swapchain_->image(*index), extent);
  JZ_VK_CHECK(vkEndCommandBuffer(cmd));
  submitAndPresent(cmd, *index, start);
  drawn.pickable = !overlayOnly || cacheDrawn;
  drawn.camera = viewCamera;
  if (capture) capture_.write(request.capture, extent, isBgra(swapchain_->format()));
  return drawn;
}

void FrameRenderer::submitAndPresent(VkCommandBuffer cmd, std::uint32_t image, Clock::time_point start) {
  const VkSemaphore imageAvailable = imageAvailable_.get();
  const VkFence fence = fence_.get();
  const VkPipelineStageFlags waitStage = VK_PIPELINE_STAGE_COLOR_ATTACHMENT_OUTPUT_BIT;
  const VkSemaphore done = swapchain_->renderFinished(image);
  VkSubmitInfo si{VK_STRUCTURE_TYPE_SUBMIT_INFO};
  si.waitSemaphoreCount = 1;
  si.pWaitSemaphores = &imageAvailable;
  si.pWaitDstStageMask = &waitStage;
  si.commandBufferCount = 1;
  si.pCommandBuffers = &cmd;
  si.signalSemaphoreCount = 1;
  si.pSignalSemaphores = &done;
  JZ_VK_CHECK(vkResetFences(ctx_.device(), 1, &fence));
  const auto ts = Clock::now();
  costs_.recordMs = seconds(start, ts) * 1e3 - costs_.acquireMs;
  JZ_VK_CHECK(vkQueueSubmit(ctx_.queue(), 1, &si, fence));
  // One frame in flight: the ID and depth images are shared, and picking reads this frame.
  JZ_VK_CHECK(vkWaitForFences(ctx_.device(), 1, &fence, VK_TRUE, UINT64_MAX));
  const auto tw = Clock::now();
  if (!swapchain_->present(image)) needRecreate_ = true;
  costs_.gpuMs = seconds(ts, tw) * 1e3;
  costs_.presentMs = seconds(tw, Clock::now()) * 1e3;
}

}  // namespace jz::app

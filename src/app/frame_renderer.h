#pragma once
// Drawing the viewer's frames into the window's swapchain: the model (the live mesh), the
// preview and the failed-placement overlays with the mesh pass, then the panels (ImGui). While
// only a preview moves, the model is drawn once into a cached frame (with the look's host
// parts, render/host_look.h), model and panels once into a composite, and each frame copies the
// composite and redraws only the preview's rectangle over it; while the camera moves, the 3D
// view is drawn at a reduced size and scaled up. One frame is in flight: picking reads the
// frame just drawn (readPickFrame).
#include <vulkan/vulkan.h>

#include <cstdint>
#include <filesystem>
#include <functional>
#include <memory>

#include "app/imgui_layer.h"
#include "app/scene_meshes.h"
#include "app/screen_capture.h"
#include "app/screen_rect.h"
#include "app/window_events.h"
#include "core/triangle_soup.h"
#include "gpu/command_buffer.h"
#include "gpu/context.h"
#include "gpu/handle.h"
#include "gpu/swapchain.h"
#include "render/frame.h"
#include "render/host_look.h"
#include "render/mesh_pass.h"
#include "render/mesh_renderer.h"
#include "render/screen_target.h"
#include "view/camera.h"
#include "view/look.h"

struct GLFWwindow;

namespace jz::app {

/// What one frame shows.
struct FrameRequest {
  Camera camera;         // the view camera, at the window's size
  bool editing = false;  // a placement's gesture: only its preview changes
  bool moving = false;   // editing, or the camera being orbited or panned
  std::filesystem::path capture;  // write the frame to this PNG (empty: none)
  /// The scene's look drawn at a height in pixels (render::renderOptionsFor, with its
  /// background image); asked once the frame's image is acquired.
  std::function<render::RenderOptions(int heightPx)> look;
  const Look* documentLook = nullptr;  // the document's look (the cached frame keeps one)
  const TriangleSoup* preview = nullptr;  // the preview overlay (its rectangle on screen)
};

/// What a frame drew, for picking and timing.
struct DrawnFrame {
  bool acquired = false;  // a swapchain image was drawn and presented
  bool pickable = false;  // the triangle-ID and depth images picking reads were drawn
  Camera camera;          // the camera they were drawn with (their size)
  bool uiRedrawn = true;  // the panels were drawn whole
};

/// What the last frame cost, milliseconds.
struct FrameCosts {
  double acquireMs = 0, recordMs = 0, gpuMs = 0, presentMs = 0, lookMs = 0;
};

class FrameRenderer {
 public:
  /// events: the window's sizes (GLFW's callbacks). movingScale: the reduced frame's share of
  /// the window; partialRedraw: redraw only the preview's rectangle while it moves.
  FrameRenderer(gpu::Context& ctx, GLFWwindow* window, const WindowEvents& events, double movingScale,
                bool partialRedraw);
  ~FrameRenderer();
  FrameRenderer(const FrameRenderer&) = delete;
  FrameRenderer& operator=(const FrameRenderer&) = delete;

  [[nodiscard]] VkExtent2D extent() const { return swapchain_->extent(); }
  /// Remakes the swapchain and everything sized by it when the window's framebuffer changed
  /// size or the last present asked for it (waits while the window is minimized); true if so.
  bool fitWindow();
  /// Records, submits and presents one frame (nothing when the image cannot be acquired).
  DrawnFrame draw(const FrameRequest& request, const SceneMeshes& meshes);
  /// The triangle-ID and depth images of the last pickable frame, to the host.
  void readPickFrame(render::Frame& frame) const { screen_->read(frame); }
  /// A new document: the cached frame and composite are drawn again.
  void forgetCache();
  [[nodiscard]] const FrameCosts& costs() const { return costs_; }

 private:
  struct Draw;
  void recreateSwapchain();
  bool cacheCurrent(const FrameRequest& request, const render::RenderOptions& look, const SceneMeshes& meshes,
                    const Camera& camera) const;
  void drawCache(VkCommandBuffer cmd, const Draw& d);
  void drawCacheWithHostLook(VkCommandBuffer cmd, const Draw& d, VkExtent2D extent);
  bool drawOverCache(VkCommandBuffer cmd, const Draw& d, std::uint32_t image, VkExtent2D extent, bool cacheDrawn,
                     const FrameRequest& request);
  void drawWhole(VkCommandBuffer cmd, const Draw& d, std::uint32_t image, VkExtent2D extent, bool reduced);
  void submitAndPresent(VkCommandBuffer cmd, std::uint32_t image, std::chrono::steady_clock::time_point start);

  gpu::Context& ctx_;
  GLFWwindow* window_;
  const WindowEvents& events_;
  double movingScale_;
  bool partialRedraw_;
  std::unique_ptr<gpu::Swapchain> swapchain_;
  std::unique_ptr<render::MeshPass> pass_;       // the model onto the screen, from a clear
  std::unique_ptr<render::MeshPass> cachePass_;  // the model into the cached frame
  std::unique_ptr<render::MeshPass> loadPass_;   // overlays over the restored cached frame
  std::unique_ptr<render::ScreenTarget> screen_;
  std::unique_ptr<ImGuiLayer> imgui_;
  bool needRecreate_ = false;

  // The cached frame (model, failed placements, the look's host parts) and what it shows.
  bool cacheValid_ = false;
  bool cachedReduced_ = false;
  std::uint64_t cachedRevision_ = ~0ull, cachedFailed_ = ~0ull;
  Camera cachedCamera_;
  Look cachedLook_;
  const render::BackgroundImage* cachedLookImage_ = nullptr;
  std::unique_ptr<render::HostLook> hostLook_;
  render::Frame lookFrame_;
  // The composite (cached frame + panels) and the preview's rectangle on screen.
  bool compositeValid_ = false;
  std::uint64_t compositeHash_ = 0;
  PixelRect dirty_;
  std::uint64_t dirtyOverlay_ = ~0ull;
  Camera dirtyCamera_;

  ScreenCapture capture_;
  FrameCosts costs_;
  // The frame's command buffer, semaphore and fence: destroyed before the swapchain and
  // passes above (after the device is idle); the context outlives the renderer.
  gpu::CommandBuffer cmd_;
  gpu::Handle<vkDestroySemaphore> imageAvailable_;
  gpu::Handle<vkDestroyFence> fence_;
};

}  // namespace jz::app

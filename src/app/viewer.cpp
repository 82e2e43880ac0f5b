#include "app/viewer.h"

#define GLFW_INCLUDE_VULKAN
#include <GLFW/glfw3.h>
#include <imgui.h>
#include <backends/imgui_impl_glfw.h>
#include <backends/imgui_impl_vulkan.h>

#include <chrono>
#include <cmath>
#include <cstdlib>
#include <deque>
#include <fstream>
#include <iostream>
#include <map>
#include <sstream>
#include <string_view>
#include <thread>

#include <sys/resource.h>

#include "app/edit_session.h"
#include "app/imgui_layer.h"
#include "app/pattern_thumbnail.h"
#include "app/replay.h"
#include "app/screen_rect.h"
#include "app/view_camera.h"
#include "app/window_context.h"
#include "app/window_events.h"
#include "core/error.h"
#include "core/log.h"
#include "gpu/command_buffer.h"
#include "gpu/handle.h"
#include "gpu/swapchain.h"
#include "gpu/vk_check.h"
#include "io/atomic_file.h"
#include "io/mesh_io.h"
#include "io/png.h"
#include "io/scene_json.h"
#include "pattern/pattern_registry.h"
#include "render/anchor_resolver.h"
#include "render/gpu_mesh.h"
#include "render/host_look.h"
#include "render/live_gpu_mesh.h"
#include "render/look.h"
#include "render/mesh_renderer.h"
#include "render/reverse_projection.h"
#include "render/screen_target.h"
#include "render/stroke_resolver.h"
#include "scene/place_pattern.h"
#include "surface/triangle_geometry.h"

namespace jz::app {
namespace {

using Clock = std::chrono::steady_clock;

// Triangle IDs of the overlays, above any mesh face index.
constexpr std::uint32_t kPreviewIdBase = 0x40000000u;
constexpr std::uint32_t kFailedIdBase = 0x60000000u;
constexpr double kFrameCapSeconds = 1.0 / 60.0;  // Xvfb does not hold FIFO to 60 Hz
constexpr double kWheelGestureSeconds = 0.4;     // a wheel gesture ends after this pause
using scene::kCoverageWarning;                   // share of the model a region may cover

float srgbToLinear(float c) {
  return c <= 0.04045f ? c / 12.92f : std::pow((c + 0.055f) / 1.055f, 2.4f);
}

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

double seconds(Clock::time_point a, Clock::time_point b) {
  return std::chrono::duration<double>(b - a).count();
}

std::string glfwError;
void onGlfwError(int, const char* what) { glfwError = what ? what : ""; }

// GLFW for the process: glfwInit fails without a display, which is an environment problem
// the user can fix, so it gets a clear message.
struct GlfwRuntime {
  GlfwRuntime() {
    glfwSetErrorCallback(onGlfwError);
    if (!glfwInit()) {
      const char* d = std::getenv("DISPLAY");
      const char* w = std::getenv("WAYLAND_DISPLAY");
      std::string why = (!d || !*d) && (!w || !*w)
                            ? "no display (DISPLAY is not set): run it on a desktop, or headless as "
                              "`xvfb-run -a jianzhi view ...`"
                            : "the window system refused (" + glfwError + ")";
      throw Error(ErrorCode::GpuError, "cannot open the viewer window: " + why);
    }
    if (!glfwVulkanSupported()) {
      glfwTerminate();
      throw Error(ErrorCode::GpuError,
                  "cannot open the viewer window: GLFW found no Vulkan loader for windows");
    }
  }
  ~GlfwRuntime() { glfwTerminate(); }
};

struct InputFrame {
  Vec2 mouse{0};  // framebuffer pixels
  bool down[3] = {false, false, false};
  int mods = 0;
  double wheel = 0;
  std::vector<std::pair<int, int>> keys;  // GLFW key, Mod bits
};

int modsFromGlfw(int m) {
  return ((m & GLFW_MOD_SHIFT) ? kModShift : 0) | ((m & GLFW_MOD_CONTROL) ? kModCtrl : 0) |
         ((m & GLFW_MOD_ALT) ? kModAlt : 0);
}

int keyFromName(const std::string& name) {
  if (name.size() == 1 && name[0] >= 'a' && name[0] <= 'z') return GLFW_KEY_A + (name[0] - 'a');
  if (name.size() == 1 && name[0] >= '0' && name[0] <= '9') return GLFW_KEY_0 + (name[0] - '0');
  static const std::map<std::string, int> named = {
      {"delete", GLFW_KEY_DELETE}, {"backspace", GLFW_KEY_BACKSPACE}, {"home", GLFW_KEY_HOME},
      {"escape", GLFW_KEY_ESCAPE}, {"enter", GLFW_KEY_ENTER},         {"f1", GLFW_KEY_F1}};
  const auto it = named.find(name);
  if (it == named.end())
    throw Error(ErrorCode::ParseError, "replay: unknown key '" + name +
                                           "' (known: a-z, 0-9, delete, backspace, home, escape, enter, f1)");
  return it->second;
}

struct Pick {
  Vec3 point{0};               // on the live mesh
  scene::SurfaceAnchor live;   // face of the live mesh
  scene::SurfaceAnchor base;   // face of the base mesh (what the document stores)
};

struct WidgetRect {
  Vec2 min{0};
  double frameWidth = 0, height = 0;
  double lo = 0, hi = 1;
  bool logarithmic = false;
};

enum class DragKind { Pending, Orbit, Pan, Move, Scale, Rotate };

struct DragState {
  bool active = false;
  int button = 0;
  int mods = 0;
  Vec2 start{0}, last{0};
  DragKind kind = DragKind::Pending;
  std::optional<Pick> hit;
  std::optional<std::size_t> placement;
  bool partner = false;  // the mirror partner of the placement was grabbed
  scene::Placement startValue;
  // A drawn region moved: where its anchor and its points were on the frame when the drag
  // began (frame pixels); each drag frame picks them again at these plus the cursor's offset.
  std::vector<Vec2> strokeStart;
};

struct FrameTime {
  double ms = 0;         // the whole frame: input, edits, preview, UI, draw, present
  double gpuMs = 0;      // submit to fence: the mesh pass, overlays, UI
  double presentMs = 0;  // vkQueuePresentKHR (under Xvfb: the copy to the X server)
  double inputMs = 0;    // input handling with its edits (picking, preview, cut on release)
  double windowMs = 0;   // of which: reading the window system's input (GLFW, ImGui's backend)
  double uploadMs = 0;   // mesh and overlay uploads
  double uiMs = 0;       // building the panels (ImGui::NewFrame .. Render, without input)
  double acquireMs = 0;  // vkAcquireNextImageKHR
  double recordMs = 0;   // recording the command buffer
  double lookMs = 0;     // of which: the look's host parts drawn on the cached frame (host_look.h)
  double intervalMs = 0; // start of this frame to the start of the next (what fps is)
  double cpuMs = 0;      // CPU time of the process (all its threads) over that interval
  bool uiRedrawn = true; // the UI was drawn whole (not only inside the preview's rectangle)
  bool gesture = false;
};

class Viewer {
 public:
  Viewer(const ViewerOptions& options, GLFWwindow* window, gpu::Context& ctx, scene::Scene doc,
         std::filesystem::path scenePath, surface::Mesh base);
  ~Viewer();
  void run();

 private:
  // input
  InputFrame liveInput();
  InputFrame replayInput();
  void handleViewport(const InputFrame& in);
  void handleKeys(const InputFrame& in);
  void onPress(int button, const InputFrame& in);
  void onDrag(const InputFrame& in);
  void onRelease(const InputFrame& in);
  void onWheel(const InputFrame& in);
  std::optional<Pick> pick(const Vec2& px);
  std::optional<Pick> pickOnFrame(const Vec2& framePx);  // a pixel of the frame on screen
  void startStrokeDrag();
  void moveStroke(const InputFrame& in);
  [[nodiscard]] std::optional<scene::Placement> strokePlacement();
  void updateDraft();
  [[nodiscard]] Vec2 toFrame(const Vec2& px) const;
  std::optional<std::size_t> placementAt(const Vec2& px, bool* partner = nullptr);
  void endWheelGesture();
  void finishGestures();
  void idle(double seconds);
  // edits
  void placeAt(const Pick& hit);
  void removeSelected();
  void setMirror(std::size_t i, const std::optional<scene::MirrorSpec>& m);
  void setSceneCameraFromView();
  bool save(const std::filesystem::path& path);
  void exportMesh(const std::filesystem::path& path);
  void open(const std::filesystem::path& path);
  // ui
  void buildUi();
  void patternMenu();
  void editor();
  void placementList();
  void statusBar();
  void popups();
  void recordWidget(const std::string& label, double lo, double hi, bool logarithmic);
  bool paramSlider(const pattern::ParamSpec& spec, double& value, bool* activated, bool* deactivated);
  void choosePattern(const std::string& id);
  [[nodiscard]] double defaultScale(const std::string& id);
  /// The base mesh's bounding-box diagonal (kept: bounds() visits every vertex).
  [[nodiscard]] double modelDiagonal() {
    if (diagonalOf_ != &session_->base()) {
      diagonal_ = session_->base().bounds().diagonal();
      diagonalOf_ = &session_->base();
    }
    return diagonal_;
  }
  double diagonal_ = 1;
  const surface::Mesh* diagonalOf_ = nullptr;
  std::size_t shownFaces_ = 0;
  std::uint64_t shownFacesRevision_ = ~0ull;
  double shownFrameMs_ = 0;
  Clock::time_point shownFrameMsAt_;
  std::size_t shownFrameMsFrame_ = 0, frameCount_ = 0;
  // gpu
  void syncMeshes();
  void drawFrame(bool capture);
  void recreateSwapchain();
  std::optional<scene::SurfaceAnchor> resolvePixel(const surface::Mesh& base, const Camera& camera,
                                                   const scene::PixelAnchor& px);

  ViewerOptions options_;
  GLFWwindow* window_;
  gpu::Context& ctx_;
  std::filesystem::path scenePath_;  // where Save writes (empty: ask)
  std::filesystem::path meshFile_;   // the base mesh on disk: never written
  std::unique_ptr<EditSession> session_;
  std::unique_ptr<ViewCamera> view_;
  std::vector<PatternThumbnail> thumbnails_;
  scene::Placement template_;  // what a click places
  std::optional<std::size_t> selected_;

  std::unique_ptr<gpu::Swapchain> swapchain_;
  std::unique_ptr<render::MeshPass> pass_;       // the model onto the screen, from a clear
  std::unique_ptr<render::MeshPass> cachePass_;  // the model into the cached frame
  std::unique_ptr<render::MeshPass> loadPass_;   // overlays over the restored cached frame
  std::unique_ptr<render::MeshPass> reducedLoadPass_;  // the same into the reduced frame
  bool cachedReduced_ = false;
  bool cacheValid_ = false;
  std::uint64_t cachedRevision_ = ~0ull;
  Camera cachedCamera_;
  std::unique_ptr<render::ScreenTarget> screen_;
  // The look's background image and silhouette outline, drawn on the cached frame as
  // `jianzhi render` draws them (drawFrame); the image loaded once per path.
  std::unique_ptr<render::HostLook> hostLook_;
  render::Frame lookFrame_;
  std::shared_ptr<const render::BackgroundImage> lookImage_;
  std::filesystem::path lookImagePath_;
  Look cachedLook_;
  const render::BackgroundImage* cachedLookImage_ = nullptr;
  double lastLookMs_ = 0;
  std::shared_ptr<const render::BackgroundImage> lookBackground();
  std::unique_ptr<ImGuiLayer> imgui_;
  std::unique_ptr<render::MeshRenderer> offscreen_;  // pixel anchors of loaded scenes
  std::unique_ptr<render::LiveGpuMesh> liveGpu_;  // primitive i = live face i, patched per edit
  render::GpuMesh previewMesh_, failedMesh_;
  double lastUploadMs_ = 0;
  double liveCrease_ = -1;
  std::uint64_t uploadedRevision_ = ~0ull, uploadedOverlay_ = ~0ull, uploadedFailed_ = ~0ull;
  std::uint64_t cachedFailed_ = ~0ull;
  // the composite (cached frame + UI) and the preview's rectangle on screen (drawFrame)
  bool compositeValid_ = false;
  std::uint64_t compositeHash_ = 0;
  PixelRect dirty_;
  std::uint64_t dirtyOverlay_ = ~0ull;
  Camera dirtyCamera_;
  bool lastUiRedrawn_ = true;
  // The frame's command buffer, semaphore and fence: destroyed with the members (after the
  // device is idle, ~Viewer), before the swapchain and passes above; the context (its device
  // and command pool) outlives the viewer.
  gpu::CommandBuffer cmd_;
  gpu::Handle<vkDestroySemaphore> imageAvailable_;
  gpu::Handle<vkDestroyFence> fence_;
  gpu::Buffer screenshotBuffer_;
  bool needRecreate_ = false;

  render::Frame pickFrame_;
  bool pickFrameStale_ = true;
  Camera drawnCamera_;
  std::uint64_t drawnRevision_ = ~0ull;

  // a region being drawn (paper §4.2): points of a central line (strip), or of a closed
  // boundary and then its seed (boundary); surface points of the base mesh
  struct Stroke {
    enum class Kind { None, Strip, Boundary, Seed } kind = Kind::None;
    std::vector<scene::SurfaceAnchor> points;
    std::vector<Vec3> world;  // the same points, for drawing them
  } stroke_;
  void startStroke();
  void strokeClick(const Pick& hit);
  void finishStroke();
  void drawStroke();

  // input state
  bool prevDown_[3] = {false, false, false};
  Vec2 prevMouse_{0};
  DragState drag_;
  bool wheelGesture_ = false;
  int wheelMods_ = 0;
  Clock::time_point wheelDeadline_;
  WindowEvents events_;  // what GLFW's callbacks said (no window-system queries per frame)

  // replay
  std::deque<ReplayStep> replay_;
  bool replaying_ = false;
  InputFrame virtual_;
  int waitFrames_ = 0;
  std::map<std::string, WidgetRect> widgets_;
  std::filesystem::path screenshotNow_;  // a replay's screenshot of this frame

  // ui state
  bool quit_ = false;
  bool closePrompt_ = false;
  std::string pathPopup_;  // "open", "save", "export" when asked
  char pathBuffer_[1024] = {0};
  std::vector<FrameTime> frameTimes_;
  double lastFrameMs_ = 0;
  double lastGpuMs_ = 0, lastPresentMs_ = 0;  // of the last drawFrame: submit..fence, present
  double lastAcquireMs_ = 0, lastRecordMs_ = 0;  // of the last drawFrame
  double idleWall_ = 0, idleCpu_ = 0;  // replayed idle time and the CPU it cost
  Clock::time_point lastFrame_ = Clock::now();
  Clock::time_point lastStart_ = Clock::now();  // of the last frame (intervals)
  double lastStartCpu_ = 0;
};

// ---------------------------------------------------------------------------------------------

Viewer::Viewer(const ViewerOptions& options, GLFWwindow* window, gpu::Context& ctx,
               scene::Scene doc, std::filesystem::path scenePath, surface::Mesh base)
    : options_(options), window_(window), ctx_(ctx), scenePath_(std::move(scenePath)) {
  meshFile_ = std::filesystem::absolute(scenePath_.empty() ? doc.meshPath
                                                          : io::resolveMeshPath(scenePath_, doc));
  // Our callbacks first: ImGui's GLFW backend chains to them.
  installWindowEvents(window_, events_);
  const int fw = events_.framebufferWidth, fh = events_.framebufferHeight;
  swapchain_ = std::make_unique<gpu::Swapchain>(ctx_, VkExtent2D{std::uint32_t(fw), std::uint32_t(fh)});
  pass_ = std::make_unique<render::MeshPass>(ctx_, render::screenPassFormats(swapchain_->format()));
  cachePass_ = std::make_unique<render::MeshPass>(ctx_, render::cachePassFormats(swapchain_->format()));
  loadPass_ = std::make_unique<render::MeshPass>(ctx_, render::screenPassFormats(swapchain_->format(), true));
  reducedLoadPass_ = std::make_unique<render::MeshPass>(ctx_, render::reducedLoadPassFormats(swapchain_->format()));
  screen_ = std::make_unique<render::ScreenTarget>(ctx_, *pass_, *swapchain_, cachePass_.get(), options_.movingScale);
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

  thumbnails_ = makePatternThumbnails();
  auto resolver = [this](const surface::Mesh& m, const Camera& c, const scene::PixelAnchor& px) {
    return resolvePixel(m, c, px);
  };
  offscreen_ = std::make_unique<render::MeshRenderer>(ctx_);
  offscreen_->upload(base.toSoup());
  auto strokes = [this](const surface::Mesh& m, scene::Scene& sc) { render::resolveStrokes(offscreen_.get(), m, sc); };
  session_ = std::make_unique<EditSession>(std::move(doc), std::move(base), resolver, strokes);
  session_->setAsyncPreview(true);
  view_ = std::make_unique<ViewCamera>(session_->doc().camera, session_->base().bounds());
  view_->resize(int(swapchain_->extent().width), int(swapchain_->extent().height));
  choosePattern(pattern::allPatterns().front().id);

  if (!options_.replay.empty()) {
    const auto steps = readReplay(options_.replay);
    replay_.assign(steps.begin(), steps.end());
    replaying_ = true;
  }
  virtual_.mouse = Vec2(fw / 2.0, fh / 2.0);
}

Viewer::~Viewer() {
  vkDeviceWaitIdle(ctx_.device());
  imgui_.reset();
  glfwSetWindowUserPointer(window_, nullptr);
}

std::optional<scene::SurfaceAnchor> Viewer::resolvePixel(const surface::Mesh& base,
                                                         const Camera& camera,
                                                         const scene::PixelAnchor& px) {
  // The headless path of `jianzhi apply`: the base mesh rendered offscreen at the document's
  // camera, depth and triangle ID read back under the pixel (render/anchor_resolver.h).
  scene::Scene one;
  one.camera = camera;
  scene::Placement p;
  p.anchor.pixel = px;
  one.placements.push_back(p);
  try {
    return render::resolveAnchors(*offscreen_, base, one).front();
  } catch (const Error& e) {
    if (e.code() != ErrorCode::PixelOnBackground) throw;
    return std::nullopt;
  }
}

// ---------------------------------------------------------------------------------------------
// The loop

double cpuSeconds() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return double(u.ru_utime.tv_sec + u.ru_stime.tv_sec) + 1e-6 * double(u.ru_utime.tv_usec + u.ru_stime.tv_usec);
}

void Viewer::run() {
  while (!quit_) {
    const bool busy = drag_.active || wheelGesture_ || session_->gestureIndex().has_value();
    if (replaying_) {
      glfwPollEvents();
    } else if (events_.wake <= 0 && !busy && !closePrompt_ && pathPopup_.empty()) {
      glfwWaitEvents();  // idle: no frame until something happens
    } else if (busy) {
      glfwPollEvents();
    } else {
      glfwWaitEventsTimeout(kFrameCapSeconds);
    }
    if (glfwWindowShouldClose(window_)) {
      glfwSetWindowShouldClose(window_, GLFW_FALSE);
      finishGestures();
      if (session_->dirty() && !(replaying_ && options_.exitAfterReplay)) {
        closePrompt_ = true;
        events_.wake = 3;
      } else {
        break;
      }
    }
    if (!replaying_ && wheelGesture_ && Clock::now() > wheelDeadline_) endWheelGesture();
    if (replaying_ && waitFrames_ == 0 && !replay_.empty() && replay_.front().kind == ReplayStep::Kind::Idle) {
      idle(replay_.front().seconds);
      replay_.pop_front();
    }

    const auto t0 = Clock::now();
    InputFrame in = replaying_ ? replayInput() : liveInput();
    ImGui_ImplVulkan_NewFrame();
    beginImGuiFrame(window_, events_);
    ImGuiIO& io = ImGui::GetIO();
    if (replaying_) {
      // Scripted input replaces the (absent) real input for ImGui as well.
      io.MousePos = ImVec2(float(in.mouse.x / events_.scaleX()), float(in.mouse.y / events_.scaleY()));
      for (int b = 0; b < 3; ++b) io.MouseDown[b] = in.down[b];
      io.MouseWheel = float(in.wheel);
      io.KeyCtrl = (in.mods & kModCtrl) != 0;
      io.KeyShift = (in.mods & kModShift) != 0;
      io.KeyAlt = (in.mods & kModAlt) != 0;
    }
    ImGui::NewFrame();
    const auto tWin = Clock::now();
    handleViewport(in);
    handleKeys(in);
    const auto tIn = Clock::now();
    buildUi();
    ImGui::Render();
    const auto tUi = Clock::now();
    session_->pollPreview();  // the newest preview the worker finished
    syncMeshes();
    const auto tUp = Clock::now();
    drawFrame(!screenshotNow_.empty());
    screenshotNow_.clear();
    events_.wake = std::max(0, events_.wake - 1);

    const auto t1 = Clock::now();
    lastFrameMs_ = seconds(t0, t1) * 1e3;
    const double cpuNow = cpuSeconds();
    if (!frameTimes_.empty() && frameTimes_.back().intervalMs == 0) {
      frameTimes_.back().intervalMs = seconds(lastStart_, t0) * 1e3;
      frameTimes_.back().cpuMs = (cpuNow - lastStartCpu_) * 1e3;
    }
    lastStart_ = t0;
    lastStartCpu_ = cpuNow;
    FrameTime ft;
    ft.ms = lastFrameMs_;
    ft.gpuMs = lastGpuMs_;
    ft.presentMs = lastPresentMs_;
    ft.inputMs = seconds(t0, tIn) * 1e3;
    ft.windowMs = seconds(t0, tWin) * 1e3;
    ft.uploadMs = seconds(tUi, tUp) * 1e3;
    ft.uiMs = seconds(tIn, tUi) * 1e3;
    ft.acquireMs = lastAcquireMs_;
    ft.recordMs = lastRecordMs_;
    ft.lookMs = lastLookMs_;
    ft.gesture = busy;
    ft.uiRedrawn = lastUiRedrawn_;
    ++frameCount_;
    if (!options_.frameTimes.empty()) frameTimes_.push_back(ft);  // kept only when asked for
    if (!replaying_) {
      // Frames are capped while something moves (FIFO is not a cap under Xvfb).
      const double left = kFrameCapSeconds - seconds(lastFrame_, t1);
      if (left > 0) std::this_thread::sleep_for(std::chrono::duration<double>(left));
    }
    lastFrame_ = Clock::now();

    if (replaying_ && replay_.empty() && waitFrames_ == 0 && !drag_.active) {
      finishGestures();
      replaying_ = false;
      if (options_.exitAfterReplay) break;
    }
  }
  finishGestures();
  // Outputs of a scripted run: a last frame with everything settled, then the files.
  if (!options_.screenshot.empty()) {
    ImGui_ImplVulkan_NewFrame();
    beginImGuiFrame(window_, events_);
    ImGui::NewFrame();
    buildUi();
    ImGui::Render();
    syncMeshes();
    drawFrame(true);
  }
  if (!options_.save.empty() && !save(options_.save))
    throw Error(ErrorCode::IoError, session_->message());
  if (!options_.exportMesh.empty()) {
    exportMesh(options_.exportMesh);
    if (session_->message().rfind("exported", 0) != 0) throw Error(ErrorCode::IoError, session_->message());
  }
  if (!options_.frameTimes.empty()) {
    std::string text = "{\"frames\": [";
    for (std::size_t i = 0; i < frameTimes_.size(); ++i)
      text += (i ? ", " : "") + std::string("{\"ms\": ") + std::to_string(frameTimes_[i].ms) +
              ", \"gpu_ms\": " + std::to_string(frameTimes_[i].gpuMs) +
              ", \"present_ms\": " + std::to_string(frameTimes_[i].presentMs) +
              ", \"input_ms\": " + std::to_string(frameTimes_[i].inputMs) +
              ", \"upload_ms\": " + std::to_string(frameTimes_[i].uploadMs) +
              ", \"window_ms\": " + std::to_string(frameTimes_[i].windowMs) +
              ", \"ui_ms\": " + std::to_string(frameTimes_[i].uiMs) +
              ", \"acquire_ms\": " + std::to_string(frameTimes_[i].acquireMs) +
              ", \"record_ms\": " + std::to_string(frameTimes_[i].recordMs) +
              ", \"look_ms\": " + std::to_string(frameTimes_[i].lookMs) +
              ", \"interval_ms\": " + std::to_string(frameTimes_[i].intervalMs) +
              ", \"cpu_ms\": " + std::to_string(frameTimes_[i].cpuMs) +
              ", \"ui_redrawn\": " + (frameTimes_[i].uiRedrawn ? "1" : "0") +
              ", \"gesture\": " + (frameTimes_[i].gesture ? "true" : "false") + "}";
 text += "], \"previews\": " + std::to_string(session_->previewsShown()) +
            ", \"idle\": {\"wall_s\": " + std::to_string(idleWall_) + ", \"cpu_s\": " +
            std::to_string(idleCpu_) + "}}\n";
    io::writeTextAtomically(options_.frameTimes, text);
  }
}


void Viewer::idle(double secondsToWait) {
  // The live idle path: wait for events, draw nothing (a frame only when woken by input).
  const auto t0 = Clock::now();
  const double c0 = cpuSeconds();
  for (double left = secondsToWait; left > 0; left = secondsToWait - seconds(t0, Clock::now()))
    glfwWaitEventsTimeout(left);
  idleWall_ += seconds(t0, Clock::now());
  idleCpu_ += cpuSeconds() - c0;
}

InputFrame Viewer::liveInput() {
  InputFrame in;
  // HiDPI: cursor positions are in screen coordinates, pixels are framebuffer pixels.
  in.mouse = Vec2(events_.cursorX * events_.scaleX(), events_.cursorY * events_.scaleY());
  in.down[0] = glfwGetMouseButton(window_, GLFW_MOUSE_BUTTON_LEFT) == GLFW_PRESS;
  in.down[1] = glfwGetMouseButton(window_, GLFW_MOUSE_BUTTON_RIGHT) == GLFW_PRESS;
  in.down[2] = glfwGetMouseButton(window_, GLFW_MOUSE_BUTTON_MIDDLE) == GLFW_PRESS;
  // A click shorter than a frame: held this frame, released the next.
  for (int b = 0; b < 3; ++b) in.down[b] = in.down[b] || events_.justPressed[b];
  auto key = [&](int k) { return glfwGetKey(window_, k) == GLFW_PRESS; };
  in.mods = ((key(GLFW_KEY_LEFT_SHIFT) || key(GLFW_KEY_RIGHT_SHIFT)) ? kModShift : 0) |
            ((key(GLFW_KEY_LEFT_CONTROL) || key(GLFW_KEY_RIGHT_CONTROL)) ? kModCtrl : 0) |
            ((key(GLFW_KEY_LEFT_ALT) || key(GLFW_KEY_RIGHT_ALT)) ? kModAlt : 0);
  in.wheel = events_.wheel;
  events_.wheel = 0;
  for (const auto& [key, mods] : events_.keys) in.keys.push_back({key, modsFromGlfw(mods)});
  events_.keys.clear();
  return in;
}

InputFrame Viewer::replayInput() {
  InputFrame in = virtual_;
  in.wheel = 0;
  in.keys.clear();
  if (waitFrames_ > 0) {
    --waitFrames_;
    return in;
  }
  using K = ReplayStep::Kind;
  while (!replay_.empty()) {
    ReplayStep s = replay_.front();
    // A wheel gesture ends when the script does something else.
    if (wheelGesture_ && !(s.kind == K::Wheel && s.mods == wheelMods_)) endWheelGesture();
    replay_.pop_front();
    if (s.kind == K::Slider || s.kind == K::Button) {
      const auto it = widgets_.find(s.name);
      if (it == widgets_.end())
        throw Error(ErrorCode::InvalidArgument, "replay: no widget labelled '" + s.name +
                                                    "' is on screen now");
      const WidgetRect& r = it->second;
      Vec2 at = r.min + Vec2(r.frameWidth / 2, r.height / 2);
      if (s.kind == K::Slider) {
        // Where ImGui's slider puts value v (imgui_widgets.cpp, SliderBehaviorT): the grab
        // travels between padding + grab/2 from either end of the frame.
        const double grab = ImGui::GetStyle().GrabMinSize, pad = 2;
        double t = r.logarithmic ? std::log(s.value / r.lo) / std::log(r.hi / r.lo)
                                 : (s.value - r.lo) / (r.hi - r.lo);
        t = std::clamp(t, 0.0, 1.0);
        at.x = r.min.x + pad + grab / 2 + t * (r.frameWidth - 2 * pad - grab);
      }
      at *= Vec2(events_.scaleX(), events_.scaleY());
      ReplayStep m;
      m.kind = K::Move;
      m.pos = at;
      ReplayStep d = m, u = m;
      d.kind = K::Down;
      u.kind = K::Up;
      replay_.push_front(u);
      replay_.push_front(d);
      replay_.push_front(m);
      continue;
    }
    in.mods = s.mods;
    switch (s.kind) {
      case K::Move: in.mouse = s.pos; break;
      case K::Down: in.down[s.button] = true; break;
      case K::Up: in.down[s.button] = false; break;
      case K::Wheel:
        in.mouse = s.pos;
        in.wheel = s.wheel;
        break;
      case K::Key: in.keys.push_back({keyFromName(s.name), s.mods}); break;
      case K::Wait: waitFrames_ = s.frames - 1; break;
      case K::Screenshot: screenshotNow_ = s.name; break;
      // The window manager (or Xvfb) answers with the framebuffer-size callback; the next
      // frames then remake the swapchain and everything sized by it (recreateSwapchain).
      case K::Resize: glfwSetWindowSize(window_, s.width, s.height); break;
      default: break;
    }
    break;
  }
  virtual_ = in;
  virtual_.wheel = 0;
  virtual_.keys.clear();
  return in;
}

// ---------------------------------------------------------------------------------------------
// Viewport input

Vec2 Viewer::toFrame(const Vec2& px) const {
  // Window pixels to pixels of the frame on screen (smaller while something moves).
  const VkExtent2D e = swapchain_->extent();
  return {px.x * double(drawnCamera_.width) / double(std::max(1u, e.width)),
          px.y * double(drawnCamera_.height) / double(std::max(1u, e.height))};
}

std::optional<Pick> Viewer::pick(const Vec2& px) { return pickOnFrame(toFrame(px)); }

std::optional<Pick> Viewer::pickOnFrame(const Vec2& at) {
  if (pickFrameStale_) {
    screen_->read(pickFrame_);
    pickFrameStale_ = false;
  }
  if (drawnCamera_.width != pickFrame_.width || drawnCamera_.height != pickFrame_.height)
    return std::nullopt;
  const auto hit = render::pickPixel(pickFrame_, drawnCamera_, int(std::floor(at.x)), int(std::floor(at.y)));
  if (!hit) return std::nullopt;
  const surface::Mesh& live = session_->live();
  Pick p;
  if (hit->triangle < kPreviewIdBase && drawnRevision_ == session_->liveRevision() &&
      hit->triangle < live.faceCount() && !live.isDeleted(surface::FaceId(hit->triangle))) {
    // The triangle-ID readback names the face (slot i is live face i); the depth gives the
    // point on it.
    const surface::FaceId f = surface::FaceId(hit->triangle);
    const auto q = live.facePositions(f);
    Vec3 bary;
    p.point = surface::closestPointOnTriangle(hit->world, q[0], q[1], q[2], &bary);
    p.live = {f, bary};
  } else {
    // An overlay, or a mesh that changed since the frame was drawn: find the face by point.
    const auto la = session_->liveLocator().locate(hit->world);
    if (!la) return std::nullopt;
    p.live = *la;
    p.point = anchorPoint(live, *la);
  }
  const auto b = session_->baseLocator().locate(p.point);
  if (!b) return std::nullopt;
  p.base = *b;
  return p;
}

std::optional<std::size_t> Viewer::placementAt(const Vec2& px, bool* partner) {
  // In screen space, on the frame on screen: the cursor within a placement's projected
  // radius, its anchor not hidden behind other paper (a click on a hole of the pattern still
  // selects it, though the depth buffer there shows what lies behind).
  if (pickFrameStale_) {
    screen_->read(pickFrame_);
    pickFrameStale_ = false;
  }
  const Camera& cam = drawnCamera_;
  if (cam.width != pickFrame_.width || cam.height != pickFrame_.height) return std::nullopt;
  const Vec3 f = cam.forward();
  const Vec3 right = glm::normalize(glm::cross(f, cam.up));
  std::optional<std::size_t> best;
  double bestRatio = 1.05;  // within the pattern's radius, with a little slack
  const auto& doc = session_->doc();
  if (partner) *partner = false;
  // Each entry, and the partner of a mirrored one (a click on either selects the entry).
  for (std::size_t j = 0; j < 2 * doc.placements.size(); ++j) {
    const std::size_t i = j / 2;
    const bool isPartner = j % 2 == 1;
    const scene::SurfaceAnchor a = isPartner ? session_->states()[i].partnerAnchor.value_or(scene::SurfaceAnchor{-1, Vec3(0)})
                                             : session_->anchorOf(i);
    if (a.face < 0) continue;
    double r = session_->states()[i].report.patternRadius;
    if (!(r > 0))
      for (const auto& t : thumbnails_)
        if (t.id == doc.placements[i].pattern) r = doc.placements[i].scale * t.unitRadius;
    const Vec3 A = anchorPoint(session_->base(), a);
    const Vec3 q = cam.project(A);
    if (!(q.z > 0 && q.z < 1)) continue;
    const int col = int(std::floor(q.x + 0.5)), row = int(std::floor(q.y + 0.5));
    if (pickFrame_.contains(col, row)) {
      const double seen = pickFrame_.depth[pickFrame_.index(col, row)];
      const Vec3 back = cam.project(A - 0.05 * r * f);  // a little towards the eye: depth slack
      if (seen < back.z) continue;  // paper in front of the anchor: it is on the far side
    }
    const double rp = glm::length(Vec2(cam.project(A + r * right)) - Vec2(q));
    if (!(rp > 0)) continue;
    double ratio = glm::length(toFrame(px) - Vec2(q)) / rp;
    const scene::Placement& pl = doc.placements[i];
    if (!isPartner && pl.region.mode == "strip" && pl.region.curve.size() >= 2) {
      // A strip is grabbed anywhere along its drawn line, within half its width on screen.
      const double half = std::max(6.0, glm::length(Vec2(cam.project(A + 0.5 * pl.region.width * right)) - Vec2(q)));
      std::optional<Vec2> prev;
      for (const scene::Anchor& c : pl.region.curve) {
        if (!c.surface) break;
        const Vec3 cq = cam.project(anchorPoint(session_->base(), *c.surface));
        const Vec2 cur(cq.x, cq.y);
        if (prev) {
          const Vec2 e = cur - *prev, f = toFrame(px) - Vec2(0.5) - *prev;
          const double t = std::clamp(glm::dot(f, e) / std::max(1e-9, glm::dot(e, e)), 0.0, 1.0);
          ratio = std::min(ratio, glm::length(f - t * e) / half);
        }
        prev = cur;
      }
    }
    if (ratio < bestRatio) {
      bestRatio = ratio, best = i;
      if (partner) *partner = isPartner;
    }
  }
  return best;
}

void Viewer::handleViewport(const InputFrame& in) {
  const ImGuiIO& io = ImGui::GetIO();
  const bool overUi = io.WantCaptureMouse && !drag_.active;
  for (int b = 0; b < 3; ++b) {
    const bool pressed = in.down[b] && !prevDown_[b];
    if (pressed && !overUi && !drag_.active) onPress(b, in);
  }
  if (drag_.active && in.mouse != prevMouse_) onDrag(in);
  if (drag_.active && !in.down[drag_.button]) onRelease(in);
  if (in.wheel != 0 && !io.WantCaptureMouse) onWheel(in);
  for (int b = 0; b < 3; ++b) prevDown_[b] = in.down[b];
  prevMouse_ = in.mouse;
}

void Viewer::onPress(int button, const InputFrame& in) {
  if (wheelGesture_) endWheelGesture();
  drag_ = {};
  drag_.active = true;
  drag_.button = button;
  drag_.mods = in.mods;
  drag_.start = drag_.last = in.mouse;
  if (button == 0) {
    drag_.hit = pick(in.mouse);
    drag_.placement = placementAt(in.mouse, &drag_.partner);
    if (drag_.placement) drag_.startValue = session_->doc().placements[*drag_.placement];
    drag_.kind = DragKind::Pending;
  } else if (button == 2) {
    drag_.kind = (in.mods & kModShift) ? DragKind::Pan : DragKind::Orbit;
  } else {
    drag_.kind = DragKind::Pan;
  }
}

void Viewer::onDrag(const InputFrame& in) {
  const Vec2 delta = in.mouse - drag_.last;
  if (drag_.kind == DragKind::Pending) {
    if (glm::length(in.mouse - drag_.start) < 3) return;  // still a click
    if (drag_.placement) {
      drag_.kind = (drag_.mods & kModCtrl) ? DragKind::Scale
                   : (drag_.mods & kModShift) ? DragKind::Rotate : DragKind::Move;
      selected_ = drag_.placement;
      if (drag_.kind == DragKind::Move && drag_.startValue.region.mode != "circle" && !drag_.partner)
        startStrokeDrag();
      session_->beginGesture(*drag_.placement);
    } else {
      drag_.kind = (drag_.mods & kModShift) ? DragKind::Pan : DragKind::Orbit;
    }
  }
  const Vec2 total = in.mouse - drag_.start;
  switch (drag_.kind) {
    case DragKind::Orbit: view_->orbit(delta.x, delta.y); break;
    case DragKind::Pan: view_->pan(delta.x, delta.y); break;
    case DragKind::Move: {
      if (!drag_.strokeStart.empty()) {
        moveStroke(in);
        break;
      }
      const auto hit = pick(in.mouse);
      if (!hit) {
        session_->setMessage("moving: the cursor is off the model");
        break;
      }
      scene::Placement p = session_->doc().placements[*drag_.placement];
      p.anchor = {};
      const auto& plane = session_->states()[*drag_.placement].plane;
      if (drag_.partner && plane) {
        // The partner follows the cursor: the entry goes to the reflection of the point.
        const Vec3 q = plane->reflect(hit->point);
        auto a = session_->baseLocator().locate(q);
        if (!a) a = scene::closestSurfacePoint(session_->base(), q);
        p.anchor.surface = *a;
        session_->updateGesture(p);
      } else {
        p.anchor.surface = hit->base;
        session_->updateGesture(p, hit->live);
      }
      break;
    }
    case DragKind::Scale: {
      scene::Placement p = drag_.startValue;
      p.scale = drag_.startValue.scale * std::exp(total.x / 150.0);
      p.anchor = session_->doc().placements[*drag_.placement].anchor;
      session_->updateGesture(p);
      break;
    }
    case DragKind::Rotate: {
      scene::Placement p = drag_.startValue;
      double r = drag_.startValue.rotationDeg - 0.5 * total.x;
      r = std::remainder(r, 360.0);
      p.rotationDeg = r;
      p.anchor = session_->doc().placements[*drag_.placement].anchor;
      session_->updateGesture(p);
      break;
    }
    case DragKind::Pending: break;
  }
  drag_.last = in.mouse;
}

void Viewer::startStrokeDrag() {
  // The anchor and the points of the drawn line (or boundary) where the frame shows them now.
  const scene::Placement& p = drag_.startValue;
  const surface::Mesh& base = session_->base();
  auto screenOf = [&](const scene::Anchor& a) -> std::optional<Vec2> {
    std::optional<scene::SurfaceAnchor> s = a.surface;
    if (!s && a.pixel) s = resolvePixel(base, session_->doc().camera, *a.pixel);
    if (!s) return std::nullopt;
    const Vec3 q = drawnCamera_.project(anchorPoint(base, *s));
    return Vec2(q.x + 0.5, q.y + 0.5);
  };
  std::vector<Vec2> at;
  const auto anchor = screenOf(scene::Anchor{std::nullopt, session_->anchorOf(*drag_.placement)});
  if (!anchor) return;
  at.push_back(*anchor);
  for (const scene::Anchor& a : p.region.mode == "strip" ? p.region.curve : p.region.boundary) {
    const auto q = screenOf(a);
    if (!q) return;  // moved as a plain anchor then
    at.push_back(*q);
  }
  drag_.strokeStart = std::move(at);
}

void Viewer::moveStroke(const InputFrame& in) {
  // The line moves with the cursor as seen on screen: each point is picked again at its
  // place when the drag began plus the cursor's offset, on the frame without the placement
  // (until that frame is drawn, the one on screen still shows its holes: wait for it).
  if (drawnRevision_ != session_->liveRevision()) return;
  const Vec2 d = toFrame(in.mouse) - toFrame(drag_.start);
  std::vector<scene::SurfaceAnchor> moved;
  for (const Vec2& q : drag_.strokeStart) {
    const auto hit = pickOnFrame(q + d);
    if (!hit) {
      session_->setMessage("moving: the drawn " + std::string(drag_.startValue.region.mode == "strip" ? "line" : "boundary") +
                           " would leave the model there");
      return;
    }
    moved.push_back(hit->base);
  }
  scene::Placement p = session_->doc().placements[*drag_.placement];
  p.anchor = {std::nullopt, moved[0]};
  auto& points = p.region.mode == "strip" ? p.region.curve : p.region.boundary;
  for (std::size_t k = 0; k < points.size() && k + 1 < moved.size(); ++k) points[k] = {std::nullopt, moved[k + 1]};
  session_->updateGesture(p);
}

void Viewer::onRelease(const InputFrame&) {
  const DragState d = drag_;
  drag_ = {};
  if (d.kind == DragKind::Pending && d.button == 0 && stroke_.kind != Stroke::Kind::None) {
    if (d.hit)
      strokeClick(*d.hit);
    else
      session_->setMessage("drawing: that point is off the model (Esc cancels)");
  } else if (d.kind == DragKind::Pending && d.button == 0) {
    if (d.placement) {
      selected_ = d.placement;
      session_->setMessage("selected placement " + std::to_string(*d.placement) + " (" +
                           session_->doc().placements[*d.placement].pattern + ")");
    } else if (d.hit) {
      placeAt(*d.hit);
    } else {
      std::ostringstream os;
      os << "nothing under the cursor at (" << std::lround(d.start.x) << ", " << std::lround(d.start.y)
         << "): click on the model to place '" << template_.pattern << "'";
      session_->setMessage(os.str());
    }
  } else if (d.kind == DragKind::Move || d.kind == DragKind::Scale || d.kind == DragKind::Rotate) {
    session_->endGesture();
  }
}

void Viewer::onWheel(const InputFrame& in) {
  if ((in.mods & (kModCtrl | kModShift)) && selected_ && *selected_ < session_->doc().placements.size()) {
    if (!wheelGesture_) {
      session_->beginGesture(*selected_);
      wheelGesture_ = true;
      wheelMods_ = in.mods;
    }
    scene::Placement p = session_->doc().placements[*selected_];
    if (in.mods & kModCtrl)
      p.scale *= std::pow(1.1, in.wheel);
    else
      p.rotationDeg = std::remainder(p.rotationDeg + 5 * in.wheel, 360.0);
    session_->updateGesture(p);
    wheelDeadline_ = Clock::now() + std::chrono::milliseconds(int(kWheelGestureSeconds * 1000));
    return;
  }
  const auto hit = pick(in.mouse);
  view_->zoom(in.wheel, hit ? std::optional<Vec3>(hit->point) : std::nullopt);
}

void Viewer::endWheelGesture() {
  if (!wheelGesture_) return;
  wheelGesture_ = false;
  session_->endGesture();
}

void Viewer::finishGestures() {
  endWheelGesture();
  if (drag_.active && (drag_.kind == DragKind::Move || drag_.kind == DragKind::Scale ||
                       drag_.kind == DragKind::Rotate))
    session_->endGesture();
  drag_ = {};
  session_->endGesture();
}

void Viewer::handleKeys(const InputFrame& in) {
  if (ImGui::GetIO().WantCaptureKeyboard) return;  // typing into a field
  for (const auto& [key, mods] : in.keys) {
    const bool ctrl = mods & kModCtrl, shift = mods & kModShift;
    if (ctrl && key == GLFW_KEY_Z) {
      finishGestures();
      if (!(shift ? session_->redo() : session_->undo()))
        session_->setMessage(shift ? "nothing to redo" : "nothing to undo");
    } else if (ctrl && key == GLFW_KEY_Y) {
      finishGestures();
      if (!session_->redo()) session_->setMessage("nothing to redo");
    } else if (ctrl && key == GLFW_KEY_S) {
      finishGestures();
      if (scenePath_.empty()) {
        pathPopup_ = "save";
      } else {
        save(scenePath_);
      }
    } else if (key == GLFW_KEY_DELETE || key == GLFW_KEY_BACKSPACE) {
      removeSelected();
    } else if (key == GLFW_KEY_HOME || key == GLFW_KEY_F) {
      view_->frameAll();
    } else if (!ctrl && key >= GLFW_KEY_1 && key <= GLFW_KEY_6) {
      static const char* views[] = {"front", "back", "right", "left", "top", "bottom"};
      view_->setNamedView(views[key - GLFW_KEY_1]);
    } else if (!ctrl && key == GLFW_KEY_0) {
      view_->set(session_->doc().camera);
    } else if (shift && key == GLFW_KEY_C) {
      setSceneCameraFromView();
    } else if (!ctrl && key == GLFW_KEY_M) {
      if (selected_ && *selected_ < session_->doc().placements.size())
        setMirror(*selected_, session_->doc().placements[*selected_].mirror ? std::nullopt
                                                                           : std::optional(scene::MirrorSpec{}));
      else
        template_.mirror = template_.mirror ? std::nullopt : std::optional(scene::MirrorSpec{});
    } else if (!ctrl && key == GLFW_KEY_D) {
      startStroke();
    } else if (key == GLFW_KEY_ENTER && stroke_.kind != Stroke::Kind::None) {
      finishStroke();
    } else if (key == GLFW_KEY_ESCAPE && stroke_.kind != Stroke::Kind::None) {
      stroke_ = {};
      session_->setDraft(std::nullopt);
      session_->setMessage("drawing cancelled");
    } else if (key == GLFW_KEY_ESCAPE) {
      selected_.reset();
    }
  }
}

// ---------------------------------------------------------------------------------------------
// Edits

void Viewer::placeAt(const Pick& hit) {
  scene::Scene next = session_->doc();
  scene::Placement p = template_;
  p.anchor = {};
  p.anchor.surface = hit.base;
  next.placements.push_back(p);
  const std::size_t i = next.placements.size() - 1;
  session_->commit(std::move(next), "placed '" + p.pattern + "' as placement " + std::to_string(i));
  selected_ = i;
}

void Viewer::setMirror(std::size_t i, const std::optional<scene::MirrorSpec>& m) {
  finishGestures();
  scene::Scene next = session_->doc();
  next.placements[i].mirror = m;
  // The message is made before the commit: the document is moved into it, and the pattern
  // name must not be read from the moved-from scene.
  std::string what = std::string(m ? "mirrored" : "unmirrored") + " placement " + std::to_string(i) + " (" +
                     next.placements[i].pattern + ")";
  session_->commit(std::move(next), std::move(what));
  if (m && i < session_->states().size() && session_->states()[i].plane)
    session_->setMessage(session_->message() + "; mirrored in " + session_->states()[i].plane->how);
}

namespace {
// Which drawn region a pattern takes (docs/regions.md): a pattern that
// follows a curve follows the stroke, one that takes a region outline fills it.
std::string drawnRegionOf(const std::string& pattern) {
  const pattern::PatternInfo& info = pattern::patternInfo(pattern);
  if (info.followsCurve()) return "strip";
  if (info.needsRegion) return "boundary";
  return "";
}
}  // namespace

void Viewer::startStroke() {
  finishGestures();
  selected_.reset();
  const std::string mode = drawnRegionOf(template_.pattern);
  if (mode.empty()) {
    session_->setMessage("'" + template_.pattern +
                         "' is not drawn: pick crescent-bars or free-line (a central line) or crescent-region (a boundary)");
    return;
  }
  stroke_ = {};
  session_->setDraft(std::nullopt);
  stroke_.kind = mode == "strip" ? Stroke::Kind::Strip : Stroke::Kind::Boundary;
  session_->setMessage(mode == "strip" ? "drawing a central line: click points along it, Enter to finish, Esc to cancel"
                                       : "drawing a boundary: click points around the region, Enter to close it, Esc to cancel");
}

void Viewer::strokeClick(const Pick& hit) {
  if (stroke_.kind == Stroke::Kind::Seed) {
    // The seed is the placement's anchor; the region is flood-filled from it.
    scene::Scene next = session_->doc();
    scene::Placement p = template_;
    p.anchor = {};
    p.anchor.surface = hit.base;
    p.region.mode = "boundary";
    p.region.curve.clear();
    p.region.boundary.clear();
    for (const auto& a : stroke_.points) p.region.boundary.push_back({std::nullopt, a});
    next.placements.push_back(p);
    const std::size_t i = next.placements.size() - 1;
    stroke_ = {};
    session_->commit(std::move(next), "placed '" + p.pattern + "' in the drawn boundary as placement " + std::to_string(i));
    selected_ = i;
    return;
  }
  stroke_.points.push_back(hit.base);
  stroke_.world.push_back(anchorPoint(session_->base(), hit.base));
  session_->setMessage(std::to_string(stroke_.points.size()) + " point(s); Enter to finish, Esc to cancel");
  updateDraft();
}

std::optional<scene::Placement> Viewer::strokePlacement() {
  // The placement the stroke so far would make: a strip along >= 2 points; a boundary of >= 3
  // points around its seed, or (no seed clicked yet) around the surface point nearest to the
  // points' centre.
  const bool strip = stroke_.kind == Stroke::Kind::Strip;
  if (stroke_.kind == Stroke::Kind::None || stroke_.points.size() < (strip ? 2u : 3u)) return std::nullopt;
  scene::Placement p = template_;
  p.anchor = {};
  p.region.curve.clear();
  p.region.boundary.clear();
  if (strip) {
    p.region.mode = "strip";
    p.anchor.surface = stroke_.points.front();
    for (const auto& a : stroke_.points) p.region.curve.push_back({std::nullopt, a});
    if (!(p.region.width > 0)) p.region.width = 0.05 * modelDiagonal();
  } else {
    p.region.mode = "boundary";
    Vec3 c(0);
    for (const Vec3& w : stroke_.world) c += w;
    c /= double(stroke_.world.size());
    auto seed = session_->baseLocator().locate(c);
    if (!seed) seed = scene::closestSurfacePoint(session_->base(), c);
    p.anchor.surface = *seed;
    for (const auto& a : stroke_.points) p.region.boundary.push_back({std::nullopt, a});
  }
  return p;
}

void Viewer::updateDraft() {
  // The stroke's pattern shown as the preview while it is drawn, with its readout; why it
  // cannot be placed (yet) goes to the status bar.
  const auto p = strokePlacement();
  session_->setDraft(p);
  if (p && session_->draft() && !session_->draft()->error.empty())
    session_->setMessage(std::to_string(stroke_.points.size()) + " point(s), not placeable as drawn: " +
                         session_->draft()->error + " (Enter, Esc)");
}

void Viewer::finishStroke() {
  if (stroke_.kind == Stroke::Kind::Boundary) {
    if (stroke_.points.size() < 3) {
      session_->setMessage("a boundary needs at least 3 points (" + std::to_string(stroke_.points.size()) + " so far)");
      return;
    }
    stroke_.kind = Stroke::Kind::Seed;
    session_->setMessage("boundary closed: click the seed inside it");
    updateDraft();
    return;
  }
  if (stroke_.kind != Stroke::Kind::Strip) return;
  if (stroke_.points.size() < 2) {
    session_->setMessage("a central line needs at least 2 points (" + std::to_string(stroke_.points.size()) + " so far)");
    return;
  }
  scene::Scene next = session_->doc();
  scene::Placement p = template_;
  p.anchor = {};
  p.anchor.surface = stroke_.points.front();  // where the curve is looked up
  p.region.mode = "strip";
  p.region.boundary.clear();
  p.region.curve.clear();
  for (const auto& a : stroke_.points) p.region.curve.push_back({std::nullopt, a});
  if (!(p.region.width > 0)) p.region.width = 0.05 * modelDiagonal();
  next.placements.push_back(p);
  const std::size_t i = next.placements.size() - 1;
  stroke_ = {};
  session_->commit(std::move(next), "placed '" + p.pattern + "' along the drawn line as placement " + std::to_string(i));
  selected_ = i;
}

void Viewer::drawStroke() {
  // The points so far over the model (ImGui's background list: under the panels).
  if (stroke_.kind == Stroke::Kind::None || stroke_.world.empty()) return;
  const Camera cam = view_->camera();
  const float sx = float(1 / events_.scaleX()), sy = float(1 / events_.scaleY());
  ImDrawList* dl = ImGui::GetBackgroundDrawList();
  std::vector<ImVec2> pts;
  for (const Vec3& w : stroke_.world) {
    const Vec3 q = cam.project(w);
    pts.emplace_back(float(q.x + 0.5) * sx, float(q.y + 0.5) * sy);
  }
  const ImU32 ink = IM_COL32(20, 60, 200, 255);
  const bool closed = stroke_.kind != Stroke::Kind::Strip;
  dl->AddPolyline(pts.data(), int(pts.size()), ink, closed ? ImDrawFlags_Closed : ImDrawFlags_None, 2.0f);
  for (const ImVec2& q : pts) dl->AddCircleFilled(q, 4.0f, ink);
}

void Viewer::removeSelected() {
  if (!selected_ || *selected_ >= session_->doc().placements.size()) {
    session_->setMessage("select a placement first (click on it)");
    return;
  }
  finishGestures();
  scene::Scene next = session_->doc();
  const std::string what = next.placements[*selected_].pattern;
  next.placements.erase(next.placements.begin() + std::ptrdiff_t(*selected_));
  session_->commit(std::move(next), "removed placement " + std::to_string(*selected_) + " (" + what + ")");
  selected_.reset();
}

void Viewer::setSceneCameraFromView() {
  finishGestures();
  scene::Scene next = session_->doc();
  // Pixel anchors belong to the old camera: keep them where they are as surface anchors.
  for (std::size_t i = 0; i < next.placements.size(); ++i)
    if (next.placements[i].anchor.pixel) {
      const scene::SurfaceAnchor a = session_->anchorOf(i);
      if (a.face >= 0) next.placements[i].anchor = {std::nullopt, a};
    }
  Camera c = view_->camera();
  next.camera = c;
  session_->commit(std::move(next), "scene camera set from the view (patterns are oriented by it)");
}

bool Viewer::save(const std::filesystem::path& path) {
  try {
    scene::Scene s = session_->doc();
    // The mesh path is written relative to the scene file's folder when it was read from
    // one; a scene saved elsewhere gets the absolute path so it still finds the mesh.
    std::error_code ec;
    if (std::filesystem::exists(path, ec) && std::filesystem::equivalent(path, meshFile_, ec))
      throw Error(ErrorCode::InvalidArgument, path.string() + ": refusing to write the scene over the mesh");
    const bool sameFolder =
        !scenePath_.empty() &&
        std::filesystem::equivalent(std::filesystem::absolute(path).parent_path(),
                                    std::filesystem::absolute(scenePath_).parent_path(), ec);
    if (!sameFolder) {
      s.meshPath = meshFile_;
      if (!s.look.background.empty() && !scenePath_.empty())
        s.look.background = std::filesystem::absolute(io::resolveLook(scenePath_, s).background);
    }
    io::writeScene(path, s);
    session_->markSaved();
    session_->setMessage("saved " + path.string());
    if (scenePath_.empty()) scenePath_ = path;
    return true;
  } catch (const Error& e) {
    session_->setMessage(std::string("save failed: ") + e.what());
    return false;
  }
}

void Viewer::exportMesh(const std::filesystem::path& path) {
  try {
    std::error_code ec;
    if (std::filesystem::exists(path, ec) && std::filesystem::equivalent(path, meshFile_, ec))
      throw Error(ErrorCode::InvalidArgument, path.string() + ": refusing to overwrite the base mesh");
    io::writeMesh(path, session_->exportMesh());
    session_->setMessage("exported " + path.string());
  } catch (const Error& e) {
    session_->setMessage(std::string("export failed: ") + e.what());
  }
}

void Viewer::open(const std::filesystem::path& path) {
  try {
    finishGestures();
    scene::Scene doc = io::readScene(path);
    const std::filesystem::path meshFile = io::resolveMeshPath(path, doc);
    surface::Mesh base = io::readMesh(meshFile);
    offscreen_->upload(base.toSoup());
    auto resolver = [this](const surface::Mesh& m, const Camera& c, const scene::PixelAnchor& px) {
    return resolvePixel(m, c, px);
  };
    auto strokes = [this](const surface::Mesh& m, scene::Scene& sc) { render::resolveStrokes(offscreen_.get(), m, sc); };
    session_ = std::make_unique<EditSession>(std::move(doc), std::move(base), resolver, strokes);
    session_->setAsyncPreview(true);
    stroke_ = {};
    uploadedRevision_ = ~0ull;  // a new engine: its revisions say nothing about the GPU copy
    shownFacesRevision_ = ~0ull;
    diagonalOf_ = nullptr;
    cacheValid_ = false;
    compositeValid_ = false;
    uploadedFailed_ = ~0ull;
    scenePath_ = path;
    meshFile_ = std::filesystem::absolute(meshFile);
    selected_.reset();
    view_ = std::make_unique<ViewCamera>(session_->doc().camera, session_->base().bounds());
    view_->resize(int(swapchain_->extent().width), int(swapchain_->extent().height));
    choosePattern(template_.pattern);
    session_->setMessage("opened " + path.string());
  } catch (const Error& e) {
    if (session_) session_->setMessage(std::string("open failed: ") + e.what());
  }
}

double Viewer::defaultScale(const std::string& id) {
  // A new pattern's radius is a fortieth of the model's diagonal (the bull's eyes).
  double unit = 1;
  for (const auto& t : thumbnails_)
    if (t.id == id) unit = t.unitRadius;
  return 0.025 * modelDiagonal() / unit;
}

void Viewer::choosePattern(const std::string& id) {
  template_ = {};
  template_.pattern = id;
  template_.scale = defaultScale(id);
  selected_.reset();
}

// ---------------------------------------------------------------------------------------------
// GPU

void Viewer::syncMeshes() {
  if (uploadedRevision_ != session_->liveRevision()) {
    // Only what the edit changed goes to the GPU: the faces the engine added or deleted since
    // the revision on the GPU, and the faces around them. The scene's look sets the crease
    // angle (the outline and smooth shading are flags of the draw).
    const auto t0 = Clock::now();
    const double crease = render::uploadOptionsFor(session_->doc().look).creaseDeg;
    auto changed = uploadedRevision_ == ~0ull ? std::nullopt : session_->facesChangedSince(uploadedRevision_);
    if (!liveGpu_ || liveCrease_ != crease) {
      liveGpu_ = std::make_unique<render::LiveGpuMesh>(ctx_, crease);
      liveCrease_ = crease;
      changed.reset();
    }
    if (changed)
      liveGpu_->patch(session_->live(), *changed);
    else
      liveGpu_->rebuild(session_->live());
    uploadedRevision_ = session_->liveRevision();
    lastUploadMs_ = seconds(t0, Clock::now()) * 1e3;
    log::info("mesh upload: ", liveGpu_->lastStats().rebuilt ? "whole mesh, " : "patched, ",
              liveGpu_->lastStats().slotsWritten, " faces, ", liveGpu_->lastStats().bytesWritten, " bytes, ",
              lastUploadMs_, " ms");
  }
  if (uploadedOverlay_ != session_->overlayRevision()) {
    previewMesh_ = render::uploadMesh(ctx_, session_->previewOverlay().soup);
    uploadedOverlay_ = session_->overlayRevision();
  }
  if (uploadedFailed_ != session_->failedRevision()) {
    failedMesh_ = render::uploadMesh(ctx_, session_->failedOverlay().soup);
    uploadedFailed_ = session_->failedRevision();
  }
}

std::shared_ptr<const render::BackgroundImage> Viewer::lookBackground() {
  // As `jianzhi render`: the path relative to the scene file (io::resolveLook), read once.
  const scene::Scene& doc = session_->doc();
  if (doc.look.background.empty()) {
    lookImage_.reset();
    lookImagePath_.clear();
    return nullptr;
  }
  const std::filesystem::path path =
      scenePath_.empty() ? doc.look.background : io::resolveLook(scenePath_, doc).background;
  if (path != lookImagePath_) {
    lookImagePath_ = path;
    lookImage_.reset();
    try {
      auto img = std::make_shared<render::BackgroundImage>();
      img->rgba = io::readPng(path, &img->width, &img->height);
      lookImage_ = std::move(img);
    } catch (const Error& e) {
      session_->setMessage(std::string("look.background: ") + e.what());
    }
  }
  return lookImage_;
}

void Viewer::recreateSwapchain() {
  while ((events_.framebufferWidth == 0 || events_.framebufferHeight == 0) &&
         !glfwWindowShouldClose(window_))  // minimized
    glfwWaitEvents();
  const int fw = events_.framebufferWidth, fh = events_.framebufferHeight;
  screen_.reset();
  swapchain_->recreate({std::uint32_t(std::max(fw, 1)), std::uint32_t(std::max(fh, 1))});
  screen_ = std::make_unique<render::ScreenTarget>(ctx_, *pass_, *swapchain_, cachePass_.get(), options_.movingScale);
  cacheValid_ = false;
  compositeValid_ = false;
  imgui_->onSwapchainRecreated(*swapchain_);
  view_->resize(int(swapchain_->extent().width), int(swapchain_->extent().height));
  pickFrameStale_ = true;
  needRecreate_ = false;
}

void Viewer::drawFrame(bool capture) {
  const VkCommandBuffer cmd = cmd_.get();
  const VkSemaphore imageAvailable = imageAvailable_.get();
  const VkFence fence = fence_.get();
  const int fw = events_.framebufferWidth, fh = events_.framebufferHeight;
  if (needRecreate_ || std::uint32_t(fw) != swapchain_->extent().width ||
      std::uint32_t(fh) != swapchain_->extent().height)
    recreateSwapchain();
  const auto ta = Clock::now();
  lastLookMs_ = 0;
  const auto index = swapchain_->acquire(imageAvailable);
  lastAcquireMs_ = seconds(ta, Clock::now()) * 1e3;
  if (!index) {
    needRecreate_ = true;
    return;
  }
  const VkExtent2D extent = swapchain_->extent();
  const Camera camera = view_->camera();
  const VkImage image = swapchain_->image(*index);
  const VkDeviceSize shotBytes = VkDeviceSize(extent.width) * extent.height * 4;
  capture = capture && swapchain_->canCopyOut();
  if (capture && screenshotBuffer_.size() != shotBytes)
    screenshotBuffer_ = gpu::Buffer(ctx_, shotBytes, VK_BUFFER_USAGE_TRANSFER_DST_BIT, gpu::MemoryUse::Readback);

  JZ_VK_CHECK(vkResetCommandBuffer(cmd, 0));
  VkCommandBufferBeginInfo bi{VK_STRUCTURE_TYPE_COMMAND_BUFFER_BEGIN_INFO};
  bi.flags = VK_COMMAND_BUFFER_USAGE_ONE_TIME_SUBMIT_BIT;
  JZ_VK_CHECK(vkBeginCommandBuffer(cmd, &bi));
  // The scene's look, as `jianzhi render` draws it: the background image and the silhouette
  // outline are drawn on the host (render/host_look.h), on the cached frame.
  render::RenderOptions look = render::renderOptionsFor(session_->doc().look, int(extent.height));
  look.backgroundImage = lookBackground();
  VkClearValue clears[3]{};
  clears[0].color = {{srgbToLinear(look.background.x), srgbToLinear(look.background.y),
                      srgbToLinear(look.background.z), 1.0f}};
  clears[1].color.uint32[0] = render::kBackgroundId;
  clears[2].depthStencil = {1.0f, 0};
  // While a placement is being dragged or edited only its preview changes: the model is drawn
  // once into a cached frame, copied onto the screen each frame, the preview drawn over it.
  const bool sameView = sameCamera(cachedCamera_, camera);
  const bool editing = session_->gestureIndex().has_value() || wheelGesture_;
  const bool moving = editing || (drag_.active && (drag_.kind == DragKind::Orbit || drag_.kind == DragKind::Pan));
  // Adaptive resolution while something moves (options_.movingScale): the 3D view into the
  // reduced frame, scaled onto the screen; picking reads the reduced frame.
  // Only camera moves: while a pattern is dragged the model comes from the cached frame, and
  // scaling up (vkCmdBlitImage) cost lavapipe more than the full-size copy it saves.
  const bool reduced = moving && !editing && !capture && screen_->hasReduced();
  const VkExtent2D viewExtent = reduced ? screen_->reducedExtent() : extent;
  Camera viewCamera = camera;
  viewCamera.width = int(viewExtent.width);
  viewCamera.height = int(viewExtent.height);
  // With a look drawn on the host every frame but those of a moving camera comes from the
  // cached frame, which carries it; while the camera orbits or pans the frames show the
  // look's flat colour (the host parts cost a readback and a pass over every pixel), and the
  // frame after the camera stops draws them.
  const bool hostLook = render::hasHostLook(look) && screen_->hasCache();
  const bool overlayOnly = screen_->hasCache() && (editing || (hostLook && !moving));
  bool cacheDrawn = false;
  // The same draw as `jianzhi render` (MeshRenderer): smooth crease normals, the look's outline.
  auto drawModel = [&](VkCommandBuffer cmd, const render::MeshPass& pass) {
    const render::GpuMesh& liveMesh = liveGpu_->mesh();
    pass.recordDraw(cmd, viewExtent, liveMesh,
                    render::meshPushConstants(viewCamera, liveMesh.centre, look.shading, 0),
                    look.shading.outline);
  };
  render::PaperShading stencil;  // the pattern before trimming: gold paper over red
  stencil.front = stencil.back = {1.0f, 0.78f, 0.25f};
  stencil.ambient = 0.6f;
  render::PaperShading marked;  // could not be cut: grey-blue, stays a preview
  marked.front = marked.back = {0.45f, 0.55f, 0.7f};
  marked.ambient = 0.6f;
  auto drawOverlay = [&](VkCommandBuffer cmd, const render::MeshPass& pass, const render::GpuMesh& m,
                         const render::PaperShading& shade, std::uint32_t idBase) {
    if (!m.faceCount) return;
    pass.recordDraw(cmd, viewExtent, m.positions.handle(), m.indices.handle(), m.faceCount * 3,
                    render::meshPushConstants(viewCamera, m.centre, shade, idBase));
  };
  VkRenderPassBeginInfo rp{VK_STRUCTURE_TYPE_RENDER_PASS_BEGIN_INFO};
  rp.renderArea = {{0, 0}, viewExtent};
  rp.clearValueCount = 3;
  rp.pClearValues = clears;
  lastUiRedrawn_ = true;
  if (overlayOnly) {
    // While only the preview moves (never at reduced size): the model and the failed
    // placements are drawn once into the cached frame; model and UI once into the composite
    // (again when the panels change). Each frame copies the composite onto the screen and
    // redraws, inside the preview's rectangle only, the cached model, the preview and the UI
    // over them: the UI is most of what lavapipe rasterizes in a frame.
    if (!cacheValid_ || cachedRevision_ != uploadedRevision_ || !sameView || cachedReduced_ ||
        cachedFailed_ != uploadedFailed_ || !(cachedLook_ == session_->doc().look) ||
        cachedLookImage_ != look.backgroundImage.get()) {
      rp.renderPass = cachePass_->renderPass();
      rp.framebuffer = screen_->cacheFramebuffer();
      auto drawCache = [&](VkCommandBuffer cmd) {
        vkCmdBeginRenderPass(cmd, &rp, VK_SUBPASS_CONTENTS_INLINE);
        drawModel(cmd, *cachePass_);
        drawOverlay(cmd, *cachePass_, failedMesh_, marked, kFailedIdBase);
        vkCmdEndRenderPass(cmd);
      };
      if (hostLook) {
        // The cached frame drawn and read back first (colour and IDs), the look's host parts
        // drawn on it by the functions `jianzhi render` uses, and the result copied back
        // into the cached frame: every frame that copies the cache carries it.
        const auto tl = Clock::now();
        if (!hostLook_) hostLook_ = std::make_unique<render::HostLook>(ctx_);
        const VkFormat f = swapchain_->format();
        ctx_.submitAndWait([&](VkCommandBuffer c) {
          drawCache(c);
          screen_->recordCopyOut(c, render::ScreenTarget::CopyFrom::Cache);
          hostLook_->recordReadColour(c, screen_->cacheColorImage(), extent,
                                      f == VK_FORMAT_B8G8R8A8_SRGB || f == VK_FORMAT_B8G8R8A8_UNORM);
        });
        const auto tr = Clock::now();
        screen_->read(lookFrame_);
        const auto th = Clock::now();
        hostLook_->apply(lookFrame_, look);
        hostLook_->recordWriteColour(cmd, screen_->cacheColorImage());
        lastLookMs_ = seconds(tl, Clock::now()) * 1e3;
        log::info("look drawn on the cached frame: ", lastLookMs_, " ms (draw and read back ",
                  seconds(tl, tr) * 1e3, " ms, image and outline ", seconds(th, Clock::now()) * 1e3, " ms)");
      } else {
        drawCache(cmd);
      }
      cachedLook_ = session_->doc().look;
      cachedLookImage_ = look.backgroundImage.get();
      cacheValid_ = true;
      cachedRevision_ = uploadedRevision_;
      cachedFailed_ = uploadedFailed_;
      cachedCamera_ = camera;
      cachedReduced_ = false;
      cacheDrawn = true;
    }
    const bool partial = options_.partialRedraw;  // else the cached frame, preview and UI whole
    const std::uint64_t ui = partial ? drawDataHash() : 0;
    lastUiRedrawn_ = !partial || cacheDrawn || !compositeValid_ || ui != compositeHash_;
    if (partial && lastUiRedrawn_) {
      screen_->recordCompositeFromCache(cmd);
      imgui_->recordInto(cmd, screen_->compositeView(), extent);
      compositeValid_ = true;
      compositeHash_ = ui;
    }
    if (dirtyOverlay_ != uploadedOverlay_ || !sameCamera(dirtyCamera_, viewCamera)) {
      dirty_ = screenRectOf(session_->previewOverlay().soup, viewCamera);
      dirtyOverlay_ = uploadedOverlay_;
      dirtyCamera_ = viewCamera;
    }
    // At least a pixel: the passes below bring the image to where the UI pass expects it.
    const VkRect2D r = dirty_.empty() ? VkRect2D{{0, 0}, {1, 1}}
                                      : VkRect2D{{dirty_.x, dirty_.y}, {std::uint32_t(dirty_.width),
                                                                        std::uint32_t(dirty_.height)}};
    if (partial)
      screen_->recordDirtyRestore(cmd, image, r);
    else
      screen_->recordRestore(cmd, image, /*restoreId=*/false);
    rp.renderPass = loadPass_->renderPass();
    rp.framebuffer = screen_->framebuffer(*index);
    rp.renderArea = partial ? r : VkRect2D{{0, 0}, extent};
    rp.clearValueCount = 0;
    rp.pClearValues = nullptr;
    vkCmdBeginRenderPass(cmd, &rp, VK_SUBPASS_CONTENTS_INLINE);
    drawOverlay(cmd, *loadPass_, previewMesh_, stencil, kPreviewIdBase);
    vkCmdEndRenderPass(cmd);
    // Picking reads the model: while the preview moves over the cached frame, its ID and
    // depth (copied out once, when it is drawn) stay what a pick sees.
    if (cacheDrawn) screen_->recordCopyOut(cmd, render::ScreenTarget::CopyFrom::Cache);
    imgui_->record(cmd, *index, extent, partial ? std::optional<VkRect2D>(r) : std::nullopt);
  } else {
    compositeValid_ = false;  // the cached frame may be drawn again before the next gesture
    rp.renderPass = reduced ? cachePass_->renderPass() : pass_->renderPass();
    rp.framebuffer = reduced ? screen_->reducedFramebuffer() : screen_->framebuffer(*index);
    vkCmdBeginRenderPass(cmd, &rp, VK_SUBPASS_CONTENTS_INLINE);
    const render::MeshPass& overPass = reduced ? *cachePass_ : *pass_;
    drawModel(cmd, overPass);
    drawOverlay(cmd, overPass, previewMesh_, stencil, kPreviewIdBase);
    drawOverlay(cmd, overPass, failedMesh_, marked, kFailedIdBase);
    vkCmdEndRenderPass(cmd);
    if (reduced) screen_->recordReducedBlit(cmd, image);
    using CopyFrom = render::ScreenTarget::CopyFrom;
    screen_->recordCopyOut(cmd, reduced ? CopyFrom::Reduced : CopyFrom::Screen);
    imgui_->record(cmd, *index, extent);
  }
  const bool copyOut = !overlayOnly || cacheDrawn;
  if (capture) {
    VkImageMemoryBarrier b =
        gpu::imageBarrier(image, VK_IMAGE_ASPECT_COLOR_BIT, VK_IMAGE_LAYOUT_PRESENT_SRC_KHR,
                          VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, 0, VK_ACCESS_TRANSFER_READ_BIT);
    vkCmdPipelineBarrier(cmd, VK_PIPELINE_STAGE_TRANSFER_BIT, VK_PIPELINE_STAGE_TRANSFER_BIT, 0, 0,
                         nullptr, 0, nullptr, 1, &b);
    VkBufferImageCopy region{};
    region.imageSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, 1};
    region.imageExtent = {extent.width, extent.height, 1};
    vkCmdCopyImageToBuffer(cmd, image, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL,
                           screenshotBuffer_.handle(), 1, &region);
    b.srcAccessMask = VK_ACCESS_TRANSFER_READ_BIT;
    b.dstAccessMask = 0;
    b.oldLayout = VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL;
    b.newLayout = VK_IMAGE_LAYOUT_PRESENT_SRC_KHR;
    vkCmdPipelineBarrier(cmd, VK_PIPELINE_STAGE_TRANSFER_BIT, VK_PIPELINE_STAGE_BOTTOM_OF_PIPE_BIT,
                         0, 0, nullptr, 0, nullptr, 1, &b);
    gpu::barrierToHost(cmd, screenshotBuffer_, VK_PIPELINE_STAGE_TRANSFER_BIT, VK_ACCESS_TRANSFER_WRITE_BIT);
  }
  JZ_VK_CHECK(vkEndCommandBuffer(cmd));

  const VkPipelineStageFlags waitStage = VK_PIPELINE_STAGE_COLOR_ATTACHMENT_OUTPUT_BIT;
  const VkSemaphore done = swapchain_->renderFinished(*index);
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
  lastRecordMs_ = seconds(ta, ts) * 1e3 - lastAcquireMs_;
  JZ_VK_CHECK(vkQueueSubmit(ctx_.queue(), 1, &si, fence));
  // One frame in flight: the ID and depth images are shared, and picking reads this frame.
  JZ_VK_CHECK(vkWaitForFences(ctx_.device(), 1, &fence, VK_TRUE, UINT64_MAX));
  const auto tw = Clock::now();
  if (copyOut) {
    drawnCamera_ = viewCamera;
    drawnRevision_ = uploadedRevision_;
    pickFrameStale_ = true;
  }
  if (!swapchain_->present(*index)) needRecreate_ = true;
  lastGpuMs_ = seconds(ts, tw) * 1e3;
  lastPresentMs_ = seconds(tw, Clock::now()) * 1e3;

  if (capture) {
    std::vector<std::uint8_t> rgba(shotBytes);
    screenshotBuffer_.read(rgba.data(), shotBytes);
    if (swapchain_->format() == VK_FORMAT_B8G8R8A8_SRGB || swapchain_->format() == VK_FORMAT_B8G8R8A8_UNORM)
      for (std::size_t i = 0; i < rgba.size(); i += 4) std::swap(rgba[i], rgba[i + 2]);
    for (std::size_t i = 3; i < rgba.size(); i += 4) rgba[i] = 255;
    const std::filesystem::path to = screenshotNow_.empty() ? options_.screenshot : screenshotNow_;
    io::writePng(to, int(extent.width), int(extent.height), rgba);
    std::cout << "wrote " << to.string() << "\n";
  }
}

// ---------------------------------------------------------------------------------------------
// Panels: the pattern menu and the editor come from the registry and the parameter schema
// (pattern/param_schema.h), the same tables `jianzhi patterns` prints.

void Viewer::recordWidget(const std::string& label, double lo, double hi, bool logarithmic) {
  WidgetRect r;
  const ImVec2 mn = ImGui::GetItemRectMin(), mx = ImGui::GetItemRectMax();
  r.min = Vec2(mn.x, mn.y);
  r.height = mx.y - mn.y;
  r.frameWidth = std::min<double>(ImGui::CalcItemWidth(), mx.x - mn.x);
  r.lo = lo;
  r.hi = hi;
  r.logarithmic = logarithmic;
  widgets_[label] = r;
}

bool Viewer::paramSlider(const pattern::ParamSpec& spec, double& value, bool* activated,
                         bool* deactivated) {
  // The unit goes into the printf format ImGui shows: '%' doubled.
  std::string format = spec.integer ? "%d " : "%.3f ";
  for (char c : spec.unit) {
    format += c;
    if (c == '%') format += '%';
  }
  bool changed = false;
  if (spec.integer) {
    int v = int(std::lround(value));
    changed = ImGui::SliderInt(spec.name.c_str(), &v, int(spec.minValue), int(spec.maxValue),
                               format.c_str(), ImGuiSliderFlags_AlwaysClamp);
    if (changed) value = v;
  } else {
    float v = float(value);
    changed = ImGui::SliderFloat(spec.name.c_str(), &v, float(spec.minValue), float(spec.maxValue),
                                 format.c_str(), ImGuiSliderFlags_AlwaysClamp);
    if (changed) value = v;
  }
  *activated = ImGui::IsItemActivated();
  *deactivated = ImGui::IsItemDeactivated();
  if (ImGui::IsItemHovered()) ImGui::SetTooltip("%s", spec.meaning.c_str());
  recordWidget(spec.name, spec.minValue, spec.maxValue, false);
  return changed;
}

void Viewer::buildUi() {
  widgets_.clear();
  const ImGuiIO& io = ImGui::GetIO();
  if (ImGui::BeginMainMenuBar()) {
    if (ImGui::BeginMenu("File")) {
      if (ImGui::MenuItem("Open scene...")) pathPopup_ = "open";
      if (ImGui::MenuItem("Save", "Ctrl+S")) {
        finishGestures();
        if (scenePath_.empty()) pathPopup_ = "save"; else save(scenePath_);
      }
      if (ImGui::MenuItem("Save as...")) pathPopup_ = "save";
      if (ImGui::MenuItem("Export cut mesh (OBJ/PLY)...")) pathPopup_ = "export";
      ImGui::Separator();
      if (ImGui::MenuItem("Quit")) glfwSetWindowShouldClose(window_, GLFW_TRUE);
      ImGui::EndMenu();
    }
    if (ImGui::BeginMenu("Edit")) {
      if (ImGui::MenuItem("Undo", "Ctrl+Z", false, session_->canUndo())) { finishGestures(); session_->undo(); }
      if (ImGui::MenuItem("Redo", "Ctrl+Shift+Z", false, session_->canRedo())) { finishGestures(); session_->redo(); }
      if (ImGui::MenuItem("Delete placement", "Del", false, selected_.has_value())) removeSelected();
      ImGui::EndMenu();
    }
    if (ImGui::BeginMenu("View")) {
      if (ImGui::MenuItem("Frame all", "F / Home")) view_->frameAll();
      static const char* names[] = {"front", "back", "right", "left", "top", "bottom"};
      static const char* keys[] = {"1", "2", "3", "4", "5", "6"};
      for (int i = 0; i < 6; ++i)
        if (ImGui::MenuItem(names[i], keys[i])) view_->setNamedView(names[i]);
      if (ImGui::MenuItem("Scene camera", "0")) view_->set(session_->doc().camera);
      ImGui::Separator();
      if (ImGui::MenuItem("Set scene camera from view", "Shift+C")) setSceneCameraFromView();
      ImGui::EndMenu();
    }
    ImGui::EndMainMenuBar();
  }
  const float top = ImGui::GetFrameHeight();
  const float statusHeight = ImGui::GetFrameHeight() + 6;
  const float width = 300 * io.FontGlobalScale;
  ImGui::SetNextWindowPos(ImVec2(0, top));
  ImGui::SetNextWindowSize(ImVec2(width, io.DisplaySize.y - top - statusHeight));
  ImGui::SetNextWindowBgAlpha(0.92f);
  ImGui::Begin("Patterns", nullptr,
               ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoResize | ImGuiWindowFlags_NoCollapse |
                   ImGuiWindowFlags_NoTitleBar);
  patternMenu();
  ImGui::Separator();
  editor();
  ImGui::Separator();
  placementList();
  ImGui::End();
  statusBar();
  popups();
  drawStroke();
}

void Viewer::patternMenu() {
  ImGui::TextUnformatted("Pattern menu: pick one, click the model");
  const float cell = 62 * ImGui::GetIO().FontGlobalScale;
  const int columns = std::max(1, int(ImGui::GetContentRegionAvail().x / (cell + 6)));
  ImDrawList* dl = ImGui::GetWindowDrawList();
  for (std::size_t i = 0; i < thumbnails_.size(); ++i) {
    const PatternThumbnail& t = thumbnails_[i];
    if (i % columns) ImGui::SameLine();
    ImGui::BeginGroup();
    const ImVec2 p0 = ImGui::GetCursorScreenPos();
    const bool chosen = !selected_ && template_.pattern == t.id;
    const bool current = chosen || (selected_ && *selected_ < session_->doc().placements.size() &&
                                    session_->doc().placements[*selected_].pattern == t.id);
    if (ImGui::InvisibleButton(t.id.c_str(), ImVec2(cell, cell))) choosePattern(t.id);
    recordWidget(t.id, 0, 1, false);
    const bool hovered = ImGui::IsItemHovered();
    dl->AddRectFilled(p0, ImVec2(p0.x + cell, p0.y + cell),
                      current ? IM_COL32(250, 226, 180, 255) : hovered ? IM_COL32(240, 234, 222, 255)
                                                                        : IM_COL32(252, 250, 245, 255),
                      4);
    dl->AddRect(p0, ImVec2(p0.x + cell, p0.y + cell), current ? IM_COL32(200, 16, 46, 255) : IM_COL32(180, 170, 160, 255), 4);
    const ImU32 red = IM_COL32(200, 16, 46, 255);
    for (std::size_t k = 0; k + 2 < t.triangles.size(); k += 3) {
      auto at = [&](const Vec2& q) { return ImVec2(p0.x + float(q.x) * cell, p0.y + float(q.y) * cell); };
      dl->AddTriangleFilled(at(t.triangles[k]), at(t.triangles[k + 1]), at(t.triangles[k + 2]), red);
    }
    if (!t.error.empty()) dl->AddText(ImVec2(p0.x + 4, p0.y + 4), IM_COL32(0, 0, 0, 255), "?");
    if (hovered) ImGui::SetTooltip("%s\n%s", t.title.c_str(), t.error.empty() ? "" : t.error.c_str());
    // The id under the picture, cut to the cell's width (the tooltip has the title).
    std::string name = t.id;
    while (name.size() > 3 && ImGui::CalcTextSize(name.c_str()).x > cell) name.pop_back();
    ImGui::TextUnformatted(name.c_str());
    ImGui::EndGroup();
  }
}

void Viewer::editor() {
  const auto& doc = session_->doc();
  const bool editing = selected_ && *selected_ < doc.placements.size();
  scene::Placement p = editing ? doc.placements[*selected_] : template_;
  const pattern::PatternInfo* info = nullptr;
  try {
    info = &pattern::patternInfo(p.pattern);
  } catch (const Error&) {
  }
  if (editing)
    ImGui::Text("Placement %zu: %s", *selected_, p.pattern.c_str());
  else
    ImGui::Text("Next placement: %s", p.pattern.c_str());
  bool anyActivated = false, anyDeactivated = false, changed = false;
  auto track = [&](bool act, bool deact, bool ch) {
    anyActivated |= act;
    anyDeactivated |= deact;
    changed |= ch;
  };
  if (info) {
    const pattern::ParamValues values = [&] {
      try {
        return pattern::resolveParams(*info, p.params);
      } catch (const Error&) {
        return pattern::defaultParams(*info);
      }
    }();
    for (const auto& spec : info->params) {
      double v = values.at(spec.name);
      bool a = false, d = false;
      const bool ch = paramSlider(spec, v, &a, &d);
      if (ch) p.params[spec.name] = v;
      track(a, d, ch);
    }
  }
  ImGui::Separator();
  const double s0 = defaultScale(p.pattern);
  {
    float v = float(p.scale);
    const bool ch = ImGui::SliderFloat("scale", &v, float(s0 / 20), float(s0 * 20), "%.4g",
                                       ImGuiSliderFlags_Logarithmic | ImGuiSliderFlags_AlwaysClamp);
    if (ch) p.scale = v;
    track(ImGui::IsItemActivated(), ImGui::IsItemDeactivated(), ch);
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("model units per pattern unit (Ctrl+wheel, Ctrl+drag)");
    recordWidget("scale", s0 / 20, s0 * 20, true);
  }
  {
    float v = float(p.rotationDeg);
    const bool ch = ImGui::SliderFloat("rotation", &v, -180, 180, "%.1f degrees", ImGuiSliderFlags_AlwaysClamp);
    if (ch) p.rotationDeg = v;
    track(ImGui::IsItemActivated(), ImGui::IsItemDeactivated(), ch);
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("counter-clockwise on screen (Shift+wheel, Shift+drag)");
    recordWidget("rotation", -180, 180, false);
  }
  {
    float v = float(p.region.k);
    const bool ch = ImGui::SliderFloat("region k", &v, 1.0f, 5.0f, "%.2f x radius", ImGuiSliderFlags_AlwaysClamp);
    if (ch) p.region.k = v;
    track(ImGui::IsItemActivated(), ImGui::IsItemDeactivated(), ch);
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("surface region radius T = k x pattern radius (paper 4.1)");
    recordWidget("region k", 1, 5, false);
  }
  const std::string drawn = drawnRegionOf(p.pattern);
  if (drawn.empty()) {
    static const char* modes[] = {"circle"};
    int m = 0;
    ImGui::Combo("region mode", &m, modes, 1);
  } else {
    // Strokes (§4.2): a central line for a strip, a closed boundary and a seed for a fill.
    ImGui::Text("region: %s (drawn on the model)", drawn.c_str());
    if (drawn == "strip") {
      const double diag = modelDiagonal();
      float v = float(p.region.width > 0 ? p.region.width : 0.05 * diag);
      const bool ch = ImGui::SliderFloat("strip width", &v, float(0.005 * diag), float(0.3 * diag), "%.4g",
                                         ImGuiSliderFlags_Logarithmic | ImGuiSliderFlags_AlwaysClamp);
      if (ch) p.region.width = v;
      track(ImGui::IsItemActivated(), ImGui::IsItemDeactivated(), ch);
      recordWidget("strip width", 0.005 * diag, 0.3 * diag, true);
    }
    if (!editing) {
      if (ImGui::Button(stroke_.kind == Stroke::Kind::None ? "draw region (D)" : "drawing... (Enter, Esc)"))
        startStroke();
      recordWidget("draw region", 0, 1, false);
    }
  }
  {
    // A mirrored entry: two cuts, the partner reflected in a plane of the model's principal
    // axes (scene/mirror.h; "auto": the one it is most symmetric about). One entry: editing it
    // edits both.
    bool mirrored = p.mirror.has_value();
    std::optional<scene::MirrorSpec> want = p.mirror;
    if (ImGui::Checkbox("mirror", &mirrored)) want = mirrored ? std::optional(scene::MirrorSpec{}) : std::nullopt;
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("cut a mirror image too (M)");
    recordWidget("mirror", 0, 1, false);
    if (mirrored && p.mirror && p.mirror->plane != "given") {
      static const char* labels[] = {"plane auto", "plane 0", "plane 1", "plane 2"};
      const int current = p.mirror->plane == "auto" ? 0 : 1 + p.mirror->axis;
      for (int k = 0; k < 4; ++k) {
        if (k % 2) ImGui::SameLine();  // two to a row: the panel is narrow
        if (ImGui::RadioButton(labels[k], current == k) && current != k) {
          scene::MirrorSpec m;
          m.plane = k == 0 ? "auto" : "principal";
          m.axis = std::max(0, k - 1);
          want = m;
        }
        if (ImGui::IsItemHovered())
          ImGui::SetTooltip(k == 0 ? "the principal plane the model is most symmetric about"
                                   : "the plane normal to principal axis %d (0: largest spread)", k - 1);
        recordWidget(labels[k], 0, 1, false);
      }
    }
    if (want != p.mirror) {
      if (editing) {
        setMirror(*selected_, want);
        return;
      }
      p.mirror = want;
    }
  }
  if (!editing) {
    const bool changed = !samePlacement(template_, p) || template_.region.width != p.region.width;
    template_ = p;
    if (stroke_.kind != Stroke::Kind::None) {
      if (changed && anyDeactivated) updateDraft();  // a slider let go: the drawn region again
      if (const auto& d = session_->draft()) {
        ImGui::Separator();
        if (d->error.empty()) {
          ImGui::TextColored(ImVec4(0.6f, 0.45f, 0.0f, 1), "drawing: preview");
          ImGui::Text("region: %zu faces, k = %.2f", d->regionFaces, d->k);
          ImGui::Text("angle s1/s2: max %.3f, mean %.3f", d->distortion.maxAngle, d->distortion.meanAngle);
          ImGui::Text("area s1*s2: %.3f .. %.3f", d->distortion.minArea, d->distortion.maxArea);
          ImGui::Text("region covers %.1f%% of the model", 100 * d->regionShare);
        } else {
          ImGui::PushTextWrapPos();
          ImGui::TextColored(ImVec4(0.75f, 0.1f, 0.1f, 1), "drawing, not placeable: %s", d->error.c_str());
          ImGui::PopTextWrapPos();
        }
      }
    }
    return;
  }
  const std::size_t i = *selected_;
  if (anyActivated) session_->beginGesture(i);
  if (changed) {
    if (!session_->gestureIndex()) session_->beginGesture(i);
    session_->updateGesture(p);
  }
  if (anyDeactivated) session_->endGesture();

  // Readouts of the selected placement.
  ImGui::Separator();
  const PlacementState& st = session_->states()[i];
  if (st.cut) {
    ImGui::TextColored(ImVec4(0.1f, 0.5f, 0.1f, 1), "cut");
  } else {
    ImGui::PushTextWrapPos();
    ImGui::TextColored(ImVec4(0.75f, 0.1f, 0.1f, 1), "preview only, not cut: %s", st.message.c_str());
    ImGui::PopTextWrapPos();
  }
  if (!session_->gestureIndex()) {
    const Readout& r = session_->readout(i);
    if (r.error.empty()) {
      ImGui::Text("region: %zu faces, k = %.2f", r.regionFaces, r.k);
      ImGui::Text("angle s1/s2: max %.3f, mean %.3f", r.distortion.maxAngle, r.distortion.meanAngle);
      ImGui::Text("area s1*s2: %.3f .. %.3f", r.distortion.minArea, r.distortion.maxArea);
      ImGui::Text("region covers %.1f%% of the model", 100 * r.regionShare);
      if (r.regionShare > kCoverageWarning)
        ImGui::TextColored(ImVec4(0.8f, 0.4f, 0, 1), "warning: more than %.0f%% of the model", 100 * kCoverageWarning);
    }
  }
}

void Viewer::placementList() {
  const auto& doc = session_->doc();
  ImGui::Text("Placements (%zu)", doc.placements.size());
  for (std::size_t i = 0; i < doc.placements.size(); ++i) {
    const PlacementState& st = session_->states()[i];
    const std::string label = std::to_string(i) + "  " + doc.placements[i].pattern +
                              (doc.placements[i].mirror ? "  + mirror" : "") +
                              (st.cut ? "" : "  [preview]") + "##placement" + std::to_string(i);
    if (ImGui::Selectable(label.c_str(), selected_ && *selected_ == i)) selected_ = i;
    if (!st.cut && ImGui::IsItemHovered()) ImGui::SetTooltip("%s", st.message.c_str());
  }
}

void Viewer::statusBar() {
  const ImGuiIO& io = ImGui::GetIO();
  const float h = ImGui::GetFrameHeight() + 6;
  ImGui::SetNextWindowPos(ImVec2(0, io.DisplaySize.y - h));
  ImGui::SetNextWindowSize(ImVec2(io.DisplaySize.x, h));
  ImGui::Begin("status", nullptr,
               ImGuiWindowFlags_NoDecoration | ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoSavedSettings);
  // Counted once per mesh revision; the frame time shown changes once a second (and once in
  // 30 frames at most), so the panels stay the same from frame to frame while something is
  // dragged (see drawFrame).
  if (shownFacesRevision_ != session_->liveRevision()) {
    shownFaces_ = session_->live().liveFaceCount();
    shownFacesRevision_ = session_->liveRevision();
  }
  const auto now = Clock::now();
  if (shownFrameMsFrame_ == 0 || (seconds(shownFrameMsAt_, now) > 1.0 && frameCount_ >= shownFrameMsFrame_ + 30)) {
    shownFrameMs_ = lastFrameMs_;
    shownFrameMsAt_ = now;
    shownFrameMsFrame_ = std::max<std::size_t>(1, frameCount_);
  }
  char stats[160];
  std::snprintf(stats, sizeof stats, "%zu faces | frame %3d ms | cut %3d ms |", shownFaces_,
                int(std::lround(shownFrameMs_)), int(std::lround(session_->lastCutMs())));
  ImGui::TextUnformatted(stats);
  ImGui::SameLine();
  ImGui::Text("%s%s", session_->dirty() ? "* " : "", session_->message().c_str());
  ImGui::End();
}

void Viewer::popups() {
  if (!pathPopup_.empty() && !ImGui::IsPopupOpen("path")) {
    ImGui::OpenPopup("path");
    std::string def = pathPopup_ == "export"
                          ? (scenePath_.empty() ? meshFile_.stem().string() : scenePath_.stem().string()) + ".cut.obj"
                          : scenePath_.empty() ? meshFile_.stem().string() + ".scene.json" : scenePath_.string();
    std::snprintf(pathBuffer_, sizeof pathBuffer_, "%s", def.c_str());
  }
  if (ImGui::BeginPopupModal("path", nullptr, ImGuiWindowFlags_AlwaysAutoResize)) {
    ImGui::Text("%s", pathPopup_ == "open" ? "Open scene file" : pathPopup_ == "save" ? "Save scene as" : "Export the cut mesh (.obj or .ply)");
    ImGui::SetNextItemWidth(480);
    const bool enter = ImGui::InputText("##path", pathBuffer_, sizeof pathBuffer_, ImGuiInputTextFlags_EnterReturnsTrue);
    if (ImGui::Button("OK") || enter) {
      const std::filesystem::path path = pathBuffer_;
      if (pathPopup_ == "open") open(path);
      else if (pathPopup_ == "save") save(path);
      else exportMesh(path);
      pathPopup_.clear();
      ImGui::CloseCurrentPopup();
    }
    ImGui::SameLine();
    if (ImGui::Button("Cancel")) {
      pathPopup_.clear();
      ImGui::CloseCurrentPopup();
    }
    ImGui::EndPopup();
  }
  if (closePrompt_ && !ImGui::IsPopupOpen("Unsaved changes")) ImGui::OpenPopup("Unsaved changes");
  if (ImGui::BeginPopupModal("Unsaved changes", nullptr, ImGuiWindowFlags_AlwaysAutoResize)) {
    ImGui::TextUnformatted("The scene has unsaved changes.");
    if (ImGui::Button("Save and quit")) {
      if (scenePath_.empty()) {
        pathPopup_ = "save";
      } else if (save(scenePath_)) {
        quit_ = true;
      }
      closePrompt_ = false;
      ImGui::CloseCurrentPopup();
    }
    ImGui::SameLine();
    if (ImGui::Button("Quit without saving")) {
      quit_ = true;
      closePrompt_ = false;
      ImGui::CloseCurrentPopup();
    }
    ImGui::SameLine();
    if (ImGui::Button("Cancel")) {
      closePrompt_ = false;
      ImGui::CloseCurrentPopup();
    }
    ImGui::EndPopup();
  }
}

}  // namespace

void runViewer(const ViewerOptions& options) {
  // Inputs first: a bad file is reported before any window opens.
  scene::Scene doc;
  std::filesystem::path scenePath;
  surface::Mesh base;
  if (options.input.extension() == ".json") {
    doc = io::readScene(options.input);
    scenePath = options.input;
    const auto meshFile = io::resolveMeshPath(options.input, doc);
    base = io::readMesh(meshFile);
  } else {
    base = io::readMesh(options.input);
    doc.meshPath = std::filesystem::absolute(options.input);
    doc.camera = Camera::framing(base.bounds(), {0, 0, 1}, 1280, 720);
  }
  if (!options.replay.empty()) (void)readReplay(options.replay);  // fail early on a bad script

  GlfwRuntime glfw;
  glfwWindowHint(GLFW_CLIENT_API, GLFW_NO_API);
  glfwWindowHint(GLFW_SCALE_TO_MONITOR, GLFW_TRUE);
  const int w = options.width > 0 ? options.width : doc.camera.width;
  const int h = options.height > 0 ? options.height : doc.camera.height;
  const std::string title = "jianzhi - " + options.input.filename().string();
  GLFWwindow* window = glfwCreateWindow(w, h, title.c_str(), nullptr, nullptr);
  if (!window) throw Error(ErrorCode::GpuError, "cannot open the viewer window: " + glfwError);
  struct WindowGuard {
    GLFWwindow* w;
    ~WindowGuard() { glfwDestroyWindow(w); }
  } guard{window};

  gpu::ContextOptions co = windowContextOptions(window);
  co.validation = options.validation;
  gpu::Context ctx(co);
  {
    // The scene's mesh path as the session keeps it: where it was read from.
    Viewer viewer(options, window, ctx, std::move(doc), scenePath, std::move(base));
    viewer.run();
  }
  if (const std::uint32_t m = ctx.validationMessageCount(); m > 0)
    throw Error(ErrorCode::Internal, std::to_string(m) + " Vulkan validation messages (logged above)");
}

}  // namespace jz::app

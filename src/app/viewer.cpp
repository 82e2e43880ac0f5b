#include "app/viewer.h"

#define GLFW_INCLUDE_VULKAN
#include <GLFW/glfw3.h>
#include <imgui.h>
#include <backends/imgui_impl_vulkan.h>

#include <iostream>
#include <memory>
#include <thread>

#include "app/edit_commands.h"
#include "app/edit_context.h"
#include "app/edit_session.h"
#include "app/editor_panel.h"
#include "app/file_prompts.h"
#include "app/frame_pacing.h"
#include "app/frame_renderer.h"
#include "app/frame_times.h"
#include "app/key_bindings.h"
#include "app/look_background.h"
#include "app/main_menu.h"
#include "app/pattern_menu.h"
#include "app/placement_list.h"
#include "app/replay_driver.h"
#include "app/scene_files.h"
#include "app/scene_meshes.h"
#include "app/screen_picker.h"
#include "app/status_bar.h"
#include "app/stroke_view.h"
#include "app/timeline_panel.h"
#include "app/ui_widgets.h"
#include "app/view_camera.h"
#include "app/viewer_window.h"
#include "app/viewport_tools.h"
#include "app/window_context.h"
#include "app/window_events.h"
#include "app/window_input.h"
#include "core/error.h"
#include "io/atomic_file.h"
#include "io/mesh_io.h"
#include "io/repaired_anchors.h"
#include "io/scene_json.h"
#include "pattern/pattern_registry.h"
#include "render/anchor_resolver.h"
#include "render/look_settings.h"
#include "render/mesh_renderer.h"
#include "render/stroke_resolver.h"

namespace jz::app {
namespace {

// A new document on a mesh opened alone: no placements, a camera that frames it.
scene::Scene documentForMesh(const std::filesystem::path& meshFile, const surface::Mesh& base) {
  scene::Scene doc;
  doc.meshPath = std::filesystem::absolute(meshFile);
  doc.camera = Camera::framing(base.bounds(), {0, 0, 1}, 1280, 720);
  return doc;
}

// The viewer: the parts below wired together. The document and its cut are the edit session's
// (app/edit_session.h); the tools and panels act on it through an EditContext; the frame
// renderer draws it; the picker reads back what was drawn; a replay, when given, stands in for
// the window's input.
class Viewer {
 public:
  Viewer(const ViewerOptions& options, GLFWwindow* window, gpu::Context& ctx, scene::Scene doc,
         std::filesystem::path scenePath, surface::Mesh base);
  ~Viewer();
  void run();
  /// With --repair: how the scene's anchors map back to the mesh file's faces when saving.
  void setFaceRenumbering(std::shared_ptr<const io::FaceRenumbering> r) { files_->setRenumbering(std::move(r)); }

 private:
  [[nodiscard]] bool replaying() const { return replay_ && replaying_; }
  [[nodiscard]] bool busy() const {
    return tools_.busy() || session_->gestureIndex().has_value() || timeline_.playing();
  }
  std::unique_ptr<EditSession> makeSession(scene::Scene doc, surface::Mesh base);
  std::optional<scene::SurfaceAnchor> resolvePixel(const surface::Mesh& base, const Camera& camera,
                                                   const scene::PixelAnchor& px);
  // the loop
  bool frame();
  bool windowClosed();
  void waitForEvents();
  void idle(double seconds);
  InputFrame replayInput();
  void startUiFrame(const InputFrame* replayed);
  void drawFrame(const std::filesystem::path& capture);
  void addFrameTime(Clock::time_point t0, Clock::time_point tWin, Clock::time_point tIn, Clock::time_point tUi,
                    Clock::time_point tUp, Clock::time_point t1, bool gesture);
  void writeOutputs();
  void exportNow(const ReplayDriver::ExportStep& x);
  // commands and panels
  void handleKeys(const InputFrame& in);
  void execute(const CommandCall& c);
  void save();
  void buildUi();
  void followAnimatedCamera();
  void choose(const FilePrompts::Choice& c);
  void open(const std::filesystem::path& path);

  ViewerOptions options_;
  GLFWwindow* window_;
  gpu::Context& ctx_;
  WindowEvents events_;  // what GLFW's callbacks said (no window-system queries per frame)
  std::unique_ptr<SceneFiles> files_;
  std::unique_ptr<FrameRenderer> renderer_;
  std::unique_ptr<render::MeshRenderer> offscreen_;  // pixel anchors of loaded scenes
  std::unique_ptr<EditSession> session_;
  std::unique_ptr<EditContext> edit_;
  std::unique_ptr<ViewCamera> view_;
  std::unique_ptr<SceneMeshes> meshes_;
  LookBackground background_;
  ScreenPicker picker_;
  ViewportTools tools_;
  std::unique_ptr<ReplayDriver> replay_;
  bool replaying_ = false;
  WidgetRects widgets_;
  StatusBar statusBar_;
  Timeline timeline_;
  FilePrompts prompts_;
  FrameTimes frameTimes_;
  double lastFrameMs_ = 0;
  bool lastUiRedrawn_ = true;
  Clock::time_point lastFrame_ = Clock::now();
  bool quit_ = false;
};

Viewer::Viewer(const ViewerOptions& options, GLFWwindow* window, gpu::Context& ctx, scene::Scene doc,
               std::filesystem::path scenePath, surface::Mesh base)
    : options_(options), window_(window), ctx_(ctx),
      picker_([this](render::Frame& f) { renderer_->readPickFrame(f); }),
      frameTimes_(!options.frameTimes.empty()) {
  files_ = std::make_unique<SceneFiles>(std::move(scenePath), doc);
  // Our callbacks first: ImGui's GLFW backend chains to them.
  installWindowEvents(window_, events_);
  renderer_ = std::make_unique<FrameRenderer>(ctx_, window_, events_, options_.movingScale, options_.partialRedraw);
  std::vector<PatternThumbnail> patterns = makePatternThumbnails();
  offscreen_ = std::make_unique<render::MeshRenderer>(ctx_);
  offscreen_->upload(base.toSoup());
  session_ = makeSession(std::move(doc), std::move(base));
  edit_ = std::make_unique<EditContext>(*session_, std::move(patterns));
  edit_->finishGestures = [this] { tools_.finishGestures(*edit_); };
  edit_->resolvePixel = [this](const surface::Mesh& m, const Camera& c, const scene::PixelAnchor& px) {
    return resolvePixel(m, c, px);
  };
  const VkExtent2D e = renderer_->extent();
  view_ = std::make_unique<ViewCamera>(session_->doc().camera, session_->base().bounds());
  view_->resize(int(e.width), int(e.height));
  picker_.setWindowSize(int(e.width), int(e.height));
  meshes_ = std::make_unique<SceneMeshes>(ctx_);
  edit_->choosePattern(pattern::allPatterns().front().id);
  if (!options_.replay.empty()) {
    replay_ = std::make_unique<ReplayDriver>(readReplay(options_.replay),
                                             Vec2(events_.framebufferWidth / 2.0, events_.framebufferHeight / 2.0));
    replaying_ = true;
  }
}

Viewer::~Viewer() {
  vkDeviceWaitIdle(ctx_.device());
  renderer_.reset();
  glfwSetWindowUserPointer(window_, nullptr);
}

std::unique_ptr<EditSession> Viewer::makeSession(scene::Scene doc, surface::Mesh base) {
  auto resolver = [this](const surface::Mesh& m, const Camera& c, const scene::PixelAnchor& px) {
    return resolvePixel(m, c, px);
  };
  auto strokes = [this](const surface::Mesh& m, scene::Scene& sc) { render::resolveStrokes(offscreen_.get(), m, sc); };
  auto session = std::make_unique<EditSession>(std::move(doc), std::move(base), resolver, strokes);
  session->setAsyncPreview(true);
  return session;
}

std::optional<scene::SurfaceAnchor> Viewer::resolvePixel(const surface::Mesh& base, const Camera& camera,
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

void Viewer::run() {
  while (!quit_)
    if (!frame()) break;
  tools_.finishGestures(*edit_);
  writeOutputs();
}

void Viewer::waitForEvents() {
  switch (eventWaitFor(replaying(), events_.wake, busy(), prompts_.open())) {
    case EventWait::Poll: glfwPollEvents(); break;
    case EventWait::Block: glfwWaitEvents(); break;  // idle: no frame until something happens
    case EventWait::Timeout: glfwWaitEventsTimeout(kFrameCapSeconds); break;
  }
}

bool Viewer::windowClosed() {
  if (!glfwWindowShouldClose(window_)) return false;
  glfwSetWindowShouldClose(window_, GLFW_FALSE);
  tools_.finishGestures(*edit_);
  if (!session_->dirty() || (replaying() && options_.exitAfterReplay)) return true;
  prompts_.askToClose();
  events_.wake = 3;
  return false;
}

bool Viewer::frame() {
  const bool gesture = busy();
  waitForEvents();
  if (windowClosed()) return false;
  if (!replaying() && tools_.scaleRotate().wheelPaused(Clock::now())) tools_.endWheelGesture(*edit_);
  if (replaying())
    if (const auto s = replay_->takeIdle()) idle(*s);

  const auto t0 = Clock::now();
  const InputFrame in = replaying() ? replayInput() : liveInput(window_, events_);
  startUiFrame(replaying() ? &in : nullptr);
  timeline_.tick(*edit_, Clock::now());
  if (in.sliderValue) scriptSliderValue(in.sliderValue->label, in.sliderValue->value);
  const auto tWin = Clock::now();
  tools_.handle(*edit_, picker_, *view_, in, ImGui::GetIO().WantCaptureMouse, Clock::now());
  handleKeys(in);
  const auto tIn = Clock::now();
  buildUi();
  clearScriptedSliderValue();
  ImGui::Render();
  followAnimatedCamera();
  const auto tUi = Clock::now();
  session_->pollPreview();  // the newest preview the worker finished
  meshes_->sync(*session_);
  const auto tUp = Clock::now();
  drawFrame(replay_ ? replay_->takeScreenshot() : std::filesystem::path());
  if (replay_)
    if (const auto x = replay_->takeExport()) exportNow(*x);
  events_.wake = std::max(0, events_.wake - 1);
  const auto t1 = Clock::now();
  addFrameTime(t0, tWin, tIn, tUi, tUp, t1, gesture);
  // Frames are capped while something moves (FIFO is not a cap under Xvfb).
  if (const double left = frameCapSleep(seconds(lastFrame_, t1)); !replaying() && left > 0)
    std::this_thread::sleep_for(std::chrono::duration<double>(left));
  lastFrame_ = Clock::now();

  if (replaying() && replay_->done() && !tools_.dragging()) {
    tools_.finishGestures(*edit_);
    replaying_ = false;
    if (options_.exitAfterReplay) return false;
  }
  return true;
}

void Viewer::idle(double secondsToWait) {
  // The live idle path: wait for events, draw nothing (a frame only when woken by input).
  const auto t0 = Clock::now();
  const double c0 = cpuSeconds();
  for (double left = secondsToWait; left > 0; left = secondsToWait - seconds(t0, Clock::now()))
    glfwWaitEventsTimeout(left);
  frameTimes_.addIdle(seconds(t0, Clock::now()), cpuSeconds() - c0);
}

InputFrame Viewer::replayInput() {
  const ReplayDriver::Screen screen{&widgets_, events_.scaleX(), events_.scaleY(), ImGui::GetStyle().GrabMinSize};
  ReplayDriver::Hooks hooks;
  hooks.beforeStep = [this](const ReplayStep& s) {
    // A wheel gesture ends when the script does something else.
    const ScaleRotateTool& w = tools_.scaleRotate();
    if (w.wheelActive() && !(s.kind == ReplayStep::Kind::Wheel && s.mods == w.wheelMods()))
      tools_.endWheelGesture(*edit_);
  };
  // The window manager (or Xvfb) answers with the framebuffer-size callback; the next frames
  // then remake the swapchain and everything sized by it (FrameRenderer::fitWindow).
  hooks.resize = [this](int w, int h) { glfwSetWindowSize(window_, w, h); };
  return replay_->next(screen, hooks);
}

void Viewer::startUiFrame(const InputFrame* replayed) {
  ImGui_ImplVulkan_NewFrame();
  beginImGuiFrame(window_, events_);
  // Scripted input replaces the (absent) real input for ImGui as well.
  if (replayed) feedReplayToImGui(*replayed, events_);
  ImGui::NewFrame();
}

void Viewer::drawFrame(const std::filesystem::path& capture) {
  if (renderer_->fitWindow()) {
    const VkExtent2D e = renderer_->extent();
    view_->resize(int(e.width), int(e.height));
    picker_.setWindowSize(int(e.width), int(e.height));
    picker_.invalidate();
  }
  FrameRequest r;
  r.camera = view_->camera();
  r.editing = session_->gestureIndex().has_value() || tools_.scaleRotate().wheelActive();
  r.moving = r.editing || tools_.cameraDragging();
  r.capture = capture;
  r.look = [this](int heightPx) {
    render::RenderOptions look = render::renderOptionsFor(session_->doc().look, heightPx);
    look.backgroundImage = background_.get(*session_, files_->scenePath());
    return look;
  };
  r.documentLook = &session_->doc().look;
  r.preview = &session_->previewOverlay().soup;
  const DrawnFrame d = renderer_->draw(r, *meshes_);
  if (d.acquired) lastUiRedrawn_ = d.uiRedrawn;
  if (d.pickable) picker_.frameDrawn(d.camera, meshes_->liveRevision());
}

void Viewer::addFrameTime(Clock::time_point t0, Clock::time_point tWin, Clock::time_point tIn,
                          Clock::time_point tUi, Clock::time_point tUp, Clock::time_point t1, bool gesture) {
  lastFrameMs_ = seconds(t0, t1) * 1e3;
  const FrameCosts& c = renderer_->costs();
  FrameTime ft;
  ft.ms = lastFrameMs_;
  ft.gpuMs = c.gpuMs;
  ft.presentMs = c.presentMs;
  ft.inputMs = seconds(t0, tIn) * 1e3;
  ft.windowMs = seconds(t0, tWin) * 1e3;
  ft.uploadMs = seconds(tUi, tUp) * 1e3;
  ft.uiMs = seconds(tIn, tUi) * 1e3;
  ft.acquireMs = c.acquireMs;
  ft.recordMs = c.recordMs;
  ft.lookMs = c.lookMs;
  ft.gesture = gesture;
  ft.uiRedrawn = lastUiRedrawn_;
  frameTimes_.add(ft, t0, cpuSeconds());
}

void Viewer::writeOutputs() {
  // Outputs of a scripted run: a last frame with everything settled, then the files.
  if (!options_.screenshot.empty()) {
    startUiFrame(nullptr);
    buildUi();
    ImGui::Render();
    meshes_->sync(*session_);
    drawFrame(options_.screenshot);
  }
  // Each file written says so, as the screenshot does.
  if (!options_.save.empty()) {
    if (!files_->save(*session_, options_.save)) throw Error(ErrorCode::IoError, session_->message());
    std::cout << "wrote " << options_.save.string() << "\n";
  }
  if (!options_.exportMesh.empty()) {
    files_->exportMesh(*session_, options_.exportMesh);
    if (session_->message().rfind("exported", 0) != 0) throw Error(ErrorCode::IoError, session_->message());
    std::cout << "wrote " << options_.exportMesh.string() << "\n";
  }
  if (!options_.frameTimes.empty())
    io::writeTextAtomically(options_.frameTimes, frameTimes_.json(session_->previewsShown()));
}

void Viewer::exportNow(const ReplayDriver::ExportStep& x) {
  // A replay's "export": the cut as it is in this frame (the live mesh, or afresh as File >
  // Export writes it).
  tools_.finishGestures(*edit_);
  if (x.live) {
    io::writeMesh(x.path, session_->exportMesh());
  } else {
    files_->exportMesh(*session_, x.path);
    if (session_->message().rfind("exported", 0) != 0) throw Error(ErrorCode::IoError, session_->message());
  }
  std::cout << "wrote " << x.path.string() << "\n";
}

// ---------------------------------------------------------------------------------------------
// Commands and panels

void Viewer::handleKeys(const InputFrame& in) {
  if (ImGui::GetIO().WantCaptureKeyboard) return;  // typing into a field
  for (const KeyPress& k : in.keys) execute(commandForKey(k, tools_.stroke().active()));
}

void Viewer::save() {
  edit_->finishGestures();
  if (files_->scenePath().empty())
    prompts_.askPath(PathPrompt::Save);
  else
    files_->save(*session_, files_->scenePath());
}

void Viewer::execute(const CommandCall& c) {
  EditContext& ctx = *edit_;
  switch (c.command) {
    case Command::None: break;
    case Command::Undo: undo(ctx); break;
    case Command::Redo: redo(ctx); break;
    case Command::Save: save(); break;
    case Command::SaveAs: prompts_.askPath(PathPrompt::Save); break;
    case Command::Open: prompts_.askPath(PathPrompt::Open); break;
    case Command::Export: prompts_.askPath(PathPrompt::Export); break;
    case Command::Quit: glfwSetWindowShouldClose(window_, GLFW_TRUE); break;
    case Command::PlayPause: timeline_.playPause(); break;
    case Command::DeleteSelected: removeSelected(ctx); break;
    case Command::FrameAll: view_->frameAll(); break;
    case Command::NamedView: view_->setNamedView(kNamedViews[c.view]); break;
    case Command::SceneCamera: view_->set(session_->doc().camera); break;
    case Command::SetSceneCamera: setSceneCamera(ctx, view_->camera()); break;
    case Command::ToggleMirror: toggleMirror(ctx); break;
    case Command::StartStroke: tools_.stroke().start(ctx); break;
    case Command::FinishStroke: tools_.stroke().finish(ctx); break;
    case Command::CancelStroke: tools_.stroke().cancel(ctx); break;
    case Command::Deselect:
      ctx.selected.reset();
      ctx.pickPartnerFor.reset();
      break;
  }
}

void Viewer::buildUi() {
  // The panels (one function each, app/*_panel.h): the pattern menu, the editor and the
  // placement list on the left, the status bar along the bottom.
  widgets_.clear();
  execute(drawMainMenu(*edit_));
  const ImGuiIO& io = ImGui::GetIO();
  const float top = ImGui::GetFrameHeight();
  const float statusHeight = statusBar_.layout(*session_);  // grows with a long message
  const float width = 330 * io.FontGlobalScale;  // four thumbnails a row beside the scroll bar
  ImGui::SetNextWindowPos(ImVec2(0, top));
  ImGui::SetNextWindowSize(ImVec2(width, io.DisplaySize.y - top - statusHeight));
  ImGui::SetNextWindowBgAlpha(0.92f);
  ImGui::Begin("Patterns", nullptr,
               ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoResize | ImGuiWindowFlags_NoCollapse |
                   ImGuiWindowFlags_NoTitleBar);
  drawPatternMenu(*edit_, widgets_);
  ImGui::Separator();
  drawEditorPanel(*edit_, tools_.stroke(), widgets_);
  ImGui::Separator();
  drawPlacementList(*edit_);
  ImGui::End();
  const float timelineHeight = timeline_.height(*edit_);
  timeline_.draw(*edit_, widgets_, width, io.DisplaySize.y - statusHeight - timelineHeight, io.DisplaySize.x - width);
  statusBar_.draw(*session_, lastFrameMs_, frameTimes_.count(), Clock::now());
  choose(prompts_.draw(*files_, widgets_));
  drawStrokePoints(tools_.stroke(), view_->camera(), events_.scaleX(), events_.scaleY());
}

void Viewer::followAnimatedCamera() {
  // Camera tracks move the view as `jianzhi animate` renders it (the document's own camera,
  // which orients the patterns, stays).
  if (!timeline_.takeTimeChanged() || !timeline_.followCamera()) return;
  for (const auto& t : session_->doc().animation.tracks)
    if (t.placement < 0) {
      view_->set(session_->animatedView());
      return;
    }
}

void Viewer::choose(const FilePrompts::Choice& c) {
  if (c.prompt == PathPrompt::Open)
    open(c.path);
  else if (c.prompt == PathPrompt::Save)
    files_->save(*session_, c.path);
  else if (c.prompt == PathPrompt::Export)
    files_->exportMesh(*session_, c.path);
  if (c.saveAndQuit) {
    if (files_->scenePath().empty())
      prompts_.askPath(PathPrompt::Save);
    else if (files_->save(*session_, files_->scenePath()))
      quit_ = true;
  }
  if (c.quit) quit_ = true;
}

void Viewer::open(const std::filesystem::path& path) {
  try {
    tools_.finishGestures(*edit_);
    // A scene, or a mesh alone (a new document on it, framed as the command line does).
    const bool isScene = path.extension() == ".json";
    scene::Scene doc;
    std::filesystem::path meshFile = path;
    if (isScene) {
      doc = io::readScene(path);
      meshFile = io::resolveMeshPath(path, doc);
    }
    std::shared_ptr<const io::FaceRenumbering> renumbering;
    surface::Mesh base = io::readSceneMesh(meshFile, doc, options_.repair, &renumbering);
    if (!isScene) doc = documentForMesh(meshFile, base);
    offscreen_->upload(base.toSoup());
    session_ = makeSession(std::move(doc), std::move(base));
    edit_->setSession(*session_);
    tools_.stroke().reset();
    timeline_.forget();
    meshes_->forget();  // a new engine: its revisions say nothing about the GPU copy
    statusBar_.forget();
    renderer_->forgetCache();
    files_->opened(isScene ? path : std::filesystem::path(), meshFile);
    files_->setRenumbering(std::move(renumbering));
    const VkExtent2D e = renderer_->extent();
    view_ = std::make_unique<ViewCamera>(session_->doc().camera, session_->base().bounds());
    view_->resize(int(e.width), int(e.height));
    edit_->choosePattern(edit_->next.pattern);
    session_->setMessage("opened " + path.string());
  } catch (const Error& e) {
    if (session_) session_->setMessage(std::string("open failed: ") + e.what());
  }
}

}  // namespace

void runViewer(const ViewerOptions& options) {
  // Inputs first: a bad file is reported before any window opens.
  scene::Scene doc;
  std::filesystem::path scenePath;
  surface::Mesh base;
  std::shared_ptr<const io::FaceRenumbering> renumbering;  // --repair: anchors back to the file's faces
  if (options.input.extension() == ".json") {
    doc = io::readScene(options.input);
    scenePath = options.input;
    base = io::readSceneMesh(io::resolveMeshPath(options.input, doc), doc, options.repair, &renumbering);
  } else {
    base = io::readSceneMesh(options.input, doc, options.repair, &renumbering);  // no anchors yet
    doc = documentForMesh(options.input, base);
  }
  if (!options.replay.empty()) (void)readReplay(options.replay);  // fail early on a bad script

  const int w = options.width > 0 ? options.width : doc.camera.width;
  const int h = options.height > 0 ? options.height : doc.camera.height;
  ViewerWindow window(w, h, "jianzhi - " + options.input.filename().string());
  gpu::ContextOptions co = windowContextOptions(window.get());
  co.validation = options.validation;
  gpu::Context ctx(co);
  {
    Viewer viewer(options, window.get(), ctx, std::move(doc), scenePath, std::move(base));
    viewer.setFaceRenumbering(std::move(renumbering));
    viewer.run();
  }
  if (const std::uint32_t m = ctx.validationMessageCount(); m > 0)
    throw Error(ErrorCode::Internal, std::to_string(m) + " Vulkan validation messages (logged above)");
}

}  // namespace jz::app

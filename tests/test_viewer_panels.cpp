// The viewer's panels and loop parts without a window: the models the panels draw (the
// placement list, the editor's fields from the schema and what an edit does), the key table,
// the replay driver, the frame pacing and times, and the scene files.
#include <gtest/gtest.h>
#include <imgui.h>

#include <fstream>

#include "app/edit_context.h"
#include "app/edit_session.h"
#include "app/editor_fields.h"
#include "app/editor_panel.h"
#include "app/frame_pacing.h"
#include "app/frame_times.h"
#include "app/key_bindings.h"
#include "app/pattern_menu.h"
#include "app/placement_list.h"
#include "app/readout_panel.h"
#include "app/replay_driver.h"
#include "app/scene_files.h"
#include "app/status_bar.h"
#include "core/error.h"
#include "io/mesh_io.h"
#include "io/scene_json.h"
#include "pattern/pattern_registry.h"
#include "surface/primitives.h"
#include "test_support.h"

using namespace jz;

namespace {

// A sheet with placements at surface anchors, cut by the session.
struct Doc {
  std::unique_ptr<app::EditSession> session;
  std::unique_ptr<app::EditContext> ctx;

  explicit Doc(const std::vector<scene::Placement>& placements) {
    surface::Mesh grid = surface::makeGrid(40, 4.0, 0.2);
    scene::Scene doc;
    doc.camera = Camera::framing(grid.bounds(), {0, 0, 1}, 320, 240);
    doc.placements = placements;
    session = std::make_unique<app::EditSession>(doc, std::move(grid), nullptr);
    ctx = std::make_unique<app::EditContext>(*session, app::makePatternThumbnails());
  }
};

scene::Placement circularAt(const surface::Mesh& grid, const Vec3& p, double scale) {
  scene::Placement pl;
  pl.pattern = "circular";
  pl.scale = scale;
  const app::FaceLocator locator(grid);
  pl.anchor.surface = *locator.locate(p);
  return pl;
}

std::vector<scene::Placement> twoCirculars(double secondScale, bool mirrorSecond) {
  const surface::Mesh grid = surface::makeGrid(40, 4.0, 0.2);
  std::vector<scene::Placement> p = {circularAt(grid, {-0.8, 0, 0}, 0.3), circularAt(grid, {0.8, 0.4, 0}, secondScale)};
  if (mirrorSecond) p[1].mirror = scene::MirrorSpec{};
  return p;
}

}  // namespace

TEST(ViewerPanels, ThePlacementListShowsEachPlacementItsMirrorAndWhetherItIsCut) {
  Doc d(twoCirculars(50.0, true));  // the second far too big to cut
  ASSERT_TRUE(d.session->states()[0].cut);
  ASSERT_FALSE(d.session->states()[1].cut);
  d.ctx->selected = 1;
  const auto rows = app::placementRows(*d.ctx);
  ASSERT_EQ(rows.size(), 2u);
  EXPECT_EQ(rows[0].label, "0  circular");
  EXPECT_TRUE(rows[0].cut);
  EXPECT_FALSE(rows[0].selected);
  EXPECT_TRUE(rows[0].why.empty());
  EXPECT_EQ(rows[1].label, "1  circular  + mirror  [preview]");
  EXPECT_FALSE(rows[1].cut);
  EXPECT_TRUE(rows[1].selected);
  EXPECT_EQ(rows[1].why, d.session->states()[1].message);
  EXPECT_FALSE(rows[1].why.empty()) << "hovering says why it is not cut";
  // The menu highlights the selected placement's pattern, else the next one's.
  d.ctx->choosePattern("eye1");
  EXPECT_TRUE(app::menuHighlights(*d.ctx, "eye1"));
  EXPECT_FALSE(app::menuHighlights(*d.ctx, "circular"));
  d.ctx->selected = 0;
  EXPECT_TRUE(app::menuHighlights(*d.ctx, "circular"));
  EXPECT_FALSE(app::menuHighlights(*d.ctx, "eye1"));
}

TEST(ViewerPanels, TheEditorsSlidersComeFromTheParameterSchema) {
  for (const pattern::PatternInfo& info : pattern::allPatterns()) {
    SCOPED_TRACE(info.id);
    scene::Placement p;
    p.pattern = info.id;
    const auto fields = app::paramFields(p, info);
    ASSERT_EQ(fields.size(), info.params.size());
    for (std::size_t k = 0; k < fields.size(); ++k) {
      const pattern::ParamSpec& spec = info.params[k];
      EXPECT_EQ(fields[k].label, spec.name);
      EXPECT_EQ(fields[k].lo, spec.minValue);
      EXPECT_EQ(fields[k].hi, spec.maxValue);
      EXPECT_EQ(fields[k].value, spec.defaultValue) << "no value given: the default";
      EXPECT_EQ(fields[k].integer, spec.integer);
      EXPECT_EQ(fields[k].tooltip, spec.meaning);
      EXPECT_NE(fields[k].format.find(spec.unit.substr(0, spec.unit.find('%'))), std::string::npos);
    }
  }
  // A given value is shown; a value out of range shows the defaults (it cannot be resolved).
  const pattern::PatternInfo& eye = pattern::patternInfo("eye1");
  scene::Placement p;
  p.pattern = "eye1";
  p.params["l_w"] = 0.12;
  auto fields = app::paramFields(p, eye);
  const auto lw = std::find_if(fields.begin(), fields.end(), [](const auto& f) { return f.label == "l_w"; });
  ASSERT_NE(lw, fields.end());
  EXPECT_EQ(lw->value, 0.12);
  app::applyField(p, *lw, 0.2);
  EXPECT_EQ(p.params.at("l_w"), 0.2);
  // Scale about the pattern's default scale (logarithmic), rotation, k; a strip's width.
  const auto placed = app::placementFields(p, 0.5);
  ASSERT_EQ(placed.size(), 3u);
  EXPECT_EQ(placed[0].label, "scale");
  EXPECT_TRUE(placed[0].logarithmic);
  EXPECT_DOUBLE_EQ(placed[0].lo, 0.025);
  EXPECT_DOUBLE_EQ(placed[0].hi, 10.0);
  EXPECT_EQ(placed[1].label, "rotation");
  EXPECT_EQ(placed[2].label, "region k");
  app::applyField(p, placed[1], 42);
  app::applyField(p, placed[2], 2.5);
  EXPECT_EQ(p.rotationDeg, 42);
  EXPECT_EQ(p.region.k, 2.5);
  const app::EditorField w = app::stripWidthField(p, 2.0);
  EXPECT_DOUBLE_EQ(w.value, 0.1) << "unset: 5% of the diagonal";
  EXPECT_DOUBLE_EQ(w.lo, 0.01);
  EXPECT_DOUBLE_EQ(w.hi, 0.6);
  // The mirror planes offered, and back.
  for (int k = 0; k < 4; ++k) EXPECT_EQ(app::mirrorChoice(app::mirrorOfChoice(k)), k);
  scene::MirrorSpec given;
  given.plane = scene::MirrorPlaneKind::Given;
  EXPECT_EQ(app::mirrorChoice(given), -1);
}

TEST(ViewerPanels, AnEditorEditOfTheSelectedPlacementIsOneGestureAndOneUndoStep) {
  Doc d(twoCirculars(0.3, false));
  app::EditContext& ctx = *d.ctx;
  app::StrokeTool stroke;
  ctx.selected = 0;
  const double k0 = d.session->doc().placements[0].region.k;
  // Taken hold of and moved: the placement is a preview while the slider is held...
  app::EditorEdit e;
  e.value = ctx.shownPlacement();
  e.mirror = e.value.mirror;
  e.value.region.k = 2.0;
  e.activated = e.changed = true;
  EXPECT_FALSE(app::applyEditorEdit(ctx, stroke, e));
  EXPECT_EQ(d.session->gestureIndex(), std::optional<std::size_t>(0));
  e.activated = false;
  e.value.region.k = 2.5;
  app::applyEditorEdit(ctx, stroke, e);
  // ...and cut when it is let go.
  e.changed = false;
  e.deactivated = true;
  app::applyEditorEdit(ctx, stroke, e);
  EXPECT_FALSE(d.session->gestureIndex());
  EXPECT_EQ(d.session->doc().placements[0].region.k, 2.5);
  EXPECT_TRUE(d.session->states()[0].cut);
  ASSERT_TRUE(d.session->undo());
  EXPECT_EQ(d.session->doc().placements[0].region.k, k0) << "the whole slider drag is one undo step";
  // A mirror change is an edit of its own.
  e = {};
  e.value = ctx.shownPlacement();
  e.mirror = scene::MirrorSpec{};
  EXPECT_TRUE(app::applyEditorEdit(ctx, stroke, e));
  EXPECT_TRUE(d.session->doc().placements[0].mirror.has_value());
  // With nothing selected the edit is the next placement's; the document stays as it was.
  ctx.selected.reset();
  const std::size_t n = d.session->doc().placements.size();
  e = {};
  e.value = ctx.shownPlacement();
  e.value.scale = 0.77;
  e.changed = e.deactivated = true;
  app::applyEditorEdit(ctx, stroke, e);
  EXPECT_EQ(ctx.next.scale, 0.77);
  EXPECT_EQ(d.session->doc().placements.size(), n);
  EXPECT_FALSE(d.session->gestureIndex());
}

// Dear ImGui without a backend: a context, a display size and a font atlas are all a frame
// needs, so the panels draw here as they do in the window.
struct HeadlessImGui {
  HeadlessImGui() {
    ImGui::CreateContext();
    ImGuiIO& io = ImGui::GetIO();
    io.IniFilename = nullptr;
    io.DisplaySize = ImVec2(1280, 720);
    unsigned char* pixels = nullptr;
    int w = 0, h = 0;
    io.Fonts->GetTexDataAsRGBA32(&pixels, &w, &h);
  }
  ~HeadlessImGui() { ImGui::DestroyContext(); }
  template <typename F>
  void frame(F&& draw) {
    ImGui::NewFrame();
    ImGui::SetNextWindowPos(ImVec2(0, 20));
    ImGui::SetNextWindowSize(ImVec2(300, 680));
    ImGui::Begin("Patterns");
    draw();
    ImGui::End();
    ImGui::Render();
  }
};

TEST(ViewerPanels, ThePanelsDrawWithoutAWindowAndRecordEveryWidgetAReplayClicks) {
  HeadlessImGui ui;
  Doc d(twoCirculars(0.3, false));
  app::StrokeTool stroke;
  app::WidgetRects rects;
  d.ctx->selected = 0;
  ui.frame([&] {
    app::drawPatternMenu(*d.ctx, rects);
    app::drawEditorPanel(*d.ctx, stroke, rects);
  });
  const pattern::PatternInfo& info = pattern::patternInfo("circular");
  std::vector<std::string> labels = {"scale", "rotation", "region k", "mirror"};
  // The pattern's own parameters; check and min_width wait under the closed "manufacturability
  // check" header.
  for (const auto& spec : info.params)
    if (spec.name != "check" && spec.name != "min_width") labels.push_back(spec.name);
  for (const auto& t : d.ctx->patterns())
    if (t.id != "triangle") labels.push_back(t.id);  // the last row is scrolled to
  for (const std::string& label : labels) {
    SCOPED_TRACE(label);
    const auto it = rects.find(label);
    ASSERT_NE(it, rects.end());
    EXPECT_GT(it->second.frameWidth, 0);
    EXPECT_GT(it->second.height, 0);
  }
  EXPECT_EQ(rects.at("scale").logarithmic, true);
  EXPECT_DOUBLE_EQ(rects.at("region k").lo, 1.0);
  EXPECT_EQ(rects.count("draw region"), 0u) << "a selected placement's region is not drawn again";
  EXPECT_EQ(rects.count("plane auto"), 0u) << "no mirror planes for an unmirrored placement";
  // The next placement of a drawn pattern offers the button that starts drawing its region.
  d.ctx->choosePattern("crescent-region");
  rects.clear();
  ui.frame([&] { app::drawEditorPanel(*d.ctx, stroke, rects); });
  EXPECT_EQ(rects.count("draw region"), 1u);
  EXPECT_EQ(d.session->doc().placements.size(), 2u) << "drawing the panels edits nothing";
}

TEST(ViewerPanels, ReadoutsAndTheStatusLineSayWhatTheyMeasure) {
  app::Readout r;
  r.regionFaces = 57;
  r.k = 1.5;
  r.distortion.maxAngle = 1.015;
  r.distortion.meanAngle = 1.009;
  r.distortion.minArea = 0.991;
  r.distortion.maxArea = 1.019;
  r.regionShare = 0.026;
  auto lines = app::readoutLines(r, true);
  ASSERT_EQ(lines.size(), 4u);
  EXPECT_EQ(lines[0].text, "region: 57 faces, k = 1.50");
  EXPECT_EQ(lines[1].text, "angle s1/s2: max 1.015, mean 1.009");
  EXPECT_EQ(lines[2].text, "area s1*s2: 0.991 .. 1.019");
  EXPECT_EQ(lines[3].text, "region covers 2.6% of the model");
  r.regionShare = 0.4;
  lines = app::readoutLines(r, true);
  ASSERT_EQ(lines.size(), 5u);
  EXPECT_EQ(lines[4].tone, app::ReadoutLine::Tone::Warning);
  EXPECT_EQ(lines[4].text, "warning: more than 25% of the model");
  EXPECT_EQ(app::readoutLines(r, false).size(), 4u) << "a draft is not warned about";
  EXPECT_EQ(app::statusStats(6337, 47.6, 29.2), "6337 faces | frame  48 ms | cut  29 ms |");
}

TEST(ViewerParts, KeysNameTheViewersCommands) {
  using app::Command;
  auto cmd = [](int key, int mods = 0, bool drawing = false) { return app::commandForKey({key, mods}, drawing).command; };
  EXPECT_EQ(cmd('z', app::kModCtrl), Command::Undo);
  EXPECT_EQ(cmd('z', app::kModCtrl | app::kModShift), Command::Redo);
  EXPECT_EQ(cmd('y', app::kModCtrl), Command::Redo);
  EXPECT_EQ(cmd('s', app::kModCtrl), Command::Save);
  EXPECT_EQ(cmd('z'), Command::None);
  EXPECT_EQ(cmd(app::kKeyDelete), Command::DeleteSelected);
  EXPECT_EQ(cmd(app::kKeyBackspace), Command::DeleteSelected);
  EXPECT_EQ(cmd('f'), Command::FrameAll);
  EXPECT_EQ(cmd(app::kKeyHome), Command::FrameAll);
  const app::CommandCall top = app::commandForKey({'5', 0}, false);
  EXPECT_EQ(top.command, Command::NamedView);
  EXPECT_STREQ(app::kNamedViews[top.view], "top");
  EXPECT_EQ(cmd('5', app::kModCtrl), Command::None);
  EXPECT_EQ(cmd('0'), Command::SceneCamera);
  EXPECT_EQ(cmd('c', app::kModShift), Command::SetSceneCamera);
  EXPECT_EQ(cmd('c'), Command::None);
  EXPECT_EQ(cmd('m'), Command::ToggleMirror);
  EXPECT_EQ(cmd('d'), Command::StartStroke);
  EXPECT_EQ(cmd(app::kKeyEnter), Command::None);
  EXPECT_EQ(cmd(app::kKeyEnter, 0, true), Command::FinishStroke);
  EXPECT_EQ(cmd(app::kKeyEscape, 0, true), Command::CancelStroke);
  EXPECT_EQ(cmd(app::kKeyEscape), Command::Deselect);
}

TEST(ViewerParts, TheReplayDriverClicksWidgetsWhereThePanelsDrewThem) {
  const auto steps = app::parseReplay(R"({"events": [
      {"type": "wait", "frames": 2},
      {"type": "slider", "label": "scale", "value": 1.0},
      {"type": "idle", "seconds": 0.5},
      {"type": "key", "key": "z", "mods": ["ctrl"]},
      {"type": "screenshot", "path": "mid.png"},
      {"type": "button", "label": "nowhere"}]})", "t.json");
  app::ReplayDriver driver(steps, {100, 50});
  app::WidgetRects rects;
  rects["scale"] = {Vec2(10, 200), 180, 20, 0.1, 10.0, true};  // logarithmic 0.1 .. 10
  const app::ReplayDriver::Screen screen{&rects, 2.0, 2.0, 10.0};  // HiDPI: 2 pixels a coordinate
  int before = 0;
  app::ReplayDriver::Hooks hooks;
  hooks.beforeStep = [&](const app::ReplayStep&) { ++before; };
  // wait 2: this frame and the next hold the cursor where it was.
  app::InputFrame in = driver.next(screen, hooks);
  EXPECT_EQ(in.mouse, Vec2(100, 50));
  in = driver.next(screen, hooks);
  EXPECT_EQ(in.mouse, Vec2(100, 50));
  // The slider: to the grab's place for 1.0 (the middle of a log range), press, release.
  in = driver.next(screen, hooks);
  const Vec2 want = Vec2(10 + 2 + 5 + 0.5 * (180 - 4 - 10), 210) * 2.0;
  EXPECT_NEAR(in.mouse.x, want.x, 1e-9);
  EXPECT_NEAR(in.mouse.y, want.y, 1e-9);
  EXPECT_FALSE(in.down[0]);
  EXPECT_TRUE(driver.next(screen, hooks).down[0]);
  EXPECT_FALSE(driver.next(screen, hooks).down[0]);
  EXPECT_EQ(app::sliderClickPoint(rects["scale"], 1e6, 10).x, 10 + 2 + 5 + 166) << "clamped to the end";
  // idle is the viewer's to do.
  ASSERT_EQ(driver.takeIdle(), std::optional<double>(0.5));
  EXPECT_FALSE(driver.takeIdle());
  in = driver.next(screen, hooks);
  ASSERT_EQ(in.keys.size(), 1u);
  EXPECT_EQ(in.keys[0].key, 'z');
  EXPECT_EQ(in.keys[0].mods, app::kModCtrl);
  EXPECT_TRUE(driver.next(screen, hooks).keys.empty()) << "a key is pressed once";
  EXPECT_EQ(driver.takeScreenshot(), "mid.png");
  EXPECT_TRUE(driver.takeScreenshot().empty());
  EXPECT_THROW(driver.next(screen, hooks), Error) << "no widget labelled 'nowhere'";
  EXPECT_TRUE(driver.done());
  EXPECT_EQ(before, 8) << "every step taken passes the hook (idle is taken apart)";
  EXPECT_EQ(app::keyFromName("delete"), app::kKeyDelete);
  EXPECT_EQ(app::keyFromName("7"), '7');
  EXPECT_THROW((void)app::keyFromName("hyper"), Error);
}

TEST(ViewerParts, FramesAreDrawnWhenSomethingHappensAndTimedForFrameTimes) {
  using app::EventWait;
  EXPECT_EQ(app::eventWaitFor(true, 0, false, false), EventWait::Poll) << "a replay draws one frame a step";
  EXPECT_EQ(app::eventWaitFor(false, 0, false, false), EventWait::Block) << "idle: no frames";
  EXPECT_EQ(app::eventWaitFor(false, 0, true, false), EventWait::Poll);
  EXPECT_EQ(app::eventWaitFor(false, 2, false, false), EventWait::Timeout);
  EXPECT_EQ(app::eventWaitFor(false, 0, false, true), EventWait::Timeout) << "a prompt is drawn";
  EXPECT_NEAR(app::frameCapSleep(0.010), 1.0 / 60 - 0.010, 1e-12);
  EXPECT_EQ(app::frameCapSleep(0.05), 0.0);

  app::FrameTimes times(true);
  const auto t0 = app::Clock::now();
  app::FrameTime f;
  f.ms = 12;
  times.add(f, t0, 1.0);
  times.add(f, t0 + std::chrono::milliseconds(20), 1.005);
  ASSERT_EQ(times.frames().size(), 2u);
  EXPECT_NEAR(times.frames()[0].intervalMs, 20.0, 1e-6);
  EXPECT_NEAR(times.frames()[0].cpuMs, 5.0, 1e-6);
  EXPECT_EQ(times.frames()[1].intervalMs, 0.0) << "the last frame's interval is still open";
  const std::string json = times.json(7);
  EXPECT_NE(json.find("\"previews\": 7"), std::string::npos) << json;
  EXPECT_NE(json.find("\"interval_ms\": 20.0"), std::string::npos) << json;
  app::FrameTimes counted(false);
  counted.add(f, t0, 0);
  EXPECT_EQ(counted.count(), 1u);
  EXPECT_TRUE(counted.frames().empty()) << "kept only when a file asks for them";

  // The status bar's frame time: the first, then at most once a second and 30 frames.
  app::ShownFrameTime shown;
  EXPECT_EQ(shown.update(40, 0, t0), 40);
  EXPECT_EQ(shown.update(10, 100, t0 + std::chrono::milliseconds(500)), 40);
  EXPECT_EQ(shown.update(10, 10, t0 + std::chrono::seconds(2)), 40) << "fewer than 30 frames";
  EXPECT_EQ(shown.update(10, 40, t0 + std::chrono::seconds(2)), 10);
}

TEST(ViewerParts, SceneFilesKeepTheMeshFoundAndNeverWriteOverIt) {
  const auto dir = test::freshTempDir("viewer-files");
  std::filesystem::create_directories(dir / "a");
  std::filesystem::create_directories(dir / "b");
  surface::Mesh grid = surface::makeGrid(8, 2.0);
  io::writeMesh(dir / "a" / "sheet.obj", grid);
  scene::Scene doc;
  doc.meshPath = "sheet.obj";
  doc.camera = Camera::framing(grid.bounds(), {0, 0, 1}, 320, 240);
  io::writeScene(dir / "a" / "s.json", doc);
  app::EditSession session(doc, std::move(grid), nullptr);
  app::SceneFiles files(dir / "a" / "s.json", doc);
  EXPECT_TRUE(std::filesystem::equivalent(files.meshFile(), dir / "a" / "sheet.obj"));
  EXPECT_EQ(files.suggestedPath(app::PathPrompt::Export), "s.cut.obj");
  EXPECT_EQ(files.suggestedPath(app::PathPrompt::Save), (dir / "a" / "s.json").string());
  // Into its own folder the mesh path stays relative; elsewhere it becomes absolute.
  ASSERT_TRUE(files.save(session, dir / "a" / "t.json"));
  EXPECT_EQ(io::readScene(dir / "a" / "t.json").meshPath, "sheet.obj");
  ASSERT_TRUE(files.save(session, dir / "b" / "u.json"));
  const scene::Scene u = io::readScene(dir / "b" / "u.json");
  EXPECT_TRUE(u.meshPath.is_absolute());
  EXPECT_TRUE(std::filesystem::equivalent(io::resolveMeshPath(dir / "b" / "u.json", u), dir / "a" / "sheet.obj"));
  EXPECT_FALSE(session.dirty());
  // Never over the mesh: refused, said, and the mesh is as it was.
  const auto size = std::filesystem::file_size(dir / "a" / "sheet.obj");
  EXPECT_FALSE(files.save(session, dir / "a" / "sheet.obj"));
  EXPECT_NE(session.message().find("refusing to write the scene over the mesh"), std::string::npos);
  files.exportMesh(session, dir / "a" / "sheet.obj");
  EXPECT_NE(session.message().find("refusing to overwrite the base mesh"), std::string::npos);
  EXPECT_EQ(std::filesystem::file_size(dir / "a" / "sheet.obj"), size);
  files.exportMesh(session, dir / "b" / "cut.obj");
  EXPECT_EQ(session.message(), "exported " + (dir / "b" / "cut.obj").string());
  // A mesh opened alone: the first save names the scene's file.
  app::SceneFiles alone({}, u);
  EXPECT_EQ(alone.suggestedPath(app::PathPrompt::Save), "sheet.scene.json");
  ASSERT_TRUE(alone.save(session, dir / "b" / "v.json"));
  EXPECT_EQ(alone.scenePath(), dir / "b" / "v.json");
}

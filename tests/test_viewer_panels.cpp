// The viewer's panels and loop parts without a window: the models the panels draw (the
// placement list, the editor's fields from the schema and what an edit does), the key table,
// the replay driver, the frame pacing and times, and the scene files.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <random>
#include <set>

#include "app/edit_context.h"
#include "app/edit_session.h"
#include "app/editor_fields.h"
#include "app/editor_panel.h"
#include "app/frame_pacing.h"
#include "app/headless_imgui.h"
#include "app/frame_times.h"
#include "app/key_bindings.h"
#include "app/pattern_menu.h"
#include "app/param_ranges.h"
#include "app/placement_list.h"
#include "app/readout_panel.h"
#include "app/replay_driver.h"
#include "app/scene_files.h"
#include "app/status_bar.h"
#include "app/text_wrap.h"
#include "core/error.h"
#include "io/mesh_io.h"
#include "io/scene_json.h"
#include "pattern/pattern_registry.h"
#include "scene/place_pattern.h"
#include "scene/validate.h"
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
  EXPECT_EQ(rows[1].label, "1  circular  + mirror  [not cut]");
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
      EXPECT_EQ(fields[k].tooltip.substr(0, spec.meaning.size()), spec.meaning);
      if (app::isPatternLength(spec.unit))
        EXPECT_EQ(fields[k].unit, "pattern units");
      else if (const auto names = app::valueNames(spec); !names.empty())
        EXPECT_EQ(app::shownText(fields[k], fields[k].value),
                  std::to_string(int(fields[k].value)) + " " + names.at(int(fields[k].value)))
            << "a choice shows its value's name";
      else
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
  for (const scene::RegionMode drawn : {scene::RegionMode::Strip, scene::RegionMode::Boundary}) {
    scene::Placement q = p;
    q.region.mode = drawn;
    const auto fields = app::placementFields(q, 0.5);
    EXPECT_TRUE(std::none_of(fields.begin(), fields.end(), [](const auto& f) { return f.label == "region k"; }))
        << scene::toString(drawn) << ": k does not size a drawn region, no slider offers it";
  }
  app::applyField(p, placed[1], 42);
  app::applyField(p, placed[2], 2.5);
  EXPECT_EQ(p.rotationDeg, 42);
  EXPECT_EQ(p.region.k, 2.5);
  const app::EditorField w = app::stripWidthField(p, 2.0);
  EXPECT_DOUBLE_EQ(w.value, 0.1) << "unset: 5% of the diagonal";
  EXPECT_DOUBLE_EQ(w.lo, 0.01);
  EXPECT_DOUBLE_EQ(w.hi, 0.6);
  // The mirror planes offered, and back.
  for (int k = 0; k < app::kMirrorChoiceCount; ++k) EXPECT_EQ(app::mirrorChoice(app::mirrorOfChoice(k)), k);
  scene::MirrorSpec given;
  given.plane = scene::MirrorPlaneKind::Given;
  EXPECT_EQ(app::mirrorChoice(given), 4);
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

using app::HeadlessImGui;  // the panels draw here as they do in the window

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
  std::vector<std::string> labels = {"scale", "rotation", "region k", "mirror", "manufacturability check"};
  // The pattern's own parameters; check and min_width wait under the closed "manufacturability
  // check" header (recorded: a replay opens it).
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

// The menu shows each pattern's whole id under its picture, wrapped at its hyphens where it
// does not fit: crescent-bars, crescent-region and free-line read whole and apart.
TEST(ViewerPanels, TheMenuShowsWholePatternIdsThatTellThemApart) {
  HeadlessImGui ui;
  ui.frame([] {});  // a frame: the font is loaded
  ui.frame([&] {
    const float width = app::menuCellWidth() + 8;
    auto measure = [](const std::string& s) { return HeadlessImGui::textWidth(s); };
    std::set<std::string> shown;
    for (const pattern::PatternInfo& info : pattern::allPatterns()) {
      SCOPED_TRACE(info.id);
      const auto lines = app::menuLabelLines(info.id, width, measure);
      std::string joined;
      for (const std::string& l : lines) {
        joined += l;
        EXPECT_LE(measure(l), width) << l;
      }
      EXPECT_EQ(joined, info.id) << "nothing of the id is cut off";
      std::string label;
      for (const std::string& l : lines) label += l + "\n";
      EXPECT_TRUE(shown.insert(label).second) << "two patterns look the same in the menu";
    }
    EXPECT_EQ(app::menuLabelLines("crescent-bars", width, measure), (std::vector<std::string>{"crescent-", "bars"}));
    EXPECT_EQ(app::menuLabelLines("free-line", width, measure), std::vector<std::string>{"free-line"});
    // Narrower than a part: broken between letters, still whole.
    EXPECT_EQ(app::menuLabelLines("crescent-region", measure("cres"), measure),
              (std::vector<std::string>{"cres", "cent", "-", "regi", "on"}));
  });
}

// The editor's lengths are the pattern's (model units at scale 1): they say so, and show
// what the model gets at the placement's scale.
TEST(ViewerPanels, LengthsAreLabelledInTheUnitTheyAreIn) {
  scene::Placement p;
  p.pattern = "eye1";
  p.scale = 0.05;
  const auto fields = app::paramFields(p, pattern::patternInfo("eye1"));
  const auto lw = std::find_if(fields.begin(), fields.end(), [](const auto& f) { return f.label == "l_w"; });
  ASSERT_NE(lw, fields.end());
  EXPECT_EQ(lw->unit, "pattern units");
  EXPECT_EQ(app::shownText(*lw, lw->value), "0.080 (model 0.004)");
  EXPECT_NE(lw->tooltip.find("x scale 0.05 = 0.004 model units"), std::string::npos) << lw->tooltip;
  EXPECT_EQ(lw->format.find("model units"), std::string::npos) << "a pattern length is not labelled model units";
  // Not lengths: their own unit.
  p.pattern = "nose";
  const auto nose = app::paramFields(p, pattern::patternInfo("nose"));
  const auto camber = std::find_if(nose.begin(), nose.end(), [](const auto& f) { return f.label == "camber"; });
  ASSERT_NE(camber, nose.end());
  EXPECT_EQ(camber->unit, "ratio");
  EXPECT_EQ(app::shownText(*camber, 0.3), "0.300 ratio");
  // A choice shows the name its meaning gives the value, not "2 count".
  const pattern::ParamSpec& checkSpec = *pattern::findParam(pattern::patternInfo("nose"), "check");
  EXPECT_EQ(app::valueNames(checkSpec), (std::map<int, std::string>{{0, "off"}, {1, "warn"}, {2, "refuse"}}));
  const auto check = std::find_if(nose.begin(), nose.end(), [](const auto& f) { return f.label == "check"; });
  ASSERT_NE(check, nose.end());
  EXPECT_EQ(app::shownText(*check, check->value), "2 refuse");
  p.params["check"] = 1;
  const auto warned = app::paramFields(p, pattern::patternInfo("nose"));
  const auto warn = std::find_if(warned.begin(), warned.end(), [](const auto& f) { return f.label == "check"; });
  EXPECT_EQ(app::shownText(*warn, warn->value), "1 warn");
  p.params.erase("check");
  // A count whose meaning names some values only stays a count.
  const auto circular = app::paramFields(p, pattern::patternInfo("circular"));
  const auto n = std::find_if(circular.begin(), circular.end(), [](const auto& f) { return f.label == "n"; });
  ASSERT_NE(n, circular.end());
  EXPECT_EQ(app::shownText(*n, n->value), std::to_string(int(n->value)) + " count");
  const auto placed = app::placementFields(p, 0.05);
  EXPECT_EQ(placed[0].unit, "model units per pattern unit");
  EXPECT_EQ(app::stripWidthField(p, 2.0).unit, "model units");
}

// A placement being dragged is a preview, not a failure: the editor and the list say so.
TEST(ViewerPanels, ADraggedPlacementIsAPreviewNotAFailure) {
  Doc d(twoCirculars(0.3, false));
  app::EditSession& s = *d.session;
  d.ctx->selected = 1;
  ASSERT_TRUE(s.states()[1].cut);
  EXPECT_EQ(app::placementStatus(s, 1).text, "cut");
  s.beginGesture(1);
  scene::Placement moved = s.shown(1);
  moved.rotationDeg = 30;
  s.updateGesture(moved);
  const app::ReadoutLine st = app::placementStatus(s, 1);
  EXPECT_EQ(st.tone, app::ReadoutLine::Tone::Preview);
  EXPECT_EQ(st.text.rfind("preview", 0), 0u) << st.text;
  EXPECT_EQ(st.text.find("not cut"), std::string::npos) << st.text;
  auto rows = app::placementRows(*d.ctx);
  EXPECT_EQ(rows[1].label, "1  circular  [editing]");
  EXPECT_TRUE(rows[1].why.empty());
  s.endGesture();
  EXPECT_EQ(app::placementStatus(s, 1).tone, app::ReadoutLine::Tone::Good);
  // A placement that cannot be cut says why, in full, after "not cut".
  s.beginGesture(1);
  moved.scale = 50;
  s.updateGesture(moved);
  s.endGesture();
  ASSERT_FALSE(s.states()[1].cut);
  const app::ReadoutLine failed = app::placementStatus(s, 1);
  EXPECT_EQ(failed.tone, app::ReadoutLine::Tone::Failure);
  EXPECT_EQ(failed.text, "not cut: " + s.states()[1].message);
  EXPECT_GT(s.states()[1].message.size(), 20u);
  EXPECT_NE(s.message().find(s.states()[1].message), std::string::npos) << "the status line has the whole reason";
  rows = app::placementRows(*d.ctx);
  EXPECT_EQ(rows[1].label, "1  circular  [not cut]");
  // It was refused before its pattern was laid out (too large for the model): the session
  // knows, so its failed overlay does not lay it out again (a circle: nothing drawn), while
  // the placement that is cut was laid out.
  EXPECT_FALSE(s.states()[1].laidOut);
  EXPECT_TRUE(s.states()[0].laidOut);
  EXPECT_TRUE(s.failedOverlay().soup.triangles.empty());
}

// The status line is shown whole: wrapped at spaces (a word too long at letters), and when it
// needs more than the bar's lines, cut with "..." (hovering shows all of it).
TEST(ViewerPanels, TheStatusLineWrapsAndLosesNothing) {
  auto measure = [](const std::string& s) { return 7.0f * float(s.size()); };
  const std::string msg =
      "placement 0 (eye1) is not cut: pattern 'eye1' does not fit its surface region even at k = 5.0625: its chart "
      "folds over (1 flipped triangles); see /a/very/long/path/without/any/spaces/in/it/at/all/scene.json";
  const auto lines = app::wrapText(msg, 140, measure);
  ASSERT_GT(lines.size(), 5u);
  std::string joined, original;
  for (const auto& l : lines) {
    EXPECT_LE(measure(l), 140.0f) << l;
    joined += l;
  }
  for (char c : msg)
    if (c != ' ') original += c;
  joined.erase(std::remove(joined.begin(), joined.end(), ' '), joined.end());
  EXPECT_EQ(joined, original) << "every letter is shown";
  const auto bar = app::statusLines(msg, 140, 3, measure);
  ASSERT_EQ(bar.lines.size(), 3u);
  EXPECT_TRUE(bar.clipped);
  EXPECT_EQ(bar.lines.back().substr(bar.lines.back().size() - 3), "...");
  EXPECT_FALSE(app::statusLines("ready", 140, 3, measure).clipped);
}

// The readout of a cut: the figures `jianzhi apply` reports (hole over pattern area, local
// scale, reach, chart) and, for a cut made anyway with params.check = 1, its warnings; a
// region over a quarter of the model is warned about.
TEST(ViewerPanels, TheReadoutOfACutHasItsFiguresAndWarnings) {
  // circular with fat crescents overlaps (the manufacturability check's finding), cut anyway.
  std::vector<scene::Placement> p = twoCirculars(0.3, false);
  p[0].params = {{"l_w", 0.3}, {"check", 1}};
  Doc d(p);
  const app::PlacementState st = d.session->states()[0];
  ASSERT_TRUE(st.cut) << st.message;
  ASSERT_FALSE(st.report.warnings.empty());
  const auto lines = app::reportLines(st.report, p[0].region);
  auto has = [&](const std::string& text, app::ReadoutLine::Tone tone) {
    for (const auto& l : lines)
      if (l.text.find(text) != std::string::npos && l.tone == tone) return true;
    return false;
  };
  char buf[64];
  std::snprintf(buf, sizeof buf, "hole %.3g x pattern area", st.report.areaRatio);
  EXPECT_TRUE(has(buf, app::ReadoutLine::Tone::Plain));
  std::snprintf(buf, sizeof buf, "local scale %.3g .. %.3g", st.report.minScale, st.report.maxScale);
  EXPECT_TRUE(has(buf, app::ReadoutLine::Tone::Plain));
  EXPECT_TRUE(has("pattern radii, chart " + st.report.chartMethod, app::ReadoutLine::Tone::Plain));
  EXPECT_TRUE(has(st.report.warnings.front() + " (cut anyway: params.check = 1)", app::ReadoutLine::Tone::Warning));
  EXPECT_GT(st.report.areaRatio, 0.5);
  // The same placement as an edit: the status line says it was cut with a warning.
  scene::Scene next = d.session->doc();
  next.placements.push_back(circularAt(surface::makeGrid(40, 4.0, 0.2), {0.9, -1.1, 0}, 0.3));
  next.placements.back().params = p[0].params;
  d.session->commit(next, "placed");
  ASSERT_TRUE(d.session->states()[2].cut) << d.session->states()[2].message;
  ASSERT_FALSE(d.session->states()[2].report.warnings.empty());
  EXPECT_NE(d.session->message().find("warning: placement 2: " + d.session->states()[2].report.warnings.front()),
            std::string::npos)
      << d.session->message();
  EXPECT_EQ(d.session->message().find("warning: placement 0"), std::string::npos) << "only what this edit cut";
  // A region over a quarter of the model.
  scene::PlaceReport big = st.report;
  big.warnings.clear();
  big.regionShare = 0.4;
  const auto wide = app::reportLines(big, p[0].region);
  EXPECT_EQ(wide.back().tone, app::ReadoutLine::Tone::Warning);
  EXPECT_NE(wide.back().text.find("covers 40% of the model's surface"), std::string::npos) << wide.back().text;
  // A drawn region says what it is, as apply does, and has no reach in pattern radii (its
  // pattern follows the region): not "k = 1" and "reach 0" of a circle it is not.
  std::snprintf(buf, sizeof buf, "(k = %.3g)", st.report.k);
  EXPECT_NE(lines[0].text.find(buf), std::string::npos) << lines[0].text;
  scene::RegionSpec strip;
  strip.mode = scene::RegionMode::Strip;
  strip.width = 0.07;
  big.k = 1;
  const auto along = app::reportLines(big, strip);
  EXPECT_NE(along[0].text.find("faces (strip 0.07 wide)"), std::string::npos) << along[0].text;
  for (const auto& l : along) EXPECT_EQ(l.text.find("reach"), std::string::npos) << l.text;
  EXPECT_EQ(along[3].text, "chart " + big.chartMethod);
  scene::RegionSpec inside;
  inside.mode = scene::RegionMode::Boundary;
  EXPECT_NE(app::reportLines(big, inside)[0].text.find("faces (inside the drawn boundary)"), std::string::npos);
  app::Readout drawn;
  drawn.regionFaces = 12;
  drawn.k = 1;
  EXPECT_EQ(app::readoutLines(drawn, false, inside)[0].text, "region: 12 faces, inside the drawn boundary");
  // One loop in the singular, as apply says it.
  big.patternLoops = 1;
  EXPECT_EQ(app::reportLines(big, inside)[0].text.rfind("1 loop cut, region ", 0), 0u) << app::reportLines(big, inside)[0].text;
  big.patternLoops = 3;
  EXPECT_EQ(app::reportLines(big, inside)[0].text.rfind("3 loops cut, region ", 0), 0u) << app::reportLines(big, inside)[0].text;
}

// A slider never offers a value the pattern refuses for its parameters alone: each slider's
// range, sampled, builds (every pattern, at its defaults and at parameter sets drawn from the
// schema's ranges), and where the others refuse part of the schema's range it is left out.
TEST(ViewerPanels, SlidersOfferOnlyValuesThePatternAccepts) {
  std::mt19937 rng(7);
  int limited = 0, probed = 0;
  for (const pattern::PatternInfo& info : pattern::allPatterns()) {
    for (int set = 0; set < 3; ++set) {
      scene::Placement p;
      p.pattern = info.id;
      p.scale = set == 2 ? 0.2 : 1.0;
      if (set > 0)
        for (const auto& spec : info.params) {
          if (spec.name == "check") continue;
          double v = std::uniform_real_distribution<double>(spec.minValue, spec.maxValue)(rng);
          if (spec.integer) v = std::round(v);
          p.params[spec.name] = v;
        }
      const app::AcceptedRanges accepted = app::acceptedRanges(p);
      for (const app::EditorField& f : app::paramFields(p, info, &accepted)) {
        SCOPED_TRACE(info.id + " set " + std::to_string(set) + " " + f.label);
        if (f.refused) continue;  // the value as it is refused: no range holds it
        limited += f.limited;
        const int n = f.integer ? int(f.hi - f.lo) + 1 : 7;
        for (int k = 0; k < n && k < 60; ++k) {
          const double v = f.integer ? f.lo + k : std::lerp(f.lo, f.hi, double(k) / (n - 1));
          scene::Placement q = p;
          app::applyField(q, f, v);
          pattern::PatternInput in = scene::patternInputFor(scene::validate(q));
          std::vector<std::string> warnings;
          in.warnings = &warnings;
          EXPECT_NO_THROW((void)pattern::buildPattern(q.pattern, in)) << f.label << " = " << v;
          ++probed;
        }
      }
    }
  }
  EXPECT_GT(probed, 500);
  EXPECT_GT(limited, 5) << "the ranges offered are narrower than the schema's where the others refuse values";
  // The eye with fat crescents: the schema's least w_e is refused, the slider starts above it.
  scene::Placement eye;
  eye.pattern = "eye1";
  eye.params = {{"l_w", 0.25}, {"w_e", 1.0}};
  const app::AcceptedRanges accepted = app::acceptedRanges(eye);
  const auto fields = app::paramFields(eye, pattern::patternInfo("eye1"), &accepted);
  const auto we = std::find_if(fields.begin(), fields.end(), [](const auto& f) { return f.label == "w_e"; });
  ASSERT_NE(we, fields.end());
  EXPECT_TRUE(we->limited);
  EXPECT_GT(we->lo, pattern::findParam(pattern::patternInfo("eye1"), "w_e")->minValue);
  scene::Placement refused = eye;
  refused.params["w_e"] = 0.99 * we->lo;  // just below what the slider offers
  EXPECT_THROW((void)pattern::buildPattern("eye1", scene::patternInputFor(scene::validate(refused))), Error);
  // A value refused as it is says so (the schema's range, marked).
  eye.params = {{"l_w", 0.3}, {"w_e", 0.1}};  // w_e too small for the crescents
  const app::AcceptedRanges none = app::acceptedRanges(eye);
  const auto marked = app::paramFields(eye, pattern::patternInfo("eye1"), &none);
  EXPECT_TRUE(std::any_of(marked.begin(), marked.end(), [](const auto& f) { return f.refused; }));
  // The editor draws the next placement's sliders with those ranges: what a person can drag.
  HeadlessImGui ui;
  Doc d(twoCirculars(0.3, false));
  app::StrokeTool stroke;
  app::WidgetRects rects;
  d.ctx->choosePattern("eye1");
  d.ctx->next.params = {{"l_w", 0.25}, {"w_e", 1.0}};
  const app::AcceptedRanges nextRanges = app::acceptedRanges(d.ctx->next);
  ui.frame([&] { app::drawEditorPanel(*d.ctx, stroke, rects); });
  ASSERT_EQ(rects.count("w_e"), 1u);
  ASSERT_FALSE(nextRanges.count("w_e") == 0 || nextRanges.at("w_e").empty());
  EXPECT_GT(rects.at("w_e").lo, pattern::findParam(pattern::patternInfo("eye1"), "w_e")->minValue);
  EXPECT_NEAR(rects.at("w_e").lo, nextRanges.at("w_e").front().lo, 1e-6);
}

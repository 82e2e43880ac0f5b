// The interactive viewer (`jianzhi view`) driven by scripted input under `xvfb-run -a` on
// lavapipe, with the validation layer on: the document it saves, the screenshot against
// `jianzhi render` of that document, and the messages for bad clicks, bad scripts and a
// missing display. Also the pieces that need no window: the view camera, the stencil preview
// and the chart distortion readout.
#include <gtest/gtest.h>

#include <array>
#include <tuple>
#include <cstdio>
#include <fstream>
#include <sys/wait.h>

#include <nlohmann/json.hpp>

#include "app/face_locator.h"
#include "app/pattern_overlay.h"
#include "app/replay.h"
#include "app/view_camera.h"
#include "cli_run.h"
#include "core/error.h"
#include "io/mesh_io.h"
#include "io/png.h"
#include "io/scene_json.h"
#include "scene/place_pattern.h"
#include "surface/primitives.h"
#include "surface/topology.h"
#include "test_support.h"

using namespace jz;

namespace {

using ViewerRun = test::CliResult;

// Every viewer run wraps itself in xvfb-run -a (a private X server), so `ctest` needs no
// display; the validation layer is on and any message fails the command.
ViewerRun run(const std::string& args, bool display = true) {
  return test::runShell(std::string(display ? "JZ_VULKAN_VALIDATION=1 xvfb-run -a " : "env -u DISPLAY -u WAYLAND_DISPLAY JZ_VULKAN_VALIDATION=1 ") +
                        JZ_BINARY + " " + args + " 2>&1");
}

std::string bullScene() { return test::examplePath("bull.scene.json").string(); }

// Pixel of a surface anchor under the scene camera (project: integer = pixel centre).
Vec2 anchorPixel(const surface::Mesh& base, const scene::Scene& s, std::size_t i) {
  const Vec3 p = app::anchorPoint(base, *s.placements[i].anchor.surface);
  const Vec3 q = s.camera.project(p);
  return {q.x + 0.5, q.y + 0.5};
}

}  // namespace

TEST(Viewer, ReplayPlacesDragsScalesEditsUndoesAndSaves) {
  const auto dir = test::freshTempDir("viewer-replay");
  const Vec2 a(585, 285), b(730, 270), moved(712, 262);
  nlohmann::json events = {{"events", {
      {{"type", "wait"}, {"frames", 2}},
      {{"type", "click"}, {"x", a.x}, {"y", a.y}},                   // eye at the left
      {{"type", "click"}, {"x", b.x}, {"y", b.y}},                   // eye at the right
      {{"type", "drag"}, {"from", {b.x, b.y}}, {"to", {moved.x, moved.y}}, {"steps", 6}},
      {{"type", "wheel"}, {"x", moved.x}, {"y", moved.y}, {"dy", 1}, {"mods", {"ctrl"}}},  // x1.1
      {{"type", "slider"}, {"label", "l_w"}, {"value", 0.12}},
      {{"type", "key"}, {"key", "z"}, {"mods", {"ctrl"}}},          // undoes the l_w change
      {{"type", "wait"}, {"frames", 2}}}}};
  std::ofstream(dir / "events.json") << events.dump(1);
  const ViewerRun r = run("view " + bullScene() + " --replay " + (dir / "events.json").string() +
                    " --screenshot " + (dir / "shot.png").string() + " --save " +
                    (dir / "out.scene.json").string() + " --export " + (dir / "cut.obj").string() + " --exit");
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_EQ(r.output.find("validation"), std::string::npos) << r.output;
  // The exported mesh is the cut one: a 2-manifold with two crescents and a pupil per eye.
  const auto topo = surface::analyzeTopology(io::readMesh(dir / "cut.obj"));
  EXPECT_TRUE(topo.isManifold());
  EXPECT_EQ(topo.boundaryLoops, 6u);

  const scene::Scene s = io::readScene(dir / "out.scene.json");
  const surface::Mesh base = io::readMesh(io::resolveMeshPath(dir / "out.scene.json", s));
  ASSERT_EQ(s.placements.size(), 2u);
  for (const auto& p : s.placements) {
    EXPECT_EQ(p.pattern, "eye1");
    ASSERT_TRUE(p.anchor.surface.has_value()) << "viewer placements are surface anchors";
  }
  // Anchors where they were clicked (and dragged to), seen from the scene camera.
  EXPECT_LT(glm::length(anchorPixel(base, s, 0) - a), 3.0);
  EXPECT_LT(glm::length(anchorPixel(base, s, 1) - moved), 3.0);
  // The wheel scaled the second eye by 1.1; the slider change to l_w was undone.
  EXPECT_NEAR(s.placements[1].scale / s.placements[0].scale, 1.1, 1e-9);
  EXPECT_EQ(s.placements[1].params.count("l_w"), 0u) << "the undone slider change is absent";
  EXPECT_TRUE(s.placements[0].params.empty());

  // The model pixels on screen are what `jianzhi render` makes of the saved scene: compare
  // outside the panels (left panel, menu bar, status bar).
  const ViewerRun ref = run("render " + (dir / "out.scene.json").string() + " -o " + (dir / "ref.png").string(), false);
  ASSERT_EQ(ref.code, 0) << ref.output;
  const ViewerRun plain = run("render " + bullScene() + " -o " + (dir / "plain.png").string(), false);
  ASSERT_EQ(plain.code, 0) << plain.output;
  int w = 0, h = 0, w2 = 0, h2 = 0, w3 = 0, h3 = 0;
  const auto shot = io::readPng(dir / "shot.png", &w, &h);
  const auto want = io::readPng(dir / "ref.png", &w2, &h2);
  const auto uncut = io::readPng(dir / "plain.png", &w3, &h3);
  ASSERT_EQ(w, w2);
  ASSERT_EQ(h, h2);
  ASSERT_EQ(w, w3);
  std::size_t compared = 0, differ = 0, holes = 0;
  for (int y = 30; y < h - 75; ++y)  // below the menu bar, above the timeline and the status bar
    for (int x = 340; x < w; ++x) {  // right of the panel
      const std::size_t i = (std::size_t(y) * w + x) * 4;
      ++compared;
      int d = 0;
      for (int c = 0; c < 3; ++c) d = std::max(d, std::abs(int(shot[i + c]) - int(want[i + c])));
      differ += d > 24;
      int u = 0;
      for (int c = 0; c < 3; ++c) u = std::max(u, std::abs(int(want[i + c]) - int(uncut[i + c])));
      holes += u > 24;
    }
  EXPECT_LT(double(differ) / double(compared), 0.002) << differ << " of " << compared << " pixels differ";
  // ... and that comparison sees the cut: the holes change many pixels against the uncut bull.
  EXPECT_GT(holes, 300u);
  EXPECT_GT(holes, 5 * differ);
}

TEST(Viewer, ClickOnTheBackgroundLeavesTheDocumentAndSaysWhy) {
  const auto dir = test::freshTempDir("viewer-background");
  // Then an orbit (drawn at the reduced resolution while it moves, under the validation
  // layer) and back to the scene camera: the view is not the document.
  nlohmann::json events = {{"events", {{{"type", "click"}, {"x", 1050}, {"y", 60}},
                                       {{"type", "drag"}, {"from", {1100, 600}}, {"to", {1000, 560}}, {"steps", 5}},
                                       {{"type", "key"}, {"key", "0"}},
                                       {{"type", "wait"}, {"frames", 2}}}}};
  std::ofstream(dir / "events.json") << events.dump();
  const ViewerRun r = run("-v view " + bullScene() + " --replay " + (dir / "events.json").string() + " --screenshot " +
                    (dir / "shot.png").string() + " --save " + (dir / "out.scene.json").string() + " --exit");
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_NE(r.output.find("nothing under the cursor at (1050, 60): click on the model"), std::string::npos)
      << r.output;
  const scene::Scene in = io::readScene(bullScene());
  const scene::Scene out = io::readScene(dir / "out.scene.json");
  EXPECT_TRUE(out.placements.empty());
  EXPECT_EQ(out.camera.eye, in.camera.eye);
  EXPECT_EQ(out.camera.target, in.camera.target);
  // The status bar shows it: its row in the screenshot has dark text pixels.
  int w = 0, h = 0;
  const auto shot = io::readPng(dir / "shot.png", &w, &h);
  std::size_t dark = 0;
  for (int y = h - 20; y < h; ++y)
    for (int x = 300; x < w; ++x) dark += shot[(std::size_t(y) * w + x) * 4] < 90;
  EXPECT_GT(dark, 200u);
}

TEST(Viewer, BadReplayAndNoDisplayAreClearErrors) {
  const auto dir = test::freshTempDir("viewer-errors");
  std::ofstream(dir / "bad.json") << R"({"events": [{"type": "click", "x": 10}]})";
  ViewerRun r = run("view " + bullScene() + " --replay " + (dir / "bad.json").string() + " --exit", false);
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_NE(r.output.find("bad.json: events[0].y: is required"), std::string::npos) << r.output;
  std::ofstream(dir / "good.json") << R"({"events": [{"type": "wait"}]})";
  r = run("view " + bullScene() + " --replay " + (dir / "good.json").string() + " --exit", false);
  EXPECT_EQ(r.code, 3) << r.output;  // no display: an environment problem, not bad input
  EXPECT_NE(r.output.find("no display (DISPLAY is not set)"), std::string::npos) << r.output;
}

// A look whose background image cannot be read: the viewer opens the scene anyway, says why
// (status bar, and the log with -v) naming the file, draws the look's plain colour, and the
// saved scene keeps the background as it was (nothing lost); `jianzhi render` refuses it as
// bad input naming the file.
TEST(Viewer, AnUnreadableBackgroundImageIsReportedAndKept) {
  const auto dir = test::freshTempDir("viewer-missing-bg");
  nlohmann::json j;
  std::ifstream(test::examplePath("pattern_sheet.scene.json")) >> j;
  j["mesh"] = test::examplePath("pattern_sheet.obj").string();
  j["look"] = {{"style", "paper"}, {"background", "missing_bg.png"}};
  std::ofstream(dir / "s.json") << j.dump();
  std::ofstream(dir / "events.json") << R"({"events": [{"type": "wait", "frames": 2}]})";
  const std::string scene = (dir / "s.json").string();
  const ViewerRun r = run("view -v " + scene + " --replay " + (dir / "events.json").string() + " --screenshot " +
                          (dir / "shot.png").string() + " --save " + (dir / "out.scene.json").string() + " --exit");
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_NE(r.output.find("look.background: "), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("missing_bg.png"), std::string::npos) << r.output;
  EXPECT_TRUE(std::filesystem::exists(dir / "shot.png"));
  const scene::Scene out = io::readScene(dir / "out.scene.json");
  EXPECT_EQ(out.look.style, LookStyle::Paper);
  EXPECT_EQ(out.look.background.filename(), "missing_bg.png");
  const ViewerRun render = run("render " + scene + " -o " + (dir / "ref.png").string(), false);
  EXPECT_EQ(render.code, 2) << render.output;
  EXPECT_NE(render.output.find("missing_bg.png"), std::string::npos) << render.output;
  EXPECT_FALSE(std::filesystem::exists(dir / "ref.png"));
}

// The window resized to a smaller and then a larger size than it opened with: every target
// sized by the swapchain is remade at the new size (no validation message), the frame shows
// the model at each size, and a click in the resized window still lands on the model.
TEST(Viewer, ResizedWindowRemakesItsTargetsAndStillPicks) {
  const auto dir = test::freshTempDir("viewer-resize");
  nlohmann::json events = {{"events", {
      {{"type", "wait"}, {"frames", 2}},
      {{"type", "resize"}, {"width", 800}, {"height", 500}},
      {{"type", "wait"}, {"frames", 6}},
      {{"type", "screenshot"}, {"path", (dir / "small.png").string()}},
      {{"type", "click"}, {"x", 560}, {"y", 250}},
      {{"type", "wait"}, {"frames", 3}},
      {{"type", "resize"}, {"width", 1100}, {"height", 640}},
      {{"type", "wait"}, {"frames", 6}},
  }}};
  std::ofstream(dir / "events.json") << events.dump();
  const ViewerRun r = run("view " + bullScene() + " --replay " + (dir / "events.json").string() + " --screenshot " +
                          (dir / "big.png").string() + " --save " + (dir / "out.scene.json").string() + " --exit");
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_EQ(r.output.find("validation"), std::string::npos) << r.output;
  for (const auto& [name, wantW, wantH] : {std::tuple{"small.png", 800, 500}, std::tuple{"big.png", 1100, 640}}) {
    SCOPED_TRACE(name);
    int w = 0, h = 0;
    const auto px = io::readPng(dir / name, &w, &h);
    ASSERT_EQ(w, wantW);
    ASSERT_EQ(h, wantH);
    // Right of the panels: the model covers much of the middle, the top-right corner is background.
    const std::size_t corner = (std::size_t(8) * w + (w - 8)) * 4;
    std::size_t model = 0, total = 0;
    for (int y = h / 2 - 60; y < h / 2 + 60; ++y)
      for (int x = (w + 320) / 2 - 60; x < (w + 320) / 2 + 60; ++x, ++total) {
        const std::size_t i = (std::size_t(y) * w + x) * 4;
        int d = 0;
        for (int c = 0; c < 3; ++c) d = std::max(d, std::abs(int(px[i + c]) - int(px[corner + c])));
        model += d > 24;
      }
    EXPECT_GT(double(model) / double(total), 0.5) << model << " of " << total << " pixels show the model";
  }
  const scene::Scene in = io::readScene(bullScene()), out = io::readScene(dir / "out.scene.json");
  EXPECT_EQ(out.placements.size(), in.placements.size() + 1) << "the click in the resized window placed nothing";
}

TEST(ViewerParts, ReplayFilesExpandIntoOneStepPerFrame) {
  const auto steps = app::parseReplay(
      R"({"events": [{"type": "drag", "from": [0, 0], "to": [10, 0], "steps": 5, "mods": ["shift"]},
                     {"type": "click", "x": 3, "y": 4, "button": "middle"}]})", "t.json");
  ASSERT_EQ(steps.size(), 1u + 1u + 5u + 1u + 3u);
  EXPECT_EQ(steps[1].kind, app::ReplayStep::Kind::Down);
  EXPECT_EQ(steps[1].mods, app::kModShift);
  EXPECT_DOUBLE_EQ(steps[6].pos.x, 10.0);
  EXPECT_EQ(steps[9].button, 2);
  EXPECT_THROW(app::parseReplay(R"({"events": [{"type": "jump"}]})", "t.json"), Error);
}

TEST(ViewerParts, CameraZoomKeepsThePointUnderTheCursorAndOrbitKeepsTheDistance) {
  Box3 box;
  box.extend(Vec3(-1));
  box.extend(Vec3(1));
  Camera c = Camera::framing(box, {0.3, 0.2, 1}, 640, 480);
  app::ViewCamera v(c, box);
  const Vec3 pivot(0.4, -0.2, 0.5);
  const Vec3 before = v.camera().project(pivot);
  const double d0 = glm::length(v.camera().eye - v.camera().target);
  v.zoom(2, pivot);
  const Vec3 after = v.camera().project(pivot);
  EXPECT_NEAR(before.x, after.x, 1e-6);
  EXPECT_NEAR(before.y, after.y, 1e-6);
  EXPECT_LT(glm::length(v.camera().eye - pivot), glm::length(c.eye - pivot));
  const double d1 = glm::length(v.camera().eye - v.camera().target);
  v.orbit(120, -40);
  EXPECT_NEAR(glm::length(v.camera().eye - v.camera().target), d1, 1e-9 * d1);
  EXPECT_LT(d1, d0);
  // Frame all: every corner of the box is on screen.
  v.frameAll();
  for (int k = 0; k < 8; ++k) {
    const Vec3 q = v.camera().project(Vec3(k & 1 ? 1 : -1, k & 2 ? 1 : -1, k & 4 ? 1 : -1));
    EXPECT_GE(q.x, 0);
    EXPECT_LE(q.x, 640);
    EXPECT_GE(q.y, 0);
    EXPECT_LE(q.y, 480);
    EXPECT_GT(q.z, 0);
    EXPECT_LT(q.z, 1);
  }
  EXPECT_THROW(v.setNamedView("sideways"), Error);
}

TEST(ViewerParts, StencilPreviewCoversThePatternAreaOnAFlatSheet) {
  // On a plane the chart is the plane itself: the overlay's area is the pattern's, it lies on
  // the sheet (lifted by 1% of the pattern radius), and the chart has no distortion.
  const surface::Mesh grid = surface::makeGrid(40, 4.0, 0.2);
  scene::Placement p;
  p.pattern = "circular";
  p.scale = 0.8;
  const app::FaceLocator locator(grid);
  const auto anchor = locator.locate(Vec3(0.1, -0.05, 0));
  ASSERT_TRUE(anchor.has_value());
  const auto prep = scene::preparePlacement(grid, p, *anchor);
  const app::PatternOverlay o = app::makePatternOverlay(grid, prep);
  ASSERT_FALSE(o.soup.triangles.empty());
  double area = 0;
  for (const auto& t : o.soup.triangles) {
    const Vec3 x(o.soup.positions[t.x]), y(o.soup.positions[t.y]), z(o.soup.positions[t.z]);
    area += 0.5 * glm::length(glm::cross(y - x, z - x));
    EXPECT_NEAR(x.z, 0.01 * prep.report.patternRadius, 1e-5);
  }
  EXPECT_NEAR(area, prep.report.patternArea, 0.01 * prep.report.patternArea);
  EXPECT_EQ(o.faceOfTriangle.size(), o.soup.triangles.size());
  const app::ChartDistortion d = app::chartDistortion(grid, prep.chart, o.chartFaces);
  EXPECT_GT(d.faces, 0u);
  EXPECT_NEAR(d.maxAngle, 1.0, 1e-6);
  EXPECT_NEAR(d.minArea, 1.0, 1e-6);
  EXPECT_NEAR(d.maxArea, 1.0, 1e-6);
  // On a sphere the chart stretches: the readout sees it.
  const surface::Mesh sphere = surface::makeIcosphere(4);
  const app::FaceLocator sl(sphere);
  const auto sa = sl.locate(glm::normalize(Vec3(0.2, 0.3, 1)));
  ASSERT_TRUE(sa.has_value());
  p.scale = 0.3;
  const auto sp = scene::preparePlacement(sphere, p, *sa);
  const app::ChartDistortion sd = app::chartDistortion(sphere, sp.chart, {});
  EXPECT_GT(sd.maxArea / sd.minArea, 1.01);
}

TEST(Viewer, APlacementThatCannotBeCutStaysAsAMarkedPreview) {
  // The next placement's scale slider to its maximum, then a click on the bull's head: far
  // too big to cut, it stays in the document (saved) and the status bar says why.
  const auto dir = test::freshTempDir("viewer-preview");
  nlohmann::json events = {{"events", {{{"type", "wait"}, {"frames", 2}},
                                       {{"type", "slider"}, {"label", "scale"}, {"value", 1e9}},
                                       {{"type", "click"}, {"x", 650}, {"y", 300}},
                                       {{"type", "wait"}, {"frames", 2}}}}};
  std::ofstream(dir / "events.json") << events.dump();
  const ViewerRun r = run("-v view " + bullScene() + " --replay " + (dir / "events.json").string() +
                          " --save " + (dir / "out.scene.json").string() + " --exit");
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_NE(r.output.find("placement 0 (eye1) is not cut:"), std::string::npos) << r.output;
  const scene::Scene out = io::readScene(dir / "out.scene.json");
  ASSERT_EQ(out.placements.size(), 1u) << "nothing is lost";
  EXPECT_GT(out.placements[0].scale, 1.0);
}

TEST(Viewer, OpensAPixelAnchoredSceneAsJianzhiRendersIt) {
  // The example sheet: nine patterns anchored by pixel, resolved through the depth buffer as
  // `jianzhi apply` does; without edits the screen shows the render of the scene.
  const auto dir = test::freshTempDir("viewer-sheet");
  std::ofstream(dir / "events.json") << R"({"events": [{"type": "wait", "frames": 2}]})";
  const std::string scene = test::examplePath("pattern_sheet.scene.json").string();
  const ViewerRun r = run("view " + scene + " --replay " + (dir / "events.json").string() + " --screenshot " +
                          (dir / "shot.png").string() + " --save " + (dir / "out.scene.json").string() + " --exit");
  ASSERT_EQ(r.code, 0) << r.output;
  const ViewerRun ref = run("render " + scene + " -o " + (dir / "ref.png").string(), false);
  ASSERT_EQ(ref.code, 0) << ref.output;
  int w = 0, h = 0, w2 = 0, h2 = 0;
  const auto shot = io::readPng(dir / "shot.png", &w, &h);
  const auto want = io::readPng(dir / "ref.png", &w2, &h2);
  ASSERT_EQ(w, w2);
  ASSERT_EQ(h, h2);
  std::size_t compared = 0, differ = 0, background = 0;
  for (int y = 30; y < h - 75; ++y)  // below the menu bar, above the timeline and the status bar
    for (int x = 340; x < w; ++x) {  // right of the panel
      const std::size_t i = (std::size_t(y) * w + x) * 4;
      ++compared;
      int d = 0;
      for (int c = 0; c < 3; ++c) d = std::max(d, std::abs(int(shot[i + c]) - int(want[i + c])));
      differ += d > 24;
      background += want[i] > 200 && want[i + 1] > 200;  // holes and margin: paper white
    }
  EXPECT_LT(double(differ) / double(compared), 0.002) << differ << " of " << compared;
  EXPECT_GT(background, compared / 50) << "the holes are in the picture";
  // The saved scene keeps the pixel anchors as they were.
  const scene::Scene in = io::readScene(scene), out = io::readScene(dir / "out.scene.json");
  ASSERT_EQ(out.placements.size(), in.placements.size());
  for (std::size_t i = 0; i < in.placements.size(); ++i) {
    ASSERT_TRUE(out.placements[i].anchor.pixel.has_value());
    EXPECT_EQ(out.placements[i].anchor.pixel->x, in.placements[i].anchor.pixel->x);
  }
}

TEST(Viewer, DrawsTheScenesLookAndSavesIt) {
  // The pattern sheet in the paper look (rims outlined in gold, a wine inside) over a
  // background image of plain paper white: the viewer draws the look as `jianzhi render`
  // does, and a scene saved into another folder keeps its look, the background's path made
  // absolute like the mesh's.
  const auto dir = test::freshTempDir("viewer-look");
  std::filesystem::create_directories(dir / "a");
  std::filesystem::create_directories(dir / "b");
  nlohmann::json j;
  std::ifstream(test::examplePath("pattern_sheet.scene.json")) >> j;
  j["mesh"] = test::examplePath("pattern_sheet.obj").string();
  j["look"] = {{"style", "paper"}, {"background", "bg.png"}};
  std::ofstream(dir / "a" / "s.json") << j.dump();
  const std::vector<std::uint8_t> white = {244, 238, 224, 255, 244, 238, 224, 255, 244, 238, 224, 255, 244, 238, 224, 255};
  io::writePng(dir / "a" / "bg.png", 2, 2, white);
  std::ofstream(dir / "events.json") << R"({"events": [{"type": "wait", "frames": 2}]})";
  const std::string scene = (dir / "a" / "s.json").string();
  const ViewerRun r = run("view " + scene + " --replay " + (dir / "events.json").string() + " --screenshot " +
                          (dir / "shot.png").string() + " --save " + (dir / "b" / "out.scene.json").string() + " --exit");
  ASSERT_EQ(r.code, 0) << r.output;
  const ViewerRun ref = run("render " + scene + " -o " + (dir / "ref.png").string(), false);
  ASSERT_EQ(ref.code, 0) << ref.output;
  const ViewerRun shaded = run("render " + scene + " --look shaded -o " + (dir / "shaded.png").string(), false);
  ASSERT_EQ(shaded.code, 0) << shaded.output;
  int w = 0, h = 0, w2 = 0, h2 = 0;
  const auto shot = io::readPng(dir / "shot.png", &w, &h);
  const auto want = io::readPng(dir / "ref.png", &w2, &h2);
  const auto plain = io::readPng(dir / "shaded.png", &w2, &h2);
  ASSERT_EQ(w, w2);
  ASSERT_EQ(h, h2);
  std::size_t compared = 0, differ = 0, differShaded = 0;
  for (int y = 30; y < h - 75; ++y)  // below the menu bar, above the timeline and the status bar
    for (int x = 340; x < w; ++x) {  // right of the panel
      const std::size_t i = (std::size_t(y) * w + x) * 4;
      ++compared;
      int d = 0, e = 0;
      for (int c = 0; c < 3; ++c) {
        d = std::max(d, std::abs(int(shot[i + c]) - int(want[i + c])));
        e = std::max(e, std::abs(int(shot[i + c]) - int(plain[i + c])));
      }
      differ += d > 24;
      differShaded += e > 24;
    }
  EXPECT_LT(double(differ) / double(compared), 0.002) << differ << " of " << compared;
  EXPECT_GT(differShaded, 20 * std::max<std::size_t>(differ, 1)) << "the viewer drew the shaded look";
  const scene::Scene out = io::readScene(dir / "b" / "out.scene.json");
  EXPECT_EQ(out.look.style, LookStyle::Paper);
  EXPECT_TRUE(out.look.background.is_absolute()) << out.look.background;
  EXPECT_TRUE(std::filesystem::equivalent(out.look.background, dir / "a" / "bg.png"));
}

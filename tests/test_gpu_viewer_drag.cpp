// Dragging a pattern in the viewer (`jianzhi view`) under `xvfb-run -a` on lavapipe
// with the validation layer: while only the preview moves, the viewer redraws only the
// preview's rectangle over a composite of the cached model and the UI. A screenshot taken in
// the middle of the drag must show what a frame drawn whole shows (--full-redraw), and the
// frame times must say the UI was not drawn whole on most drag frames.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>

#include <nlohmann/json.hpp>

#include "app/face_locator.h"
#include "app/screen_rect.h"
#include "cli_run.h"
#include "io/mesh_io.h"
#include "io/png.h"
#include "io/scene_json.h"
#include "surface/primitives.h"
#include "test_support.h"

using namespace jz;

namespace {

Vec2 pixelOf(const Camera& c, const Vec3& p) {
  const Vec3 q = c.project(p);
  return {q.x + 0.5, q.y + 0.5};
}

struct Shot {
  int w = 0, h = 0;
  std::vector<std::uint8_t> rgba;
  [[nodiscard]] const std::uint8_t* at(int x, int y) const { return &rgba[(std::size_t(y) * w + x) * 4]; }
};

// The preview's gold (1, 0.78, 0.25) shaded: red high, blue low, green between.
bool gold(const std::uint8_t* p) { return p[0] > 150 && p[1] > 90 && p[2] < 110 && p[1] > p[2] + 40; }

}  // namespace

TEST(ViewerDrag, PartialRedrawMidDragShowsWhatAWholeFrameShows) {
  const auto dir = test::freshTempDir("viewer-drag");
  const surface::Mesh sphere = surface::makeIcosphere(5);
  io::writeMesh(dir / "sphere.obj", sphere);
  scene::Scene s;
  s.meshPath = "sphere.obj";
  s.camera = Camera::framing(sphere.bounds(), {0, 0, 1}, 1280, 720);
  const app::FaceLocator locator(sphere);
  const Vec3 start = glm::normalize(Vec3(-0.1, 0.1, 1));
  scene::Placement p;
  p.pattern = "circular";
  p.scale = 0.3;
  p.anchor.surface = locator.locate(start);
  ASSERT_TRUE(p.anchor.surface.has_value());
  s.placements.push_back(p);
  io::writeScene(dir / "sphere.scene.json", s);

  const Vec2 from = pixelOf(s.camera, start);
  const Vec2 to = from + Vec2(150, 60);
  nlohmann::json ev = nlohmann::json::array();
  ev.push_back({{"type", "wait"}, {"frames", 3}});
  ev.push_back({{"type", "move"}, {"x", from.x}, {"y", from.y}});
  ev.push_back({{"type", "down"}, {"button", "left"}});
  for (int k = 1; k <= 30; ++k) {
    const Vec2 q = from + (to - from) * (k / 30.0);
    ev.push_back({{"type", "move"}, {"x", q.x}, {"y", q.y}});
  }
  ev.push_back({{"type", "wait"}, {"frames", 3}});  // the worker's newest preview is shown
  ev.push_back({{"type", "screenshot"}, {"path", (dir / "mid.png").string()}});
  ev.push_back({{"type", "up"}, {"button", "left"}});
  std::ofstream(dir / "events.json") << nlohmann::json{{"events", ev}}.dump();

  Shot shots[2];
  for (int full = 0; full < 2; ++full) {
    const auto r = test::runCli("xvfb-run -a " + std::string(JZ_BINARY) + " view " +
                                    (dir / "sphere.scene.json").string() + " --replay " + (dir / "events.json").string() +
                                    " --frame-times " + (dir / "times.json").string() + " --exit" +
                                    (full ? " --full-redraw" : ""),
                                true, true);
    ASSERT_EQ(r.code, 0) << r.output;
    EXPECT_EQ(r.output.find("validation"), std::string::npos) << r.output;
    Shot& sh = shots[full];
    sh.rgba = io::readPng(dir / "mid.png", &sh.w, &sh.h);
    ASSERT_EQ(sh.w, 1280);
    ASSERT_EQ(sh.h, 720);
    // Drag frames that drew the UI whole: only a few with partial redraw (the composite is
    // made, and the frame time in the status bar changes once a second), all without.
    const auto times = nlohmann::json::parse(std::ifstream(dir / "times.json"));
    int drag = 0, whole = 0;
    for (const auto& f : times["frames"])
      if (f["gesture"].get<bool>()) ++drag, whole += f["ui_redrawn"].get<int>();
    ASSERT_GT(drag, 25);
    if (full)
      EXPECT_EQ(whole, drag);
    else
      EXPECT_LT(whole, drag / 3) << whole << " of " << drag << " drag frames drew the UI whole";
  }

  // The preview is drawn at the cursor in both, and nothing differs above the status bar
  // (whose frame time may differ).
  int goldNear = 0;
  for (int y = int(to.y) - 40; y < int(to.y) + 40; ++y)
    for (int x = int(to.x) - 40; x < int(to.x) + 40; ++x) goldNear += gold(shots[0].at(x, y));
  EXPECT_GT(goldNear, 40) << "the preview is under the cursor";
  int differ = 0, worst = 0;
  for (int y = 0; y < 720 - 40; ++y)
    for (int x = 0; x < 1280; ++x) {
      const std::uint8_t *a = shots[0].at(x, y), *b = shots[1].at(x, y);
      int d = 0;
      for (int c = 0; c < 3; ++c) d = std::max(d, std::abs(int(a[c]) - int(b[c])));
      differ += d > 2;
      worst = std::max(worst, d);
    }
  EXPECT_EQ(differ, 0) << "largest channel difference " << worst;
}

TEST(ViewerParts, ScreenRectOfTrianglesHoldsTheirPixels) {
  const Camera cam = Camera::framing(Box3{Vec3(-1), Vec3(1)}, {0, 0, 1}, 640, 480);
  TriangleSoup soup;
  soup.positions = {{-0.2f, -0.1f, 0.9f}, {0.3f, 0.0f, 0.9f}, {0.0f, 0.4f, 0.9f}};
  soup.triangles = {{0, 1, 2}};
  const app::PixelRect r = app::screenRectOf(soup, cam, 2);
  ASSERT_FALSE(r.empty());
  for (const auto& p : soup.positions) {
    const Vec2 q = pixelOf(cam, Vec3(p));
    EXPECT_GE(q.x, r.x + 2);
    EXPECT_LE(q.x, r.x + r.width - 2);
    EXPECT_GE(q.y, r.y + 2);
    EXPECT_LE(q.y, r.y + r.height - 2);
  }
  EXPECT_LT(r.width, 640 / 2) << "not the whole image";
  // A vertex behind the eye: the whole image; nothing: nothing.
  TriangleSoup behind = soup;
  behind.positions[0] = glm::vec3(cam.eye + 2.0 * (cam.eye - cam.target));
  const app::PixelRect all = app::screenRectOf(behind, cam);
  EXPECT_EQ(all.x, 0);
  EXPECT_EQ(all.width, 640);
  EXPECT_EQ(all.height, 480);
  EXPECT_TRUE(app::screenRectOf(TriangleSoup{}, cam).empty());
  // Off to the side: clipped to the image.
  TriangleSoup side = soup;
  for (auto& p : side.positions) p.x += 30.0f;
  EXPECT_TRUE(app::screenRectOf(side, cam).empty());
}

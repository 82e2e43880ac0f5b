// Regions drawn on the model in the viewer (paper §4.2), by scripted input under `xvfb-run -a`
// with the validation layer: D starts a stroke for the chosen pattern, clicks add surface
// points, Enter finishes (a strip's central line), or closes a boundary and the next click is
// its seed; Esc drops a stroke. The saved scene holds the points as surface points where they
// were clicked, and the viewer's cut is what `jianzhi apply` makes of the saved scene.
#include <gtest/gtest.h>

#include <fstream>

#include <nlohmann/json.hpp>

#include "app/face_locator.h"
#include "cli_run.h"
#include "io/mesh_io.h"
#include "io/scene_json.h"
#include "surface/topology.h"
#include "test_support.h"

using namespace jz;

namespace {

nlohmann::json click(double x, double y) { return {{"type", "click"}, {"x", x}, {"y", y}}; }
nlohmann::json key(const std::string& k) { return {{"type", "key"}, {"key", k}}; }

Vec2 pixelOf(const surface::Mesh& base, const Camera& c, const scene::Anchor& a) {
  const Vec3 q = c.project(app::anchorPoint(base, *a.surface));
  return {q.x + 0.5, q.y + 0.5};
}

}  // namespace

TEST(ViewerStrokes, DrawnLineAndBoundaryBecomeStripAndBoundaryPlacements) {
  const auto dir = test::freshTempDir("viewer-strokes");
  // The back of the bull, seen from the front as the examples' strokes are drawn.
  scene::Scene s = io::readScene(test::examplePath("bull_back_crescents.scene.json"));
  s.meshPath = std::filesystem::absolute(test::examplePath("cgal_bull.obj"));
  s.placements.clear();
  io::writeScene(dir / "bull.scene.json", s);

  const std::vector<Vec2> line = {{560, 268}, {680, 266}, {800, 262}, {900, 268}};
  // On the flank, below the strip (a boundary may not cross the strip's holes).
  const std::vector<Vec2> ring = {{610, 365}, {680, 330}, {770, 335}, {815, 385}, {770, 435}, {680, 440}, {615, 410}};
  const Vec2 seed(705, 385);
  nlohmann::json ev = nlohmann::json::array();
  ev.push_back({{"type", "wait"}, {"frames", 2}});
  ev.push_back({{"type", "button"}, {"label", "crescent-bars"}});
  ev.push_back({{"type", "wait"}, {"frames", 1}});
  // l_s = 0.5 x 0.15 = 0.075 model units: the bars of examples/bull_back_crescents.
  ev.push_back({{"type", "slider"}, {"label", "scale"}, {"value", 0.15}});
  ev.push_back({{"type", "slider"}, {"label", "strip width"}, {"value", 0.11}});
  ev.push_back(key("d"));
  for (const Vec2& p : line) ev.push_back(click(p.x, p.y));
  ev.push_back(key("enter"));
  ev.push_back({{"type", "wait"}, {"frames", 2}});
  // A stroke dropped with Esc leaves nothing behind.
  ev.push_back(key("d"));
  ev.push_back(click(600, 400));
  ev.push_back(click(700, 420));
  ev.push_back(key("escape"));
  ev.push_back({{"type", "wait"}, {"frames", 1}});
  ev.push_back({{"type", "button"}, {"label", "crescent-region"}});
  ev.push_back({{"type", "wait"}, {"frames", 1}});
  ev.push_back({{"type", "slider"}, {"label", "scale"}, {"value", 0.25}});  // slots l_cs = 0.04
  ev.push_back(key("d"));
  for (const Vec2& p : ring) ev.push_back(click(p.x, p.y));
  ev.push_back(key("enter"));
  ev.push_back(click(seed.x, seed.y));
  ev.push_back({{"type", "wait"}, {"frames", 2}});
  std::ofstream(dir / "events.json") << nlohmann::json{{"events", ev}}.dump(1);

  const auto r = test::runCli("xvfb-run -a " + std::string(JZ_BINARY) + " -v view " + (dir / "bull.scene.json").string() +
                                  " --replay " + (dir / "events.json").string() + " --screenshot " +
                                  (dir / "shot.png").string() + " --save " + (dir / "out.scene.json").string() +
                                  " --export " + (dir / "cut.obj").string() + " --exit",
                              true, true);
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_NE(r.output.find("drawing cancelled"), std::string::npos) << r.output;
  EXPECT_EQ(r.output.find("is not cut"), std::string::npos) << r.output;

  const scene::Scene out = io::readScene(dir / "out.scene.json");
  const surface::Mesh base = io::readMesh(io::resolveMeshPath(dir / "out.scene.json", out));
  ASSERT_EQ(out.placements.size(), 2u) << "the cancelled stroke placed nothing";
  const scene::Placement& bars = out.placements[0];
  EXPECT_EQ(bars.pattern, "crescent-bars");
  EXPECT_EQ(bars.region.mode, "strip");
  EXPECT_NEAR(bars.region.width, 0.11, 2e-3);
  ASSERT_EQ(bars.region.curve.size(), line.size());
  for (std::size_t k = 0; k < line.size(); ++k) {
    ASSERT_TRUE(bars.region.curve[k].surface.has_value()) << "points are stored as surface points";
    EXPECT_LT(glm::length(pixelOf(base, out.camera, bars.region.curve[k]) - line[k]), 3.0) << k;
  }
  const scene::Placement& fill = out.placements[1];
  EXPECT_EQ(fill.pattern, "crescent-region");
  EXPECT_EQ(fill.region.mode, "boundary");
  ASSERT_EQ(fill.region.boundary.size(), ring.size());
  for (std::size_t k = 0; k < ring.size(); ++k) {
    ASSERT_TRUE(fill.region.boundary[k].surface.has_value());
    EXPECT_LT(glm::length(pixelOf(base, out.camera, fill.region.boundary[k]) - ring[k]), 3.0) << k;
  }
  ASSERT_TRUE(fill.anchor.surface.has_value()) << "the seed is the anchor";
  EXPECT_LT(glm::length(pixelOf(base, out.camera, fill.anchor) - seed), 3.0);

  // The viewer's cut is the command line's cut of the saved scene: many crescents, manifold.
  const auto apply = test::run("apply " + (dir / "out.scene.json").string() + " -o " + (dir / "ref.obj").string());
  ASSERT_EQ(apply.code, 0) << apply.output;
  const auto mine = surface::analyzeTopology(io::readMesh(dir / "cut.obj"));
  const auto ref = surface::analyzeTopology(io::readMesh(dir / "ref.obj"));
  EXPECT_TRUE(mine.isManifold());
  EXPECT_GE(mine.boundaryLoops, 8u + 8u);
  EXPECT_EQ(mine.boundaryLoops, ref.boundaryLoops);
}

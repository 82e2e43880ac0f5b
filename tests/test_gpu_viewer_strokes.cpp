// Regions drawn on the model in the viewer (paper §4.2), by scripted input under `xvfb-run -a`
// with the validation layer: D starts a stroke for the chosen pattern, clicks add surface
// points, Enter finishes (a strip's central line), or closes a boundary and the next click is
// its seed; Esc drops a stroke. The saved scene holds the points as surface points where they
// were clicked, and the viewer's cut is what `jianzhi apply` makes of the saved scene.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <fstream>

#include <nlohmann/json.hpp>

#include "app/face_locator.h"
#include "cli_run.h"
#include "io/mesh_io.h"
#include "io/png.h"
#include "io/scene_json.h"
#include "surface/topology.h"
#include "test_support.h"

using namespace jz;

namespace {

nlohmann::json click(double x, double y) { return {{"type", "click"}, {"x", x}, {"y", y}}; }
nlohmann::json key(const std::string& k) { return {{"type", "key"}, {"key", k}}; }

// Replay events that pick crescent-bars at scale 0.15 (l_s = 0.5 x 0.15 = 0.075 model units:
// the bars of examples/bull_back_crescents) with a strip 0.11 wide, and click `line` in draw
// mode (not ended with Enter yet).
nlohmann::json drawCrescentBarsLine(const std::vector<Vec2>& line) {
  nlohmann::json ev = nlohmann::json::array();
  ev.push_back({{"type", "wait"}, {"frames", 2}});
  ev.push_back({{"type", "button"}, {"label", "crescent-bars"}});
  ev.push_back({{"type", "wait"}, {"frames", 1}});
  ev.push_back({{"type", "slider"}, {"label", "scale"}, {"value", 0.15}});
  ev.push_back({{"type", "slider"}, {"label", "strip width"}, {"value", 0.11}});
  ev.push_back(key("d"));
  for (const Vec2& p : line) ev.push_back(click(p.x, p.y));
  return ev;
}

// The bull of the strokes example, no placements, as DIR/bull.scene.json: the back of the
// bull, seen from the front as the examples' strokes are drawn.
void writeBullWithoutPlacements(const std::filesystem::path& dir) {
  scene::Scene s = io::readScene(test::examplePath("bull_back_crescents.scene.json"));
  s.meshPath = std::filesystem::absolute(test::examplePath("cgal_bull.obj"));
  s.placements.clear();
  io::writeScene(dir / "bull.scene.json", s);
}

Vec2 pixelOf(const surface::Mesh& base, const Camera& c, const scene::Anchor& a) {
  const Vec3 q = c.project(app::anchorPoint(base, *a.surface));
  return {q.x + 0.5, q.y + 0.5};
}

}  // namespace

TEST(ViewerStrokes, DrawnLineAndBoundaryBecomeStripAndBoundaryPlacements) {
  const auto dir = test::freshTempDir("viewer-strokes");
  writeBullWithoutPlacements(dir);

  const std::vector<Vec2> line = {{560, 268}, {680, 266}, {800, 262}, {900, 268}};
  // On the flank, below the strip (a boundary may not cross the strip's holes).
  const std::vector<Vec2> ring = {{610, 365}, {680, 330}, {770, 335}, {815, 385}, {770, 435}, {680, 440}, {615, 410}};
  const Vec2 seed(705, 385);
  nlohmann::json ev = drawCrescentBarsLine(line);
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
  EXPECT_EQ(bars.region.mode, scene::RegionMode::Strip);
  EXPECT_NEAR(bars.region.width, 0.11, 2e-3);
  ASSERT_EQ(bars.region.curve.size(), line.size());
  for (std::size_t k = 0; k < line.size(); ++k) {
    ASSERT_TRUE(bars.region.curve[k].surface.has_value()) << "points are stored as surface points";
    EXPECT_LT(glm::length(pixelOf(base, out.camera, bars.region.curve[k]) - line[k]), 3.0) << k;
  }
  const scene::Placement& fill = out.placements[1];
  EXPECT_EQ(fill.pattern, "crescent-region");
  EXPECT_EQ(fill.region.mode, scene::RegionMode::Boundary);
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

namespace {

// Pixels of the grey-blue marker of a placement that could not be cut (0.45, 0.55, 0.7)
// shaded, and of the gold preview (1, 0.78, 0.25).
bool greyBlue(const std::uint8_t* p) { return p[2] > p[0] + 25 && p[2] > p[1] + 5 && p[2] > 60; }
bool gold(const std::uint8_t* p) { return p[0] > 150 && p[1] > 90 && p[2] < 110 && p[1] > p[2] + 40; }

int countNear(const std::vector<std::uint8_t>& rgba, int w, const std::vector<Vec2>& line, double within,
              bool (*is)(const std::uint8_t*)) {
  int n = 0;
  const int h = int(rgba.size() / 4 / std::size_t(w));
  for (int y = 0; y < h; ++y)
    for (int x = 340; x < w; ++x) {  // right of the panel
      bool near = false;
      for (std::size_t k = 0; k + 1 < line.size() && !near; ++k) {
        const Vec2 a = line[k], e = line[k + 1] - a, f = Vec2(x + 0.5, y + 0.5) - a;
        const double t = std::clamp(glm::dot(f, e) / glm::dot(e, e), 0.0, 1.0);
        near = glm::length(f - t * e) < within;
      }
      n += near && is(&rgba[(std::size_t(y) * w + x) * 4]);
    }
  return n;
}

}  // namespace

TEST(ViewerStrokes, AStripDraggedMovesItsLineAndDrawnRegionsShowAPreviewWhileDrawn) {
  const auto dir = test::freshTempDir("viewer-strip-drag");
  writeBullWithoutPlacements(dir);

  const std::vector<Vec2> line = {{560, 268}, {680, 266}, {800, 262}, {900, 268}};
  const Vec2 grab(740, 264), offset(0, 30);  // between points 1 and 2: anywhere on the line grabs it
  // A second line across the flank, bars far wider than its strip: it cannot be cut.
  const std::vector<Vec2> bad = {{600, 400}, {700, 410}, {800, 405}};
  nlohmann::json ev = drawCrescentBarsLine(line);
  ev.push_back({{"type", "wait"}, {"frames", 2}});
  ev.push_back({{"type", "screenshot"}, {"path", (dir / "drawing.png").string()}});  // before Enter
  ev.push_back(key("enter"));
  ev.push_back({{"type", "wait"}, {"frames", 2}});
  ev.push_back({{"type", "drag"}, {"from", {grab.x, grab.y}}, {"to", {grab.x + offset.x, grab.y + offset.y}}, {"steps", 10}});
  ev.push_back({{"type", "wait"}, {"frames", 2}});
  ev.push_back({{"type", "key"}, {"key", "escape"}});  // nothing selected: the next is a new one
  ev.push_back({{"type", "slider"}, {"label", "scale"}, {"value", 1.2}});
  ev.push_back({{"type", "slider"}, {"label", "strip width"}, {"value", 0.02}});
  ev.push_back(key("d"));
  for (const Vec2& p : bad) ev.push_back(click(p.x, p.y));
  ev.push_back(key("enter"));
  ev.push_back({{"type", "wait"}, {"frames", 2}});
  std::ofstream(dir / "events.json") << nlohmann::json{{"events", ev}}.dump(1);

  const auto r = test::runCli("xvfb-run -a " + std::string(JZ_BINARY) + " -v view " + (dir / "bull.scene.json").string() +
                                  " --replay " + (dir / "events.json").string() + " --screenshot " +
                                  (dir / "end.png").string() + " --save " + (dir / "out.scene.json").string() + " --exit",
                              true, true);
  ASSERT_EQ(r.code, 0) << r.output;
  // The first line could be placed all along; the second says why not while it is drawn.
  const auto placed = r.output.find("along the drawn line as placement 0");
  ASSERT_NE(placed, std::string::npos) << r.output;
  EXPECT_EQ(r.output.substr(0, placed).find("not placeable as drawn"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("not placeable as drawn: pattern 'crescent-bars' does not fit", placed), std::string::npos)
      << r.output;

  // While drawn (before Enter): the bars' preview in gold along the line.
  int w = 0, h = 0;
  const auto drawing = io::readPng(dir / "drawing.png", &w, &h);
  EXPECT_GT(countNear(drawing, w, line, 20, gold), 200) << "a preview while the line is drawn";

  const scene::Scene out = io::readScene(dir / "out.scene.json");
  const surface::Mesh base = io::readMesh(io::resolveMeshPath(dir / "out.scene.json", out));
  ASSERT_EQ(out.placements.size(), 2u);
  const scene::Placement& bars = out.placements[0];
  ASSERT_EQ(bars.region.curve.size(), line.size());
  // The whole line moved with the cursor, not only its anchor.
  for (std::size_t k = 0; k < line.size(); ++k) {
    ASSERT_TRUE(bars.region.curve[k].surface.has_value());
    EXPECT_LT(glm::length(pixelOf(base, out.camera, bars.region.curve[k]) - (line[k] + offset)), 3.0) << k;
  }
  ASSERT_TRUE(bars.anchor.surface.has_value());
  EXPECT_LT(glm::length(pixelOf(base, out.camera, bars.anchor) - (line[0] + offset)), 3.0);
  EXPECT_NE(r.output.find("placement 1 (crescent-bars) is not cut:"), std::string::npos) << r.output;
  EXPECT_EQ(r.output.find("placement 0 (crescent-bars) is not cut:"), std::string::npos) << r.output;

  // The line that could not be cut stays in the document, marked grey-blue on the model.
  const auto end = io::readPng(dir / "end.png", &w, &h);
  EXPECT_GT(countNear(end, w, bad, 15, greyBlue), 100) << "the failed strip keeps its marker";
}

// A drawn region in one gesture (paper §7: one stroke): with crescent-region chosen, one drag
// around the flank is a boundary that closes itself, its seed the point inside farthest from
// what was drawn; with crescent-bars chosen, one drag along the back is its strip. Three
// input actions each: the menu, a slider, the drag.
TEST(ViewerStrokes, OneStrokeFillsARegionFromASeedInsideOrLaysAStrip) {
  const auto dir = test::freshTempDir("viewer-one-stroke");
  writeBullWithoutPlacements(dir);
  std::vector<Vec2> ring;  // an ellipse on the flank, drawn by hand: 40 points
  const Vec2 centre(712, 385), radii(100, 52);
  for (int k = 0; k <= 40; ++k) {
    const double a = 2 * M_PI * k / 40;
    ring.push_back(centre + Vec2(radii.x * std::cos(a), radii.y * std::sin(a)));
  }
  std::vector<Vec2> line;
  for (int k = 0; k <= 20; ++k) line.push_back({560 + 17.0 * k, 268 - 4 * std::sin(M_PI * k / 20)});
  auto points = [](const std::vector<Vec2>& v) {
    nlohmann::json j = nlohmann::json::array();
    for (const Vec2& p : v) j.push_back({p.x, p.y});
    return j;
  };
  nlohmann::json ev = nlohmann::json::array();
  ev.push_back({{"type", "wait"}, {"frames", 2}});
  ev.push_back({{"type", "button"}, {"label", "crescent-region"}});
  ev.push_back({{"type", "slider"}, {"label", "scale"}, {"value", 0.25}});
  ev.push_back({{"type", "stroke"}, {"points", points(ring)}});
  ev.push_back({{"type", "wait"}, {"frames", 2}});
  ev.push_back({{"type", "button"}, {"label", "crescent-bars"}});
  ev.push_back({{"type", "slider"}, {"label", "scale"}, {"value", 0.15}});
  ev.push_back({{"type", "stroke"}, {"points", points(line)}});
  ev.push_back({{"type", "wait"}, {"frames", 2}});
  std::ofstream(dir / "events.json") << nlohmann::json{{"events", ev}}.dump(1);
  const auto r = test::runCli("xvfb-run -a " + std::string(JZ_BINARY) + " -v view " + (dir / "bull.scene.json").string() +
                                  " --replay " + (dir / "events.json").string() + " --save " +
                                  (dir / "out.scene.json").string() + " --export " + (dir / "cut.obj").string() + " --exit",
                              true, true);
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_EQ(r.output.find("is not cut"), std::string::npos) << r.output;

  const scene::Scene out = io::readScene(dir / "out.scene.json");
  const surface::Mesh base = io::readMesh(io::resolveMeshPath(dir / "out.scene.json", out));
  ASSERT_EQ(out.placements.size(), 2u);
  const scene::Placement& fill = out.placements[0];
  EXPECT_EQ(fill.pattern, "crescent-region");
  EXPECT_EQ(fill.region.mode, scene::RegionMode::Boundary);
  ASSERT_GE(fill.region.boundary.size(), 8u) << "the drag's shape is kept";
  EXPECT_LE(fill.region.boundary.size(), 64u) << "simplified";
  // Every boundary point lies on what was drawn; the seed well inside it.
  auto nearRing = [&](const Vec2& q) {
    double best = 1e9;
    for (std::size_t k = 0; k + 1 < ring.size(); ++k) {
      const Vec2 e = ring[k + 1] - ring[k];
      const double t = std::clamp(glm::dot(q - ring[k], e) / glm::dot(e, e), 0.0, 1.0);
      best = std::min(best, glm::length(q - (ring[k] + t * e)));
    }
    return best;
  };
  for (const auto& a : fill.region.boundary) {
    ASSERT_TRUE(a.surface.has_value());
    EXPECT_LT(nearRing(pixelOf(base, out.camera, a)), 4.0);
  }
  ASSERT_TRUE(fill.anchor.surface.has_value());
  const Vec2 seed = pixelOf(base, out.camera, fill.anchor);
  const Vec2 d = (seed - centre) / radii;
  EXPECT_LT(glm::length(d), 0.5) << "the seed is inside, far from the boundary drawn";
  EXPECT_GT(nearRing(seed), 0.5 * radii.y);
  const scene::Placement& bars = out.placements[1];
  EXPECT_EQ(bars.pattern, "crescent-bars");
  EXPECT_EQ(bars.region.mode, scene::RegionMode::Strip);
  ASSERT_GE(bars.region.curve.size(), 2u);
  EXPECT_LT(glm::length(pixelOf(base, out.camera, bars.region.curve.front()) - line.front()), 4.0);
  EXPECT_LT(glm::length(pixelOf(base, out.camera, bars.region.curve.back()) - line.back()), 4.0);
  // Both cut: many crescents in the flank, bars along the back, and the mesh is manifold.
  const auto topo = surface::analyzeTopology(io::readMesh(dir / "cut.obj"));
  EXPECT_TRUE(topo.isManifold());
  EXPECT_GT(topo.boundaryLoops, 15u);
}

// Patterns placed along curves and inside drawn regions (§4.2), through the engine:
// crescent-bars and free-line along a strip, crescent-region filling a drawn boundary, a
// geodesic circle; every cut is a manifold with one new border loop per pattern loop.
// The scene format's region keys and their errors (key paths).
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <set>

#include "core/error.h"
#include "io/mesh_io.h"
#include "io/scene_json.h"
#include "io/svg_reader.h"
#include "pattern/svg_design.h"
#include "pattern/pattern_registry.h"
#include "scene/curve_placement.h"
#include "scene/curve_resolution.h"
#include "scene/engine.h"
#include "surface/primitives.h"
#include "surface/topology.h"
#include "surface/triangle_geometry.h"
#include "cow_strokes.h"
#include "test_support.h"

using namespace jz;

namespace {

scene::Anchor at(int face, Vec3 bary) {
  scene::Anchor a;
  a.surface = scene::SurfaceAnchor{face, bary};
  return a;
}

using test::cowBack;
using test::cowFlankLoop;
using test::cowLeg;

scene::Anchor near(const surface::Mesh& m, const Vec3& p) { return test::nearestAnchor(m, p); }

struct Cut {
  surface::TopologyReport topo;
  std::vector<scene::PlacementStatus> status;
};

Cut cutScene(const surface::Mesh& base, scene::Scene doc) {
  scene::resolveSurfaceCurves(base, doc);
  std::vector<scene::SurfaceAnchor> anchors;
  for (const auto& p : doc.placements) anchors.push_back(*p.anchor.surface);
  scene::Engine engine(base);
  engine.update(doc, anchors);
  return {surface::analyzeTopology(engine.exportMesh()), engine.status()};
}

scene::Placement stripPlacement(const std::string& pattern, std::vector<scene::Anchor> curve, double width) {
  scene::Placement p;
  p.pattern = pattern;
  p.region.mode = scene::RegionMode::Strip;
  p.region.curve = std::move(curve);
  p.region.width = width;
  p.anchor = p.region.curve.front();
  return p;
}

}  // namespace

TEST(CurvePlacement, CrescentBarsAlongTheBackCutOneLoopPerBar) {
  const surface::Mesh cow = io::readMesh(test::dataPath("cgal_cow.obj"));
  scene::Scene doc;
  scene::Placement p = stripPlacement("crescent-bars", cowBack(cow), 0.11);
  p.params = {{"count", 7}, {"d_s", 0.05}, {"l_s", 0.07}, {"l_w", 0.012}, {"camber", 0.25}};
  doc.placements.push_back(p);
  const Cut c = cutScene(cow, doc);
  EXPECT_TRUE(c.topo.isManifold());
  EXPECT_EQ(c.topo.boundaryLoops, 7u);
  EXPECT_EQ(c.status[0].report.patternLoops, 7u);
}

TEST(CurvePlacement, BarsStandAcrossTheCurveInTheChart) {
  // In the chart the bars of crescent-bars are perpendicular to the curve's image: the
  // crescent tips (farthest points of each loop from the line) sit at +-l_s/2 across it.
  const surface::Mesh cow = io::readMesh(test::dataPath("cgal_cow.obj"));
  scene::Scene doc;
  scene::Placement p = stripPlacement("crescent-bars", cowBack(cow), 0.11);
  p.params = {{"count", 5}, {"d_s", 0.06}, {"l_s", 0.07}, {"l_w", 0.012}, {"camber", 0.0001}};
  doc.placements.push_back(p);
  scene::resolveSurfaceCurves(cow, doc);
  const scene::PreparedPlacement prep = scene::preparePlacement(cow, doc.placements[0], *p.anchor.surface);
  ASSERT_GT(prep.curveInChart.size(), 10u);
  ASSERT_EQ(prep.patternInChart.size(), 5u);
  for (const auto& poly : prep.patternInChart) {
    // Nearest curve point to the loop's centre, and the curve's direction there.
    Vec2 c(0);
    for (const Vec2& v : poly.outer) c += v;
    c /= double(poly.outer.size());
    std::size_t best = 1;
    for (std::size_t i = 1; i + 1 < prep.curveInChart.size(); ++i)
      if (glm::length(prep.curveInChart[i] - c) < glm::length(prep.curveInChart[best] - c)) best = i;
    const Vec2 dir = glm::normalize(prep.curveInChart[best + 1] - prep.curveInChart[best - 1]);
    EXPECT_LT(glm::length(prep.curveInChart[best] - c), 0.01) << "the bar is centred on the curve";
    double along = 0, across = 0;
    for (const Vec2& v : poly.outer) {
      along = std::max(along, std::abs(glm::dot(v - c, dir)));
      across = std::max(across, std::abs(cross2(dir, v - c)));
    }
    EXPECT_NEAR(across, 0.035, 0.004) << "half a bar across the curve";
    EXPECT_LT(along, 0.012) << "thin along the curve";
  }
  // Every face the region read is reported (the engine's dependencies), sorted.
  EXPECT_TRUE(std::is_sorted(prep.visited.begin(), prep.visited.end()));
  for (surface::FaceId f : prep.chart.faces)
    EXPECT_TRUE(std::binary_search(prep.visited.begin(), prep.visited.end(), f));
}

TEST(CurvePlacement, FreeLineDownALegCutsOneLoop) {
  const surface::Mesh cow = io::readMesh(test::dataPath("cgal_cow.obj"));
  scene::Scene doc;
  scene::Placement p = stripPlacement("free-line", cowLeg(cow), 0.03);
  p.params = {{"w_f", 0.012}, {"taper", 0.3}};
  doc.placements.push_back(p);
  const Cut c = cutScene(cow, doc);
  EXPECT_TRUE(c.topo.isManifold());
  EXPECT_EQ(c.topo.boundaryLoops, 1u);
}

TEST(CurvePlacement, CrescentRegionFillsADrawnRegionOnTheFlank) {
  const surface::Mesh cow = io::readMesh(test::dataPath("cgal_cow.obj"));
  scene::Scene doc;
  scene::Placement p;
  p.pattern = "crescent-region";
  p.params = {{"d_s", 0.025}, {"l_cs", 0.04}, {"l_w", 0.012}, {"gap", 0.008}, {"camber", 0.3}};
  p.region.mode = scene::RegionMode::Boundary;
  p.region.boundary = cowFlankLoop(cow);
  p.anchor = near(cow, {-0.04, 0.07, 0.127});  // the seed, inside the loop
  doc.placements.push_back(p);
  {
    scene::Scene d = doc;
    scene::resolveSurfaceCurves(cow, d);
    const auto prep = scene::preparePlacement(cow, d.placements[0], *d.placements[0].anchor.surface);
    const auto outline = scene::chartOutline(prep.chart);
    geom2::Box2 box;
    for (const Vec2& v : outline) box.extend(v);
    // Rows of crescents (Fig. 4b): crescent centres on at least three rows d_s apart, every
    // crescent inside the region's chart outline.
    std::set<long> rows;
    for (const auto& poly : prep.patternInChart) {
      Vec2 c(0);
      for (const Vec2& v : poly.outer) {
        c += v;
        EXPECT_TRUE(geom2::contains(outline, v));
      }
      c /= double(poly.outer.size());
      rows.insert(std::lround(c.y / 0.025));
    }
    EXPECT_GE(rows.size(), 3u);
  }
  const Cut c = cutScene(cow, doc);
  EXPECT_TRUE(c.topo.isManifold());
  const std::size_t loops = c.status[0].report.patternLoops;
  EXPECT_GE(loops, 5u) << "the region is filled with rows of crescents";
  EXPECT_EQ(c.topo.boundaryLoops, loops);
}

TEST(CurvePlacement, GeodesicCircleCutsLikeTheEuclideanOneOnAFlatPatch) {
  const surface::Mesh sphere = surface::makeIcosphere(5);
  for (const scene::RegionDistance d : {scene::RegionDistance::Euclidean, scene::RegionDistance::Geodesic}) {
    scene::Scene doc;
    scene::Placement p;
    p.pattern = "eye1";
    p.scale = 0.2;
    p.region.distance = d;
    p.anchor = at(100, Vec3(1.0 / 3));
    doc.placements.push_back(p);
    const Cut c = cutScene(sphere, doc);
    EXPECT_TRUE(c.topo.isManifold()) << scene::toString(d);
    EXPECT_EQ(c.topo.boundaryLoops, c.status[0].report.patternLoops) << scene::toString(d);
  }
}

// Growth stops before a region covers more than a quarter of the model, for the geodesic
// circle as for the Euclidean one: on a 2 x 2 sheet a circle of radius 0.5 does not fit a
// region of k = 1 (its rim is the region's border), and k = 1.5 would cover 44% of the sheet;
// given k = 1.5 at once (no growth) it is cut.
TEST(CurvePlacement, ACircleRegionGrowsNoFurtherThanAQuarterOfTheModel) {
  const surface::Mesh sheet = surface::makeGrid(60, 2.0);
  for (const scene::RegionDistance d : {scene::RegionDistance::Euclidean, scene::RegionDistance::Geodesic}) {
    scene::Placement p;
    p.pattern = "circle";
    p.params = {{"r", 0.5}};
    p.scale = 1;
    p.region.distance = d;
    p.region.k = 1;
    p.anchor = test::nearestAnchor(sheet, Vec3(0));
    scene::Scene grown;
    grown.placements = {p};
    scene::EngineOptions keepGoing;
    keepGoing.keepGoing = true;
    scene::Engine engine(sheet, keepGoing);
    engine.update(grown, {*p.anchor.surface});
    EXPECT_FALSE(engine.status()[0].cut) << scene::toString(d);
    EXPECT_NE(engine.status()[0].error().find("more than 25% of the model"), std::string::npos)
        << scene::toString(d) << ": " << engine.status()[0].error();
    scene::Scene given = grown;
    given.placements[0].region.k = 1.5;
    const Cut cut = cutScene(sheet, given);
    EXPECT_TRUE(cut.status[0].cut) << scene::toString(d) << ": " << cut.status[0].error();
  }
}

// An SVG design inside a drawn region: laid out at the seed in the region's chart,
// cut with one loop per shape; along a strip it is refused with a message saying what to use.
TEST(CurvePlacement, SvgDesignGoesInsideADrawnRegionNotAlongAStrip) {
  const surface::Mesh cow = io::readMesh(test::dataPath("cgal_cow.obj"));
  auto design = std::make_shared<const pattern::SvgDesign>(io::svgDesignFromText(
      "<svg xmlns='http://www.w3.org/2000/svg'><circle cx='0' cy='0' r='1'/><circle cx='3' cy='0' r='1'/>"
      "<rect x='-1' y='2' width='5' height='0.8'/></svg>",
      "d.svg"));
  scene::Placement p;
  p.pattern = "svg";
  p.svg = "d.svg";
  p.svgDesign = design;
  p.params = {{"size", 1}};
  p.scale = 0.06;  // sampling tolerance 0.002 * scale
  p.region.mode = scene::RegionMode::Boundary;
  p.region.boundary = cowFlankLoop(cow);
  p.anchor = test::cowFlankSeed(cow);
  scene::Scene doc;
  doc.placements = {p};
  const Cut c = cutScene(cow, doc);
  EXPECT_TRUE(c.topo.isManifold());
  EXPECT_EQ(c.status[0].report.patternLoops, 3u);
  EXPECT_EQ(c.topo.boundaryLoops, 3u);
  // The design's area (two circles and a bar, scaled so its larger side is 0.06), within
  // what sampling to the tolerance may take away (perimeter * tolerance).
  const double unit = 0.06 / 5;
  EXPECT_NEAR(c.status[0].report.patternArea, unit * unit * (2 * kPi + 4), unit * (4 * kPi + 11.6) * 0.002 * 0.06);

  scene::Placement strip = p;
  strip.region.mode = scene::RegionMode::Strip;
  strip.region.width = 0.1;
  strip.region.curve = cowBack(cow);
  strip.anchor = strip.region.curve.front();
  doc.placements = {strip};
  scene::resolveSurfaceCurves(cow, doc);
  try {
    (void)scene::preparePlacement(cow, doc.placements[0], *doc.placements[0].anchor.surface);
    FAIL() << "an SVG design does not follow a curve";
  } catch (const Error& e) {
    EXPECT_EQ(e.code(), ErrorCode::InvalidArgument);
    EXPECT_NE(std::string(e.what()).find("does not follow a curve"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("boundary"), std::string::npos) << e.what();
  }
}

// A drawn region or a geodesic circle that reaches a defect of the input mesh is refused like
// a circle (MeshDefect, naming the vertex), not charted across it.
TEST(CurvePlacement, RegionsThatReachAMeshDefectAreRefused) {
  const surface::Mesh m = io::readMesh(test::dataPath("defect_cow.obj"));
  ASSERT_TRUE(m.touchesDefect(0));
  // A face a few rings from face 0 (the fin's face), for the strip's second point: a breadth-
  // first walk, the first clean face of the fourth ring.
  std::set<surface::FaceId> seen{0};
  std::vector<surface::FaceId> ring{0};
  for (int r = 0; r < 4; ++r) {
    std::vector<surface::FaceId> next;
    for (surface::FaceId f : ring)
      for (surface::FaceId g : m.faceNeighbors(f))
        if (g != surface::kInvalid && seen.insert(g).second) next.push_back(g);
    ring = next;
  }
  surface::FaceId far = 0;
  for (surface::FaceId f : ring)
    if (!m.touchesDefect(f)) far = f;
  ASSERT_NE(far, 0);
  scene::Placement geodesic;
  geodesic.pattern = "eye1";
  geodesic.scale = 0.03;
  geodesic.region.distance = scene::RegionDistance::Geodesic;
  geodesic.anchor = at(0, Vec3(1.0 / 3));
  scene::Placement strip = stripPlacement("free-line", {at(0, Vec3(1.0 / 3)), at(far, Vec3(1.0 / 3))}, 0.04);
  strip.params = {{"w_f", 0.005}};
  for (const scene::Placement& p : {geodesic, strip}) {
    scene::Scene doc;
    doc.placements = {p};
    scene::resolveSurfaceCurves(m, doc);
    try {
      (void)scene::preparePlacement(m, doc.placements[0], *doc.placements[0].anchor.surface);
      ADD_FAILURE() << p.pattern << ": no error";
    } catch (const Error& e) {
      EXPECT_EQ(e.code(), ErrorCode::MeshDefect) << e.what();
      EXPECT_NE(std::string(e.what()).find("defect of the input mesh at vertex"), std::string::npos) << e.what();
    }
  }
}

TEST(CurvePlacement, PatternsThatDoNotFollowCurvesSaySo) {
  const surface::Mesh cow = io::readMesh(test::dataPath("cgal_cow.obj"));
  scene::Scene doc;
  doc.placements.push_back(stripPlacement("eye1", cowBack(cow), 0.1));
  scene::resolveSurfaceCurves(cow, doc);
  try {
    (void)scene::preparePlacement(cow, doc.placements[0], *doc.placements[0].anchor.surface);
    FAIL();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("does not follow a curve"), std::string::npos) << e.what();
  }
  // And a pattern given points it does not use refuses them instead of ignoring them.
  pattern::PatternInput in;
  in.points = {{0, 0}, {1, 0}};
  EXPECT_THROW((void)pattern::buildPattern("eye1", in), Error);
  // crescent-region takes its outline from points (a flat sheet).
  in.points = {{-1, -0.6}, {1, -0.6}, {1, 0.6}, {-1, 0.6}};
  const auto set = pattern::buildPattern("crescent-region", in);
  EXPECT_GT(set.size(), 20u);
  for (const auto& poly : set)
    for (const Vec2& v : poly.outer) EXPECT_LE(std::abs(v.x), 1.0);
}

namespace {

std::string sceneError(const std::string& region) {
  const std::string text = R"({"mesh": "m.obj", "camera": {"eye": [0, 0, 3], "target": [0, 0, 0],
    "width": 64, "height": 64}, "placements": [{"pattern": "crescent-bars", "region": )" +
                           region + "}]}";
  try {
    (void)io::sceneFromJson(nlohmann::json::parse(text), "s.json");
  } catch (const Error& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST(SceneRegions, RegionKeysRoundTripAndErrorsNameTheKeyPath) {
  const std::string text = R"({"mesh": "m.obj", "camera": {"eye": [0, 0, 3], "target": [0, 0, 0],
    "width": 64, "height": 64}, "placements": [
      {"pattern": "crescent-bars", "region": {"mode": "strip", "width": 0.1, "distance": "euclidean",
        "curve": [[10, 10], [20, 12], [30, 20]]}},
      {"pattern": "crescent-region", "region": {"mode": "boundary", "seed": {"face": 3},
        "boundary": [{"face": 1, "barycentric": [1, 0, 0]}, {"face": 2}, {"face": 5}]}}]})";
  const scene::Scene s = io::sceneFromJson(nlohmann::json::parse(text), "s.json");
  ASSERT_EQ(s.placements.size(), 2u);
  EXPECT_EQ(s.placements[0].region.mode, scene::RegionMode::Strip);
  EXPECT_EQ(s.placements[0].region.curve.size(), 3u);
  EXPECT_TRUE(s.placements[0].anchor.pixel.has_value());  // defaults to the curve's first point
  EXPECT_EQ(s.placements[1].anchor.surface->face, 3);     // the seed
  const scene::Scene back = io::sceneFromJson(io::sceneToJson(s), "again");
  EXPECT_EQ(back.placements[0].region, s.placements[0].region);
  EXPECT_EQ(back.placements[1].region, s.placements[1].region);
  EXPECT_EQ(back.placements[1].anchor, s.placements[1].anchor);

  EXPECT_NE(sceneError(R"({"mode": "strip", "curve": [[1, 1], [5, 5]]})").find("placements[0].region.width"), std::string::npos);
  EXPECT_NE(sceneError(R"({"mode": "strip", "width": 0.1, "curve": [[1, 1]]})").find("placements[0].region.curve"), std::string::npos);
  EXPECT_NE(sceneError(R"({"mode": "strip", "width": 0.1, "curve": [[1, 1], [99, 5]]})").find("placements[0].region.curve[1]"), std::string::npos);
  EXPECT_NE(sceneError(R"({"mode": "strip", "width": 0.1, "curve": [[1, 1], {"face": 2}]})").find("mixes pixels"), std::string::npos);
  EXPECT_NE(sceneError(R"({"mode": "boundary", "boundary": [[1, 1], [5, 5], [9, 1]]})").find("placements[0].region.seed"), std::string::npos);
  EXPECT_NE(sceneError(R"({"mode": "circle", "width": 0.1})").find("placements[0].region.width: only goes with"), std::string::npos);
  EXPECT_NE(sceneError(R"({"mode": "spiral"})").find("placements[0].region.mode"), std::string::npos);
  EXPECT_NE(sceneError(R"({"distance": "manhattan"})").find("placements[0].region.distance"), std::string::npos);
}

// A strip too narrow for its bars is widened (x1.25 per step) while the next strip stays within
// automatic growth's face budget (scene/growth_cap.h); past it the refusal names the width to
// set, and setting the widths it names reaches the strip automatic widening cuts.
TEST(CurvePlacement, AStripIsWidenedWithinTheFaceBudgetAndTheWidthItNamesIsCharted) {
  const surface::Mesh cow = io::readMesh(test::dataPath("cgal_cow.obj"));
  scene::Scene doc;
  scene::Placement p = stripPlacement("crescent-bars", cowBack(cow), 0.05);
  p.params = {{"count", 7}, {"d_s", 0.05}, {"l_s", 0.07}, {"l_w", 0.012}, {"camber", 0.25}};
  doc.placements.push_back(p);
  scene::resolveSurfaceCurves(cow, doc);
  const scene::SurfaceAnchor at = *p.anchor.surface;
  const scene::PreparedPlacement widened = scene::preparePlacement(cow, doc.placements[0], at);
  ASSERT_EQ(widened.report.note, "strip widened to 0.078125 so that the pattern fits");
  scene::PlaceOptions o;
  o.growFaceBudget = 1;  // no strip may be widened
  std::vector<std::string> named;
  for (int tries = 0; tries < 4; ++tries) {
    try {
      const scene::PreparedPlacement asked = scene::preparePlacement(cow, doc.placements[0], at, o);
      EXPECT_EQ(asked.patternInChart.size(), widened.patternInChart.size());
      EXPECT_EQ(asked.report.regionFaces, widened.report.regionFaces);
      break;
    } catch (const Error& e) {
      const std::string why = e.what(), key = "set region.width = ";
      const auto pos = why.find(key);
      ASSERT_NE(pos, std::string::npos) << why;
      const auto from = pos + key.size();
      named.push_back(why.substr(from, why.find(' ', from) - from));
      doc.placements[0].region.width = std::stod(named.back());
    }
  }
  EXPECT_EQ(named, (std::vector<std::string>{"0.0625", "0.078125"}));
}

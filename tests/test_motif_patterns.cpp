// The motifs placed on their own (crescent, circle, triangle: Fig. 2/3, §3.3) cut into a flat
// sheet remove exactly their area, which is the closed form (up to the circle's sampling); and
// the saw-tooth follows a central line: points in its own plane, or a strip drawn on the cow.
#include <gtest/gtest.h>

#include <cmath>

#include "io/mesh_io.h"
#include "pattern/crescent.h"
#include "pattern/pattern_registry.h"
#include "pattern/piece_check.h"
#include "scene/curve_resolution.h"
#include "scene/engine.h"
#include "scene/place_pattern.h"
#include "surface/primitives.h"
#include "surface/topology.h"
#include "cow_strokes.h"
#include "mesh_checks.h"
#include "test_support.h"

using namespace jz;

TEST(MotifPatterns, EachMotifCutIntoASheetRemovesItsClosedFormArea) {
  const surface::Mesh sheet = surface::makeGrid(40, 4.0, 0.25);
  const surface::FaceId face = test::nearestFace(sheet, Vec3(0.05, -0.03, 0));
  struct Case {
    const char* id;
    std::map<std::string, double> params;
    double area;   // closed form, pattern units (scale 1)
    double slack;  // how far sampling may take it from the closed form (relative)
  };
  const double lcs = 0.5, lw = 0.08, r = 0.2, wt = 0.3, ht = 0.4;
  const std::vector<Case> cases = {
      {"crescent", {{"l_cs", lcs}, {"h_cs", 0.1}, {"l_w", lw}, {"theta", 30}}, 0.625 * lw * lcs, 3e-3},
      {"circle", {{"r", r}}, kPi * r * r, 2e-2},
      {"triangle", {{"w_t", wt}, {"h_t", ht}, {"theta", -40}}, 0.5 * wt * ht, 1e-12},
  };
  for (const Case& c : cases) {
    SCOPED_TRACE(c.id);
    scene::Placement p;
    p.pattern = c.id;
    p.params = c.params;
    p.scale = 1.0;
    const scene::PlaceResult res = scene::placePattern(sheet, p, {face, Vec3(0.2, 0.5, 0.3)}, {});
    EXPECT_EQ(res.report.patternLoops, 1u);
    // The cut removes the polygon's area exactly (a flat chart is an isometry) ...
    EXPECT_NEAR(res.cut.removedArea, res.report.patternArea, 1e-9);
    EXPECT_NEAR(test::totalArea(sheet) - test::totalArea(res.cut.mesh), res.report.patternArea, 1e-9);
    // ... and the polygon is the motif: its closed-form area, up to the sampling's share (a
    // circle's inscribed polygon only loses area).
    EXPECT_NEAR(res.report.patternArea, c.area, c.slack * c.area);
    if (std::string(c.id) == "circle") {
      EXPECT_LT(res.report.patternArea, c.area);
    }
    EXPECT_EQ(surface::analyzeTopology(res.cut.mesh).boundaryLoops, 2u);  // the sheet's border and the hole
  }
  // The crescent turns with theta: its bulge, at theta 90 straight up, at theta 0 to the right.
  pattern::PatternInput in;
  in.params = pattern::resolveParams("crescent", {{"theta", 0}});
  const geom2::Box2 right = geom2::bounds(pattern::buildPattern("crescent", in));
  EXPECT_GT(right.hi.x, 0.05);
  EXPECT_NEAR(right.lo.x, 0.0, 1e-9);  // the base on the y axis, centred on the anchor
}

TEST(MotifPatterns, TheSawtoothFollowsACentralLine) {
  // Points on a half circle of radius 1: the back bends with it, one hole, the teeth outside.
  pattern::PatternInput in;
  for (int i = 0; i <= 6; ++i) {
    const double a = kPi * (1 - i / 6.0);
    in.points.push_back({std::cos(a), std::sin(a)});
  }
  in.params = pattern::resolveParams("sawtooth", {{"n_t", 7}, {"l_w", 0.1}, {"w_t", 0.08}, {"h_t", 0.12}});
  const geom2::PolygonSet along = pattern::buildPattern("sawtooth", in);
  ASSERT_EQ(along.size(), 1u);
  EXPECT_TRUE(along[0].holes.empty());
  // Every point of the outline lies within the back's half width plus a tooth of the arc: the
  // band follows the line, and the teeth stand on its left (outside the arc, since the line
  // runs clockwise from (-1, 0) over the top to (1, 0)? left of that is inside: check both).
  double inner = 1e9, outer = 0;
  for (const Vec2& v : along[0].outer) {
    const double d = glm::length(v);
    inner = std::min(inner, d), outer = std::max(outer, d);
  }
  EXPECT_GT(inner, 1 - 0.05 - 0.12 - 1e-6);
  EXPECT_LT(outer, 1 + 0.05 + 0.12 + 1e-6);
  // The teeth are on one side only: the far side from them is the band alone (half width).
  EXPECT_TRUE(inner > 1 - 0.05 - 1e-6 || outer < 1 + 0.05 + 1e-6) << inner << " " << outer;
  // Without points, the crescent back of Fig. 7.
  pattern::PatternInput plain;
  plain.params = in.params;
  EXPECT_GT(std::abs(geom2::area(pattern::buildPattern("sawtooth", plain)) - geom2::area(along)), 1e-3);
}

TEST(MotifPatterns, SawtoothFurAlongAStripDrawnOnTheCow) {
  const surface::Mesh cow = io::readMesh(test::dataPath("cgal_cow.obj"));
  scene::Placement fur;
  fur.pattern = "sawtooth";
  fur.params = {{"l_w", 0.12}, {"n_t", 9}, {"w_t", 0.1}, {"h_t", 0.15}};
  fur.scale = 0.1;
  fur.region.mode = scene::RegionMode::Strip;
  fur.region.width = 0.09;
  fur.region.curve = test::cowBack(cow);
  fur.anchor = fur.region.curve.front();
  scene::Scene doc;
  doc.placements = {fur};
  scene::resolveSurfaceCurves(cow, doc);
  scene::Engine engine(cow);
  ASSERT_NO_THROW(engine.update(doc, {*fur.anchor.surface}));
  ASSERT_TRUE(engine.status()[0].cut) << engine.status()[0].error();
  const scene::PlaceReport& r = engine.status()[0].report;
  EXPECT_EQ(r.patternLoops, 1u);  // the back and its teeth, one hole
  EXPECT_GE(r.areaRatio, 0.67);
  EXPECT_LE(r.areaRatio, 1.5);
  const auto topo = surface::analyzeTopology(engine.exportMesh());
  EXPECT_TRUE(topo.isManifold());
  EXPECT_EQ(topo.boundaryLoops, surface::analyzeTopology(cow).boundaryLoops + 1);
  EXPECT_EQ(topo.components, surface::analyzeTopology(cow).components);
}

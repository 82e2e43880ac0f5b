// A placement whose region grows (scene/place_pattern.cpp, §4.1's k times 1.5 per step): a
// growth step whose region is the one charted last is not charted again (the same region is
// refused the same way), but the growth goes on, so the refusal names the same cause and the
// same k as charting every step would, and a placement that needs a larger region is still cut.
// Growth stops before a region past PlaceOptions::growFaceBudget faces (scene/growth_cap.h),
// for the Euclidean and the geodesic circle; the refusal says which k to set, and that k cuts.
#include <gtest/gtest.h>

#include <cmath>

#include "core/error.h"
#include "io/mesh_io.h"
#include "scene/engine.h"
#include "scene/place_pattern.h"
#include "surface/region.h"
#include "test_support.h"

using namespace jz;

namespace {

scene::Placement placement(const char* pattern, double scale, double rotationDeg) {
  scene::Placement p;
  p.pattern = pattern;
  p.scale = scale;
  p.rotationDeg = rotationDeg;
  return p;
}

std::string refusal(const surface::Mesh& mesh, const scene::Placement& p, const scene::SurfaceAnchor& a,
                    const scene::PlaceOptions& o) {
  try {
    scene::placePattern(mesh, p, a, o);
  } catch (const Error& e) {
    EXPECT_EQ(e.code(), ErrorCode::PatternDoesNotFit) << e.what();
    return e.what();
  }
  return "cut";
}

std::vector<surface::FaceId> grown(const surface::Mesh& mesh, surface::FaceId seed, const Vec3& centre, double r) {
  surface::Region region = surface::growCircularRegion(mesh, seed, centre, r);
  surface::fillRegionHoles(mesh, region, std::max<std::size_t>(8, region.faces.size() / 8));
  surface::sortCanonically(mesh, region.faces);
  return region.faces;
}

}  // namespace

TEST(FailingPlacement, ARegionThatStopsGrowingIsRefusedForWhatItsChartDoes) {
  // A flower larger than the small open part of blobby it is anchored on: from k = 2.25 on the
  // region is the whole part, and no chart of it holds the pattern.
  const surface::Mesh blobby = io::readMesh(test::dataPath("cgal_blobby_3cc.obj"));
  const scene::SurfaceAnchor anchor{493, Vec3(0.302080960245803, 0.25879821227863431, 0.43912082747556269)};
  const scene::Placement p = placement("flower", 0.22055226189182012, 58.727567782625556);
  // The pattern's radius, from the same pattern at a scale that cuts (radius goes with scale).
  const scene::Placement tiny = placement("flower", 0.01, 58.727567782625556);
  const double radius = scene::placePattern(blobby, tiny, anchor).report.patternRadius * p.scale / tiny.scale;
  const Vec3 centre = blobby.pointAt(anchor.face, anchor.bary);
  const auto at3 = grown(blobby, anchor.face, centre, 3.375 * radius);
  ASSERT_EQ(at3, grown(blobby, anchor.face, centre, 5.0625 * radius)) << "the region grows: the test needs one that does not";
  try {
    scene::placePattern(blobby, p, anchor);
    FAIL() << "cut";
  } catch (const Error& e) {
    const std::string why = e.what();
    EXPECT_EQ(e.code(), ErrorCode::PatternDoesNotFit) << why;
    // Every growth step walked (the last k), and the cause first: the pattern is not inside.
    EXPECT_NE(why.find("does not fit its surface region even at k = 5.0625: the pattern leaves its surface region"),
              std::string::npos)
        << why;
  }
}

TEST(FailingPlacement, APlacementThatNeedsALargerRegionIsStillCut) {
  // On the cow, a sawtooth whose regions at k = 1.5 and 2.25 fold or reach too far: cut at
  // k = 3.375 through the chart the policy picks there, within the guarantee.
  const surface::Mesh cow = io::readMesh(test::dataPath("cgal_cow.obj"));
  const scene::SurfaceAnchor anchor{371, Vec3(0.85108571243472397, 0.13607211248017848, 0.012842175085097551)};
  const scene::PlaceResult r = scene::placePattern(cow, placement("sawtooth", 0.046961500586341527, 308.33851120434701), anchor);
  EXPECT_DOUBLE_EQ(r.report.k, 3.375);
  EXPECT_EQ(r.report.chartMethod, "lscm, scaled over the pattern");
  const double removed = r.cut.removedArea / r.report.patternArea;
  EXPECT_GE(removed, 0.67);
  EXPECT_LE(removed, 1.5);
}

TEST(FailingPlacement, GrowthStopsBeforeARegionPastTheFaceBudgetAndTheKItNamesCuts) {
  const surface::Mesh cow = io::readMesh(test::dataPath("cgal_cow.obj"));
  const scene::SurfaceAnchor anchor{371, Vec3(0.85108571243472397, 0.13607211248017848, 0.012842175085097551)};
  scene::Placement p = placement("sawtooth", 0.046961500586341527, 308.33851120434701);
  const scene::PlaceResult free = scene::placePattern(cow, p, anchor);
  ASSERT_DOUBLE_EQ(free.report.k, 3.375);
  // A budget the region of k = 2.25 stays within but whose next region (about 2.25 times its
  // faces) is past: growth stops at 2.25, where no chart keeps the guarantee.
  const Vec3 centre = cow.pointAt(anchor.face, anchor.bary);
  const std::size_t at2 = grown(cow, anchor.face, centre, 2.25 * free.report.patternRadius).size();
  scene::PlaceOptions o;
  o.growFaceBudget = std::size_t(2.25 * double(at2)) - 1;
  const std::string why = refusal(cow, p, anchor, o);
  EXPECT_NE(why.find("even at k = 2.25:"), std::string::npos) << why;
  EXPECT_NE(why.find("the next region (region.k = 3.375, about"), std::string::npos) << why;
  EXPECT_NE(why.find("bound of " + std::to_string(o.growFaceBudget) + " faces: set region.k = 3.375"),
            std::string::npos) << why;
  // The k it names: the first region is charted whatever its size, the same cut as growing to it.
  p.region.k = 3.375;
  o.growFaceBudget = 1;
  const scene::PlaceResult asked = scene::placePattern(cow, p, anchor, o);
  EXPECT_DOUBLE_EQ(asked.report.k, 3.375);
  EXPECT_EQ(asked.report.chartMethod, free.report.chartMethod);
  EXPECT_DOUBLE_EQ(asked.cut.removedArea, free.cut.removedArea);
}

TEST(FailingPlacement, AGeodesicCircleStopsGrowingAtTheFaceBudgetToo) {
  // On the cow, a geodesic crescent cut at k = 2.25 (its region at 1.5 does not hold it).
  const surface::Mesh cow = io::readMesh(test::dataPath("cgal_cow.obj"));
  const scene::SurfaceAnchor anchor{1638, Vec3(0.11891588452272117, 0.13118473929353058, 0.74989937618374825)};
  scene::Placement p = placement("crescent", 0.18325809140990074, 270.71677275002003);
  p.region.distance = scene::RegionDistance::Geodesic;
  const scene::PlaceResult free = scene::placePattern(cow, p, anchor);
  ASSERT_DOUBLE_EQ(free.report.k, 2.25);
  scene::PlaceOptions o;
  o.growFaceBudget = 1;  // no region may grow
  const std::string why = refusal(cow, p, anchor, o);
  EXPECT_NE(why.find("geodesic region even at k = 1.5:"), std::string::npos) << why;
  EXPECT_NE(why.find("set region.k = 2.25 to chart it"), std::string::npos) << why;
  p.region.k = 2.25;
  EXPECT_DOUBLE_EQ(scene::placePattern(cow, p, anchor, o).report.k, 2.25);
}

// The engine says whether a placement it could not cut had its pattern laid out first
// (PlacementStatus::laidOut): not for one refused while it was prepared (a pattern larger than
// the model), nor for an anchor that lies in an earlier placement's hole; a cut one was.
TEST(FailingPlacement, TheEngineSaysWhetherAFailureCameBeforeTheLayout) {
  const surface::Mesh cow = io::readMesh(test::dataPath("cgal_cow.obj"));
  const scene::SurfaceAnchor anchor{371, Vec3(0.85108571243472397, 0.13607211248017848, 0.012842175085097551)};
  const scene::SurfaceAnchor elsewhere{1638, Vec3(1.0 / 3)};
  scene::Scene doc;
  doc.placements = {placement("circle", 0.03, 0), placement("circle", 0.01, 0), placement("circle", 50, 0)};
  scene::EngineOptions eo;
  eo.keepGoing = true;
  scene::Engine engine(cow, eo);
  engine.update(doc, {anchor, anchor, elsewhere});
  const auto& st = engine.status();
  ASSERT_EQ(st.size(), 3u);
  EXPECT_TRUE(st[0].cut);
  EXPECT_TRUE(st[0].laidOut);
  EXPECT_FALSE(st[1].cut);
  EXPECT_NE(st[1].error().find("hole"), std::string::npos) << st[1].error();
  EXPECT_FALSE(st[1].laidOut);
  EXPECT_FALSE(st[2].cut);
  EXPECT_EQ(st[2].errorCode(), ErrorCode::PatternDoesNotFit) << st[2].error();
  EXPECT_FALSE(st[2].laidOut);
}

// The policy computes a region's fold-free chart on a second thread while the smaller region's
// charts are computed (scene/chart_policy.cpp): the same choice, bit for bit, as one after the
// other, for a placement cut through a fold-free chart after growing, and for refusals.
TEST(FailingPlacement, TheFoldFreeChartBesideTheOthersGivesTheSameChoice) {
  const surface::Mesh cow = io::readMesh(test::dataPath("cgal_cow.obj"));
  const surface::Mesh blobby = io::readMesh(test::dataPath("cgal_blobby_3cc.obj"));
  struct Case {
    const surface::Mesh* mesh;
    scene::SurfaceAnchor anchor;
    scene::Placement p;
  };
  const std::vector<Case> cases = {
      {&cow, {371, Vec3(0.85108571243472397, 0.13607211248017848, 0.012842175085097551)},
       placement("sawtooth", 0.046961500586341527, 308.33851120434701)},
      {&blobby, {493, Vec3(0.302080960245803, 0.25879821227863431, 0.43912082747556269)},
       placement("flower", 0.22055226189182012, 58.727567782625556)},
      {&cow, {2178, Vec3(0.17364490986801684, 0.58589594904333353, 0.24045914108864963)}, placement("mouth", 0.1, 324.6)},
      {&cow, {1638, Vec3(1.0 / 3)}, placement("eye1", 0.12, 10)}};
  int fallbacks = 0;
  for (const Case& c : cases) {
    auto prepared = [&](bool concurrent) {
      scene::PlaceOptions o;
      o.concurrentCharts = concurrent;
      try {
        const scene::PreparedPlacement r = scene::preparePlacement(*c.mesh, c.p, c.anchor, o);
        std::string key = r.report.chartMethod + " k " + std::to_string(r.report.k);
        for (const Vec2& q : r.chart.uv) key.append(" ").append(std::to_string(q.x)).append(",").append(std::to_string(q.y));
        return std::make_pair(key, r.chart.uv);
      } catch (const Error& e) {
        return std::make_pair(std::string(e.what()), std::vector<Vec2>{});
      }
    };
    const auto beside = prepared(true), inTurn = prepared(false);
    EXPECT_EQ(beside.first.substr(0, 200), inTurn.first.substr(0, 200)) << c.p.pattern;
    ASSERT_EQ(beside.second.size(), inTurn.second.size());
    for (std::size_t i = 0; i < beside.second.size(); ++i) ASSERT_EQ(beside.second[i], inTurn.second[i]) << i;
    fallbacks += beside.first.find("tutte+arap") != std::string::npos || beside.first.find("does not fit") != std::string::npos;
  }
  EXPECT_GE(fallbacks, 2) << "the cases must reach the fold-free charts";
}

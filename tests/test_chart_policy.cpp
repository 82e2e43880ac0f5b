// The chart choice (scene/chart_policy.h) and its guarantee: a chart that shrinks a far part
// of the surface into the pattern is refused with the figures; a placement past the limits is
// refused, never cut; the reported hole area is the area the cut really removes; where LSCM
// of the grown region folds, placements mostly succeed through the fallback, fold-free.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>

#include "core/error.h"
#include "io/mesh_io.h"
#include "param/distortion.h"
#include "pattern/pattern_registry.h"
#include "scene/chart_policy.h"
#include "scene/place_pattern.h"
#include "surface/primitives.h"
#include "mapped_chart.h"
#include "mesh_checks.h"
#include "placements.h"
#include "test_support.h"

using namespace jz;

namespace {

using test::nearestFace;

std::vector<Vec2> circle(double r, int n) {
  std::vector<Vec2> c;
  for (int i = 0; i < n; ++i) c.push_back(r * Vec2(std::cos(2 * kPi * i / n), std::sin(2 * kPi * i / n)));
  return c;
}

}  // namespace

TEST(ChartGuarantee, RefusesAChartThatShrinksAFarPartIntoThePattern) {
  // A flat 10 x 10 sheet whose chart keeps the inner disk of radius 0.5 and squeezes the rest
  // radially by 5: a pattern of radius 1 in the chart then covers the sheet out to radius 3.
  const surface::Mesh grid = surface::makeGrid(60, 10.0, 0.2);
  const param::Chart chart = test::mappedChart(grid, [](const Vec3& p) {
    const double r = glm::length(Vec2(p.x, p.y));
    const double f = r <= 0.5 ? r : 0.5 + 0.2 * (r - 0.5);
    return r > 0 ? Vec2(p.x, p.y) * (f / r) : Vec2(0);
  });
  ASSERT_EQ(chart.flippedCount(), 0u);  // an embedding: only the guarantee can catch it
  const std::vector<std::vector<Vec2>> pattern{circle(1.0, 96)};
  const param::PatternDistortion d = param::patternDistortion(grid, chart, pattern, Vec3(0));
  EXPECT_NEAR(d.reach, 3.0, 0.05);
  EXPECT_NEAR(d.areaRatio, 9.0, 0.3);  // a disk of radius 3 against one of radius 1
  const std::string why = scene::guaranteeProblem(d, 1.0, {});
  ASSERT_FALSE(why.empty());
  EXPECT_NE(why.find("times the pattern's area"), std::string::npos) << why;
  EXPECT_NE(why.find("pattern radii"), std::string::npos) << why;
  // The same chart with the pattern inside the undistorted disk passes.
  const auto inner = param::patternDistortion(grid, chart, {circle(0.2, 64)}, Vec3(0));
  EXPECT_NEAR(inner.areaRatio, 1.0, 1e-9);
  EXPECT_EQ(scene::guaranteeProblem(inner, 0.2, {}), "");
}

TEST(ChartGuarantee, APlacementPastTheLimitsIsRefusedNotCut) {
  const surface::Mesh sphere = surface::makeIcosphere(4);
  const scene::SurfaceAnchor anchor{nearestFace(sphere, Vec3(0.3, 0.2, 0.93)), Vec3(1.0 / 3)};
  scene::PlaceOptions strict;
  strict.chartLimits.minAreaRatio = 0.3;
  strict.chartLimits.maxAreaRatio = 0.5;  // no chart of a sphere makes the hole this small
  strict.chartLimits.goodAreaLow = 0.4;
  strict.chartLimits.goodAreaHigh = 0.5;
  try {
    scene::placePattern(sphere, test::placementOf("eye1", 0.4), anchor, strict);
    FAIL() << "a placement past the limits was cut";
  } catch (const Error& e) {
    EXPECT_EQ(e.code(), ErrorCode::PatternDoesNotFit);
    EXPECT_NE(std::string(e.what()).find("times the pattern's area (allowed 0.3 to 0.5)"), std::string::npos) << e.what();
  }
  // With the default limits the same placement is cut, its hole about the pattern's size.
  const scene::PlaceResult r = scene::placePattern(sphere, test::placementOf("eye1", 0.4), anchor);
  EXPECT_NEAR(r.cut.removedArea / r.report.patternArea, 1.0, 0.2);
}

TEST(ChartGuarantee, ReportedHoleAreaIsWhatTheCutRemoves) {
  const surface::Mesh sphere = surface::makeIcosphere(4);
  for (double scale : {0.1, 0.4, 0.8}) {
    const scene::SurfaceAnchor anchor{nearestFace(sphere, glm::normalize(Vec3(0.5, -0.2, 0.7))), Vec3(0.2, 0.3, 0.5)};
    const scene::PlaceResult r = scene::placePattern(sphere, test::placementOf("eye1", scale), anchor);
    EXPECT_NEAR(r.report.holeArea, r.cut.removedArea, 1e-6 * r.cut.removedArea) << scale;
    EXPECT_NEAR(r.report.areaRatio, r.cut.removedArea / r.report.patternArea, 1e-6) << scale;
    EXPECT_GE(r.report.areaRatio, 0.67);
    EXPECT_LE(r.report.areaRatio, 1.5);
    EXPECT_LE(r.report.reach, 1.25);
    EXPECT_GT(r.report.minScale, 0);
    EXPECT_GE(r.report.maxScale, r.report.minScale);
    EXPECT_FALSE(r.report.chartMethod.empty());
  }
}

TEST(ChartPolicy, FallsBackWhereLscmOfTheGrownRegionFolds) {
  // Eyes of radius 0.06 of the diagonal at every 101st face of the cow: where the choice
  // before (LSCM of the grown region only) refuses because the chart folds, the policy must
  // cut through a fold-free chart of the pattern's size, or refuse naming why.
  const surface::Mesh cow = io::readMesh(test::dataPath("cgal_cow.obj"));
  const double diag = cow.bounds().diagonal();
  scene::Placement p = test::placementOf("eye1", 1.0);
  pattern::PatternInput unit;
  unit.tolerance = 0.002;
  unit.minFeature = 0.01;
  p.scale = 0.06 * diag / geom2::radiusAboutOrigin(pattern::buildPattern("eye1", unit));
  scene::PlaceOptions before;
  before.lscmOnlyCharts = true;
  std::size_t folded = 0, rescued = 0;
  for (std::size_t f = 0; f < cow.faceCount(); f += 101) {
    const scene::SurfaceAnchor anchor{surface::FaceId(f), Vec3(1.0 / 3)};
    try {
      scene::preparePlacement(cow, p, anchor, before);
      continue;
    } catch (const Error& e) {
      if (std::string(e.what()).find("folds over") == std::string::npos) continue;
    }
    ++folded;
    try {
      const scene::PreparedPlacement prep = scene::preparePlacement(cow, p, anchor);
      EXPECT_EQ(prep.chart.flippedCount(), 0u) << f;
      EXPECT_NE(prep.report.chartMethod, "lscm") << f;
      EXPECT_LE(prep.report.areaRatio, 1.5) << f;
      EXPECT_LE(prep.report.reach, 1.25) << f;
      EXPECT_NE(prep.report.note.find("LSCM's chart folds over"), std::string::npos) << prep.report.note;
      ++rescued;
    } catch (const Error& e) {
      EXPECT_EQ(e.code(), ErrorCode::PatternDoesNotFit) << e.what();
    }
  }
  ASSERT_GE(folded, 2u);  // else the test shows nothing
  // Some are out of reach of any chart within the guarantee (an eye this size on the tip of
  // a leg: the fold-free chart of the smaller region misses the clearance, the larger ones
  // remove 2-10 times the pattern's area); most are not.
  EXPECT_GE(rescued * 2, folded) << rescued << " of " << folded;
}

TEST(ChartGuarantee, RandomPlacementsOnTheTestMeshesKeepIt) {
  // Fixed seed; area-weighted anchors, scales 1-10% of the diagonal, every pattern that needs
  // no points. The guarantee is checked on what the cut really removed. (The full table over
  // more meshes and placements, before vs after, is bench/bench_charts.cpp.)
  std::size_t placements = 0, refused = 0, inBand = 0, beforeBad = 0;
  for (const char* name : {"cgal_cow.obj", "npm_bunny.obj"}) {
    const surface::Mesh mesh = io::readMesh(test::dataPath(name));
    const double diag = mesh.bounds().diagonal();
    std::mt19937 rng(99);
    auto uniform = [&] { return double(rng()) / 4294967296.0; };
    std::vector<double> cumulative;
    double total = 0;
    for (std::size_t f = 0; f < mesh.faceCount(); ++f) cumulative.push_back(total += mesh.faceArea(surface::FaceId(f)));
    std::vector<std::string> patterns;
    for (const auto& info : pattern::allPatterns())
      if (info.points != pattern::PointsUse::Stroke && !info.needsRegion) patterns.push_back(info.id);
    for (int i = 0; i < 30; ++i) {
      const auto face = surface::FaceId(std::min<std::size_t>(
          std::lower_bound(cumulative.begin(), cumulative.end(), uniform() * total) - cumulative.begin(),
          mesh.faceCount() - 1));
      double a = uniform(), b = uniform();
      if (a + b > 1) a = 1 - a, b = 1 - b;
      scene::Placement p;
      p.pattern = patterns[rng() % patterns.size()];
      p.scale = (0.01 + 0.09 * uniform()) * diag;
      p.rotationDeg = 360 * uniform();
      ++placements;
      try {  // the choice before: LSCM of the grown region, no guarantee
        scene::PlaceOptions before;
        before.lscmOnlyCharts = true;
        const scene::PlaceResult r = scene::placePattern(mesh, p, {face, Vec3(1 - a - b, a, b)}, before);
        const double ratio = r.cut.removedArea / r.report.patternArea;
        beforeBad += ratio > 1.5 || ratio < 0.67;
      } catch (const Error&) {
        ++beforeBad;
      }
      try {
        const scene::PlaceResult r = scene::placePattern(mesh, p, {face, Vec3(1 - a - b, a, b)});
        const double ratio = r.cut.removedArea / r.report.patternArea;
        EXPECT_LE(ratio, 1.5 * (1 + 1e-6)) << name << " #" << i << " " << p.pattern;
        EXPECT_LE(r.report.reach, 1.25) << name << " #" << i << " " << p.pattern;
        inBand += ratio >= 0.67 && ratio <= 1.5;
      } catch (const Error& e) {
        EXPECT_EQ(e.code() == ErrorCode::PatternDoesNotFit || e.code() == ErrorCode::NotADisk, true) << e.what();
        ++refused;
      }
    }
  }
  // The sample is one where LSCM alone goes wrong (else the checks above show nothing)...
  EXPECT_GE(beforeBad, 3u);
  // ...and the policy meets its targets: refusals <= 3%, the hole within [0.67, 1.5]
  // of the pattern's area in >= 99% of the cuts (here: every one).
  EXPECT_LE(refused * 100, placements * 3) << refused << " of " << placements << " refused";
  EXPECT_GE(inBand * 100, (placements - refused) * 99) << inBand << " of " << placements - refused;
}

TEST(ChartPolicy, CalibratesTheScaleWhereNoChartHoldsThePatternsArea) {
  // Two placements of bench_charts' sample (seed 20261215) where no chart is in the good band:
  // on the bunny every chart made the sawtooth's hole 0.55 of its area or less (the fold-free
  // chart stretches the surface under it unevenly, 0.8..2.2); on the cow every chart of the
  // eye removed more than 1.5 times its area or reached past 1.25 radii, and it was refused.
  // With the chart's scale calibrated to the pattern's area (and the region grown where the
  // hole stays small) both are cut, in the band, within the guarantee.
  struct Case {
    const char* mesh;
    const char* pattern;
    surface::FaceId face;
    Vec3 bary;
    double rotation, scale;
  };
  for (const Case& c :
       {Case{"npm_bunny.obj", "sawtooth", 543, Vec3(0.018124742433428764, 0.23089001444168389, 0.75098524312488735),
             154.51844070106745, 1.3291824891461201},
        Case{"cgal_cow.obj", "eye2", 1632, Vec3(0.07069835439324379, 0.35588292498141527, 0.57341872062534094),
             324.22080284915864, 0.045538312707797915}}) {
    const surface::Mesh mesh = io::readMesh(test::dataPath(c.mesh));
    scene::Placement p;
    p.pattern = c.pattern;
    p.scale = c.scale;
    p.rotationDeg = c.rotation;
    const scene::PlaceResult r = scene::placePattern(mesh, p, {c.face, c.bary});
    const double ratio = r.cut.removedArea / r.report.patternArea;
    EXPECT_GE(ratio, 0.67) << c.mesh << " " << r.report.chartMethod;
    EXPECT_LE(ratio, 1.5) << c.mesh << " " << r.report.chartMethod;
    EXPECT_LE(r.report.reach, 1.25) << c.mesh;
    EXPECT_NEAR(r.report.areaRatio, ratio, 1e-6) << c.mesh;  // the report tells what the cut did
  }
}

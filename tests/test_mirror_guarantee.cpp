// A mirror partner's image (scene/mirror_layout.h, useMirrorImage) is held to the guarantee
// every cut keeps: on a flat sheet the original's layout, a circle, is reflected onto the
// partner's side; declared with its own area, the image is used and the partner's figures are
// the image's; declared with a quarter of it (so the hole would be four times the pattern's
// area) the image is refused and the partner keeps its own layout, saying why; so is an image
// off the partner's surface or whose loop crosses itself there (the model not symmetric enough).
#include <gtest/gtest.h>

#include <cmath>

#include "geom2/polygon.h"
#include "scene/mirror_layout.h"
#include "surface/primitives.h"
#include "mapped_chart.h"
#include "mesh_checks.h"

using namespace jz;

namespace {

constexpr double kRadius = 0.5;

struct Sheet {
  surface::Mesh mesh = surface::makeGrid(40, 8.0, 0.2);
  scene::SurfaceAnchor at;  // the partner's anchor, right of the plane x = 0
  Vec3 anchor3{0};
};

Sheet sheet() {
  Sheet s;
  s.at.face = test::nearestFace(s.mesh, Vec3(2, 0.3, 0));
  s.anchor3 = s.mesh.pointAt(s.at.face, s.at.bary);
  return s;
}

// The original's layout: a circle of kRadius about the partner's anchor reflected in x = 0.
scene::SurfaceLayout circleLayout(const Sheet& s, double declaredArea) {
  scene::SurfaceLayout layout;
  layout.anchor = Vec3(-s.anchor3.x, s.anchor3.y, 0);
  std::vector<Vec3> loop;
  for (int i = 0; i < 96; ++i) {
    const double t = 2 * M_PI * i / 96;
    loop.push_back(layout.anchor + kRadius * Vec3(std::cos(t), std::sin(t), 0));
  }
  layout.polygons.push_back({loop});
  layout.patternArea = declaredArea;
  return layout;
}

// The partner as preparePlacement leaves it: the sheet's chart (its own x, y) and its own
// layout, a small square about the anchor.
scene::PreparedPlacement ownLayout(const Sheet& s) {
  scene::PreparedPlacement prep;
  prep.chart = test::mappedChart(s.mesh, [](const Vec3& p) { return Vec2(p.x, p.y); });
  const Vec2 c(s.anchor3.x, s.anchor3.y);
  geom2::Polygon square;
  square.outer = {c + Vec2(-0.1, -0.1), c + Vec2(0.1, -0.1), c + Vec2(0.1, 0.1), c + Vec2(-0.1, 0.1)};
  prep.patternInChart = {square};
  prep.report.patternRadius = kRadius;
  prep.report.patternArea = geom2::area(prep.patternInChart);
  prep.clearance = 0.01;
  return prep;
}

// The polygon's area as a regular 96-gon of kRadius.
const double kCircleArea = 0.5 * 96 * kRadius * kRadius * std::sin(2 * M_PI / 96);

}  // namespace

TEST(MirrorGuarantee, AnImageOfThePatternsAreaIsUsedWithItsOwnFigures) {
  const Sheet s = sheet();
  scene::PreparedPlacement prep = ownLayout(s);
  std::vector<surface::FaceId> visited;
  scene::useMirrorImage(s.mesh, circleLayout(s, kCircleArea), Vec3(0), Vec3(1, 0, 0), s.at, Vec3(0, 1, 0), true,
                        scene::ChartLimits{}, prep, visited);
  EXPECT_TRUE(prep.report.note.empty()) << prep.report.note;
  EXPECT_NEAR(geom2::area(prep.patternInChart), kCircleArea, 1e-6);
  EXPECT_NEAR(prep.report.areaRatio, 1.0, 1e-6);
  EXPECT_NEAR(prep.report.reach, 1.0, 0.02);  // the circle's rim, from its centre
}

TEST(MirrorGuarantee, AnImageThatWouldCutFourTimesThePatternsAreaIsRefused) {
  const Sheet s = sheet();
  scene::PreparedPlacement prep = ownLayout(s);
  const double ownArea = geom2::area(prep.patternInChart);
  std::vector<surface::FaceId> visited;
  scene::useMirrorImage(s.mesh, circleLayout(s, kCircleArea / 4), Vec3(0), Vec3(1, 0, 0), s.at, Vec3(0, 1, 0), true,
                        scene::ChartLimits{}, prep, visited);
  EXPECT_NE(prep.report.note.find("breaks the guarantee"), std::string::npos) << prep.report.note;
  EXPECT_NE(prep.report.note.find("4 times the pattern's area"), std::string::npos) << prep.report.note;
  EXPECT_NEAR(geom2::area(prep.patternInChart), ownArea, 1e-12);  // its own layout, unchanged
}

TEST(MirrorGuarantee, AnImageReachingFartherThanTheCircleAllowsIsRefused) {
  const Sheet s = sheet();
  scene::PreparedPlacement prep = ownLayout(s);
  prep.report.patternRadius = kRadius / 2;  // the circle's rim is 2 pattern radii out
  std::vector<surface::FaceId> visited;
  scene::useMirrorImage(s.mesh, circleLayout(s, kCircleArea), Vec3(0), Vec3(1, 0, 0), s.at, Vec3(0, 1, 0), true,
                        scene::ChartLimits{}, prep, visited);
  EXPECT_NE(prep.report.note.find("pattern radii"), std::string::npos) << prep.report.note;
  // A strip or boundary partner is held to the area alone.
  scene::PreparedPlacement strip = ownLayout(s);
  strip.report.patternRadius = kRadius / 2;
  scene::useMirrorImage(s.mesh, circleLayout(s, kCircleArea), Vec3(0), Vec3(1, 0, 0), s.at, Vec3(0, 1, 0), false,
                        scene::ChartLimits{}, strip, visited);
  EXPECT_TRUE(strip.report.note.empty()) << strip.report.note;
}

// Where the model is not symmetric enough for the image (scene/mirror_layout.h): its points
// farther than half the pattern's radius off the partner's surface, or a loop that crosses
// itself there, the partner keeps its own layout and its note says why.
TEST(MirrorGuarantee, AnImageOffThePartnersSurfaceIsNotUsed) {
  const Sheet s = sheet();
  auto lifted = [&](double dz) {
    scene::SurfaceLayout layout = circleLayout(s, kCircleArea);
    for (auto& poly : layout.polygons)
      for (Vec3& p : poly.front()) p.z += dz;
    return layout;
  };
  std::vector<surface::FaceId> visited;
  // 0.4 above the sheet (0.8 pattern radii): its own layout.
  scene::PreparedPlacement far = ownLayout(s);
  const double ownArea = geom2::area(far.patternInChart);
  scene::useMirrorImage(s.mesh, lifted(0.4), Vec3(0), Vec3(1, 0, 0), s.at, Vec3(0, 1, 0), true, scene::ChartLimits{},
                        far, visited);
  EXPECT_NE(far.report.note.find("laid out in its own region"), std::string::npos) << far.report.note;
  EXPECT_NE(far.report.note.find("off the surface"), std::string::npos) << far.report.note;
  EXPECT_NEAR(geom2::area(far.patternInChart), ownArea, 1e-12);
  // 0.2 above it (0.4 pattern radii, within the half radius allowed): the image, pressed on.
  scene::PreparedPlacement near = ownLayout(s);
  scene::useMirrorImage(s.mesh, lifted(0.2), Vec3(0), Vec3(1, 0, 0), s.at, Vec3(0, 1, 0), true, scene::ChartLimits{},
                        near, visited);
  EXPECT_TRUE(near.report.note.empty()) << near.report.note;
  EXPECT_NEAR(geom2::area(near.patternInChart), kCircleArea, 1e-6);
}

TEST(MirrorGuarantee, AnImageWhoseLoopCrossesItselfIsNotUsed) {
  const Sheet s = sheet();
  scene::SurfaceLayout layout = circleLayout(s, kCircleArea);
  std::vector<Vec3>& loop = layout.polygons.front().front();
  std::swap(loop[10], loop[60]);  // the loop now runs across itself
  scene::PreparedPlacement prep = ownLayout(s);
  const double ownArea = geom2::area(prep.patternInChart);
  std::vector<surface::FaceId> visited;
  scene::useMirrorImage(s.mesh, layout, Vec3(0), Vec3(1, 0, 0), s.at, Vec3(0, 1, 0), true, scene::ChartLimits{},
                        prep, visited);
  EXPECT_NE(prep.report.note.find("crosses itself"), std::string::npos) << prep.report.note;
  EXPECT_NEAR(geom2::area(prep.patternInChart), ownArea, 1e-12);
}

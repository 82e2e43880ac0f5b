// Mirrored placements (scene/mirror.h): on a mesh symmetric about x = 0 the partner lands on
// the mirrored face and cuts the mirrored hole; the plane is found from the model; the pair
// is one entry in the scene file; errors name the partner.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "core/error.h"
#include "io/scene_json.h"
#include "io/svg_reader.h"
#include "cow_strokes.h"
#include "mesh_checks.h"
#include "scene/curve_resolution.h"
#include "scene/engine.h"
#include "scene/mirror.h"
#include "scene/recompute.h"
#include "surface/primitives.h"
#include "test_support.h"

using namespace jz;

namespace {

// A curved sheet, exactly symmetric about x = 0 (positions and triangulation): cells right of
// the plane are split along one diagonal, their mirror images along the other. Not symmetric
// about any other plane (the y terms).
surface::Mesh symmetricSheet(int n = 24, int m = 14) {
  const double h = 1.0 / n;
  std::vector<Vec3> pos;
  auto vid = [&](int i, int j) { return (i + n) * (2 * m + 1) + (j + m); };
  for (int i = -n; i <= n; ++i)
    for (int j = -m; j <= m; ++j) {
      const double x = i * h, y = j * h;
      pos.push_back({x, y, 0.3 * x * x + 0.15 * y + 0.2 * y * y * y});
    }
  std::vector<std::array<int, 3>> tris;
  for (int i = -n; i < n; ++i)
    for (int j = -m; j < m; ++j) {
      const int a = vid(i, j), b = vid(i + 1, j), c = vid(i + 1, j + 1), d = vid(i, j + 1);
      if (i >= 0) {
        tris.push_back({a, b, c});
        tris.push_back({a, c, d});
      } else {
        tris.push_back({a, b, d});
        tris.push_back({b, c, d});
      }
    }
  return surface::Mesh::fromTriangles(pos, tris);
}

surface::FaceId faceNear(const surface::Mesh& m, const Vec3& p) { return test::nearestFace(m, p); }

Vec3 pointOf(const surface::Mesh& m, const scene::SurfaceAnchor& a) {
  return m.pointAt(a.face, a.bary);
}

// An L: asymmetric, so a partner that was not reflected would not match.
std::shared_ptr<const pattern::SvgDesign> lShape() {
  return std::make_shared<const pattern::SvgDesign>(io::svgDesignFromText(
      "<svg xmlns='http://www.w3.org/2000/svg'><path d='M0 0 H4 V1 H1 V6 H0 Z'/><circle cx='3' cy='4' r='1'/></svg>",
      "l.svg"));
}

scene::Scene lScene(const surface::Mesh& m) {
  scene::Scene s;
  s.camera = Camera::framing(m.bounds(), {0, 0, 1}, 640, 480);
  scene::Placement p;
  p.pattern = "svg";
  p.svg = "l.svg";
  p.svgDesign = lShape();
  p.params = {{"size", 0.3}};
  p.rotationDeg = 25;
  p.mirror = scene::MirrorSpec{};  // auto
  s.placements = {p};
  return s;
}

std::vector<Vec3> newVertices(const surface::Mesh& base, const surface::Mesh& cut) {
  std::vector<std::array<double, 3>> old;
  for (std::size_t v = 0; v < base.vertexCount(); ++v) {
    const Vec3 p = base.position(int(v));
    old.push_back({p.x, p.y, p.z});
  }
  std::sort(old.begin(), old.end());
  std::vector<Vec3> out;
  for (std::size_t v = 0; v < cut.vertexCount(); ++v) {
    const Vec3 p = cut.position(int(v));
    if (!std::binary_search(old.begin(), old.end(), std::array<double, 3>{p.x, p.y, p.z})) out.push_back(p);
  }
  return out;
}

// Largest distance from a reflected point of `left` to its nearest point of `right`.
double mirroredMismatch(const std::vector<Vec3>& left, const std::vector<Vec3>& right) {
  double worst = 0;
  for (const Vec3& p : left) {
    const Vec3 q{-p.x, p.y, p.z};
    double best = 1e300;
    for (const Vec3& r : right) best = std::min(best, glm::length(q - r));
    worst = std::max(worst, best);
  }
  return worst;
}

double areaWhere(const surface::Mesh& m, bool left) {
  double a = 0;
  for (std::size_t f = 0; f < m.faceCount(); ++f) {
    const auto q = m.facePositions(surface::FaceId(f));
    if (((q[0].x + q[1].x + q[2].x) < 0) == left) a += m.faceArea(surface::FaceId(f));
  }
  return a;
}

}  // namespace

TEST(Mirror, AutoPlaneOfASymmetricMeshIsItsPlaneOfSymmetry) {
  const surface::Mesh m = symmetricSheet();
  const scene::MirrorPlane p = scene::resolveMirrorPlane(scene::MirrorSpec{}, m);
  EXPECT_NEAR(std::abs(p.normal.x), 1, 1e-9) << p.how;
  EXPECT_NEAR(p.point.x, 0, 1e-9);
  EXPECT_LT(p.symmetryError, 1e-12);
  EXPECT_NE(p.how.find("auto"), std::string::npos);
  // The other principal planes are not symmetries of this sheet.
  for (int axis : {1, 2}) {
    scene::MirrorSpec spec;
    spec.plane = scene::MirrorPlaneKind::Principal;
    spec.axis = axis;
    EXPECT_GT(scene::resolveMirrorPlane(spec, m).symmetryError, 1e-3) << axis;
  }
}

TEST(Mirror, PartnerLandsOnTheMirroredFaceAndCutsTheMirroredHole) {
  const surface::Mesh m = symmetricSheet();
  const scene::Scene doc = lScene(m);
  const surface::FaceId f = faceNear(m, {-0.45, 0.1, 0.3 * 0.45 * 0.45});
  const std::vector<scene::SurfaceAnchor> anchors{{f, Vec3(0.2, 0.3, 0.5)}};
  const scene::ExpandedScene x = scene::expandMirrors(doc, m, anchors);
  ASSERT_EQ(x.scene.placements.size(), 2u);
  EXPECT_FALSE(x.scene.placements[0].mirror);
  EXPECT_TRUE(x.origin[1].partner);
  EXPECT_EQ(x.name(1), "placement 0 (mirror partner)");
  EXPECT_EQ(x.scene.placements[1].rotationDeg, -25);
  EXPECT_TRUE(x.scene.placements[1].mirrored);
  // The partner's anchor is the reflected point, on the mirrored face.
  const Vec3 a = pointOf(m, x.anchors[0]), b = pointOf(m, x.anchors[1]);
  EXPECT_LT(glm::length(Vec3(-a.x, a.y, a.z) - b), 1e-12);
  auto sorted = [](std::array<Vec3, 3> q, bool reflect) {
    std::vector<std::array<double, 3>> v;
    for (const Vec3& p : q) v.push_back({reflect ? -p.x : p.x, p.y, p.z});
    std::sort(v.begin(), v.end());
    return v;
  };
  EXPECT_EQ(sorted(m.facePositions(x.anchors[0].face), true), sorted(m.facePositions(x.anchors[1].face), false));

  // Through the engine: two holes, mirror images of each other.
  scene::Engine engine(m);
  engine.update(x.scene, x.anchors);
  const surface::Mesh cut = engine.exportMesh();
  ASSERT_EQ(engine.status().size(), 2u);
  EXPECT_TRUE(engine.status()[0].cut && engine.status()[1].cut);
  const double removedLeft = areaWhere(m, true) - areaWhere(cut, true);
  const double removedRight = areaWhere(m, false) - areaWhere(cut, false);
  EXPECT_GT(removedLeft, 0.01);
  EXPECT_NEAR(removedLeft, removedRight, 1e-9 + 1e-6 * removedLeft);
  std::vector<Vec3> left, right;
  for (const Vec3& p : newVertices(m, cut)) (p.x < 0 ? left : right).push_back(p);
  ASSERT_FALSE(left.empty());
  EXPECT_EQ(left.size(), right.size());
  EXPECT_LT(mirroredMismatch(left, right), 1e-6);
  EXPECT_LT(mirroredMismatch(right, left), 1e-6);

  // Editing the one entry edits both cuts: rotate it and update the same engine.
  scene::Scene edited = doc;
  edited.placements[0].rotationDeg = 70;
  const scene::ExpandedScene y = scene::expandMirrors(edited, m, anchors);
  EXPECT_EQ(y.scene.placements[1].rotationDeg, -70);
  engine.update(y.scene, y.anchors);
  const surface::Mesh cut2 = engine.exportMesh();
  std::vector<Vec3> left2, right2;
  for (const Vec3& p : newVertices(m, cut2)) (p.x < 0 ? left2 : right2).push_back(p);
  EXPECT_LT(mirroredMismatch(left2, right2), 1e-6);
  EXPECT_GT(mirroredMismatch(left2, right), 1e-3);  // the original moved (off the old partner's image)
  EXPECT_GT(mirroredMismatch(right2, left), 1e-3);  // and so did its partner

  // Control: a partner that is moved but not reflected cuts a different hole.
  scene::Scene unreflected = x.scene;
  unreflected.placements[1].mirrored = false;
  unreflected.placements[1].rotationDeg = 25;
  unreflected.placements[1].mirrorOf.reset();  // laid out in its own region
  unreflected.placements[0].hasPartner = false;
  scene::Engine control(m);
  control.update(unreflected, x.anchors);
  std::vector<Vec3> l2, r2;
  for (const Vec3& p : newVertices(m, control.exportMesh())) (p.x < 0 ? l2 : r2).push_back(p);
  EXPECT_GT(mirroredMismatch(l2, r2), 1e-2);
}

TEST(Mirror, ThePairIsOneEntryInTheSceneFile) {
  const surface::Mesh m = symmetricSheet();
  scene::Scene s = lScene(m);
  s.meshPath = "sheet.obj";
  s.placements[0].anchor.surface = scene::SurfaceAnchor{3, Vec3(1.0 / 3)};
  scene::Placement given = s.placements[0];
  given.mirror = scene::MirrorSpec{scene::MirrorPlaneKind::Given, 0, Vec3(0.1, 0, 0), Vec3(1, 0, 0)};
  scene::Placement principal = s.placements[0];
  principal.mirror = scene::MirrorSpec{scene::MirrorPlaneKind::Principal, 2, Vec3(0), Vec3(1, 0, 0)};
  s.placements.push_back(given);
  s.placements.push_back(principal);
  const nlohmann::json j = io::sceneToJson(s);
  ASSERT_EQ(j["placements"].size(), 3u);
  EXPECT_EQ(j["placements"][0]["mirror"]["plane"], "auto");
  EXPECT_EQ(j["placements"][0]["svg"], "l.svg");
  const scene::Scene back = io::sceneFromJson(j, "t.json");
  ASSERT_EQ(back.placements.size(), 3u);
  for (std::size_t i = 0; i < 3; ++i) {
    ASSERT_TRUE(back.placements[i].mirror);
    EXPECT_TRUE(*back.placements[i].mirror == *s.placements[i].mirror) << i;
    EXPECT_EQ(back.placements[i].svg, "l.svg");
  }
  // Bad mirror keys name their path.
  auto errorFor = [&](const nlohmann::json& mirror) {
    nlohmann::json k = j;
    k["placements"][0]["mirror"] = mirror;
    try {
      io::sceneFromJson(k, "t.json");
    } catch (const Error& e) {
      return std::string(e.what());
    }
    return std::string("(no error)");
  };
  EXPECT_NE(errorFor({{"plane", "diagonal"}}).find("placements[0].mirror.plane"), std::string::npos);
  EXPECT_NE(errorFor({{"plane", "principal"}, {"axis", 3}}).find("placements[0].mirror.axis"), std::string::npos);
  EXPECT_NE(errorFor({{"plane", "given"}, {"point", {0, 0, 0}}}).find("needs"), std::string::npos);
  EXPECT_NE(errorFor({{"plane", "given"}, {"point", {0, 0, 0}}, {"normal", {0, 0, 0}}}).find("mirror.normal"), std::string::npos);
  EXPECT_NE(errorFor({{"colour", 1}}).find("unknown key"), std::string::npos);
  // "svg" only with pattern svg, and required by it.
  nlohmann::json k = j;
  k["placements"][0].erase("svg");
  EXPECT_THROW(io::sceneFromJson(k, "t.json"), Error);
}

TEST(Mirror, ErrorsNameThePartner) {
  // The reflection of an anchor near the edge across x = 0.5 falls off the sheet.
  const surface::Mesh m = symmetricSheet();
  scene::Scene doc = lScene(m);
  doc.placements[0].mirror = scene::MirrorSpec{scene::MirrorPlaneKind::Given, 0, Vec3(0.5, 0, 0), Vec3(1, 0, 0)};
  const std::vector<scene::SurfaceAnchor> anchors{{faceNear(m, {-0.45, 0.1, 0.06}), Vec3(1.0 / 3)}};
  try {
    scene::expandMirrors(doc, m, anchors);
    ADD_FAILURE() << "no error";
  } catch (const Error& e) {
    EXPECT_EQ(std::string(e.what()).rfind("placement 0 (mirror partner): ", 0), 0u) << e.what();
    EXPECT_NE(std::string(e.what()).find("not symmetric"), std::string::npos) << e.what();
    ASSERT_TRUE(e.context().placement.has_value());  // named as a field, not in the text alone
    EXPECT_EQ(e.context().placement->index, 0u);
    EXPECT_TRUE(e.context().placement->partner);
  }
  // On a flat sheet every plane x = c is a symmetry near the middle; near the edge the
  // partner's pattern does not fit, and the engine's error is renamed to say so.
  const surface::Mesh flat = surface::makeGrid(40, 2.0);
  doc.placements[0].mirror = scene::MirrorSpec{scene::MirrorPlaneKind::Given, 0, Vec3(0.35, 0, 0), Vec3(1, 0, 0)};
  const std::vector<scene::SurfaceAnchor> fa{{faceNear(flat, {-0.15, 0, 0}), Vec3(1.0 / 3)}};
  const scene::ExpandedScene x = scene::expandMirrors(doc, flat, fa);
  ASSERT_EQ(x.scene.placements.size(), 2u);
  scene::Engine engine(flat);
  try {
    engine.update(x.scene, x.anchors);
    ADD_FAILURE() << "no error";
  } catch (const Error& e) {
    const std::string msg = x.toDocument(e).what();
    EXPECT_EQ(msg.rfind("placement 0 (mirror partner) (svg): ", 0), 0u) << msg;
    EXPECT_EQ(e.context().placement->index, 1u) << "the engine names the expanded placement";
    EXPECT_TRUE(x.toDocument(e).context().placement->partner);
    EXPECT_EQ(x.toDocument(e).message(), e.message()) << "the message is not rewritten";
  }
  EXPECT_EQ(std::string(x.toDocument(Error(ErrorCode::Internal, "other")).what()), "other");
  // An anchor on the plane itself would cut the same place twice.
  doc.placements[0].mirror = scene::MirrorSpec{};
  const surface::FaceId onPlane = faceNear(m, {0, 0, 0});
  const Vec3 c = pointOf(m, {onPlane, Vec3(1.0 / 3)});
  if (std::abs(c.x) < 1e-9) {
    EXPECT_THROW(scene::expandMirrors(doc, m, {{onPlane, Vec3(1.0 / 3)}}), Error);
  }
}

// Drawn regions (§4.2) mirrored: the partner of a strip or a boundary placement gets its
// curve reflected and put back on the surface, and cuts the mirrored holes (removed areas
// equal, new vertices mirror images); crescents along a strip, crescents filling a drawn
// region, and an asymmetric SVG design inside a drawn region.
TEST(Mirror, DrawnRegionsAreReflectedWithTheirCurves) {
  const surface::Mesh m = symmetricSheet();
  auto onSheet = [&](double x, double y) {
    return test::nearestAnchor(m, {x, y, 0.3 * x * x + 0.15 * y + 0.2 * y * y * y});
  };
  scene::Placement strip;
  strip.pattern = "crescent-bars";
  strip.params = {{"count", 4}, {"d_s", 0.12}, {"l_s", 0.12}, {"l_w", 0.025}, {"camber", 0.3}};
  strip.region.mode = scene::RegionMode::Strip;
  strip.region.width = 0.2;
  strip.region.curve = {onSheet(-0.8, -0.3), onSheet(-0.55, -0.22), onSheet(-0.3, -0.32)};
  strip.anchor = strip.region.curve.front();
  scene::Placement filled;
  filled.pattern = "crescent-region";
  filled.params = {{"d_s", 0.07}, {"l_cs", 0.09}, {"l_w", 0.025}, {"gap", 0.02}, {"camber", 0.3}};
  filled.region.mode = scene::RegionMode::Boundary;
  for (int k = 0; k < 7; ++k) {
    const double t = 2 * M_PI * k / 7;
    filled.region.boundary.push_back(onSheet(-0.55 + 0.25 * std::cos(t), 0.25 + 0.2 * std::sin(t)));
  }
  filled.anchor = onSheet(-0.55, 0.25);
  scene::Placement design = filled;
  design.pattern = "svg";
  design.svg = "l.svg";
  design.svgDesign = lShape();
  design.params = {{"size", 0.25}};
  design.rotationDeg = 20;
  for (const scene::Placement& p : {strip, filled, design}) {
    SCOPED_TRACE(p.pattern);
    scene::Scene doc;
    doc.camera = Camera::framing(m.bounds(), {0, 0, 1}, 640, 480);
    doc.placements = {p};
    doc.placements[0].mirror = scene::MirrorSpec{};
    scene::resolveSurfaceCurves(m, doc);
    const scene::ExpandedScene x = scene::expandMirrors(doc, m, {*p.anchor.surface});
    ASSERT_EQ(x.scene.placements.size(), 2u);
    const auto& a = x.scene.placements[0].region.samples;
    const auto& b = x.scene.placements[1].region.samples;
    ASSERT_EQ(a.size(), b.size());
    ASSERT_GT(a.size(), 10u);
    for (std::size_t i = 0; i < a.size(); ++i) ASSERT_LT(glm::length(Vec3(-a[i].x, a[i].y, a[i].z) - b[i]), 1e-9) << i;
    const auto& ca = p.region.mode == scene::RegionMode::Strip ? x.scene.placements[1].region.curve : x.scene.placements[1].region.boundary;
    ASSERT_FALSE(ca.empty());
    EXPECT_GT(pointOf(m, *ca.front().surface).x, 0) << "the partner's control points are on the other side";

    scene::Engine engine(m);
    engine.update(x.scene, x.anchors);
    const surface::Mesh cut = engine.exportMesh();
    ASSERT_TRUE(engine.status()[0].cut && engine.status()[1].cut);
    EXPECT_GE(engine.status()[0].report.patternLoops, p.pattern == "svg" ? 2u : 4u);
    EXPECT_EQ(engine.status()[0].report.patternLoops, engine.status()[1].report.patternLoops);
    const double removedLeft = areaWhere(m, true) - areaWhere(cut, true);
    const double removedRight = areaWhere(m, false) - areaWhere(cut, false);
    EXPECT_GT(removedLeft, 0.005);
    EXPECT_NEAR(removedLeft, removedRight, 1e-6 * removedLeft);
    std::vector<Vec3> left, right;
    for (const Vec3& q : newVertices(m, cut)) (q.x < 0 ? left : right).push_back(q);
    ASSERT_FALSE(left.empty());
    EXPECT_EQ(left.size(), right.size());
    EXPECT_LT(mirroredMismatch(left, right), 1e-6);
    EXPECT_LT(mirroredMismatch(right, left), 1e-6);
    if (p.pattern == "svg") {
      // Control: the partner's region reflected but its design not: a different hole.
      scene::Scene unreflected = x.scene;
      unreflected.placements[1].mirrored = false;
      unreflected.placements[1].mirrorOf.reset();  // laid out in its own region
      unreflected.placements[0].hasPartner = false;
      scene::Engine control(m);
      control.update(unreflected, x.anchors);
      std::vector<Vec3> l2, r2;
      for (const Vec3& q : newVertices(m, control.exportMesh())) (q.x < 0 ? l2 : r2).push_back(q);
      EXPECT_GT(mirroredMismatch(l2, r2), 1e-2);
    }
  }
}

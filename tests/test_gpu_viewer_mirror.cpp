// Mirrored placements in the viewer (scene/mirror.h through scene::SceneCutter, as `jianzhi
// apply` cuts them), driven by scripted input under `xvfb-run -a` with the validation layer:
// a click places an eye, M mirrors it, the plane of principal axis 0 is chosen, and dragging
// the partner moves the entry so that the partner follows the cursor. Both cuts are in the
// exported mesh, symmetric about the plane; the saved scene keeps one entry.
#include <gtest/gtest.h>

#include <fstream>

#include <nlohmann/json.hpp>

#include "app/face_locator.h"
#include "cli_run.h"
#include "io/mesh_io.h"
#include "io/scene_json.h"
#include "scene/mirror.h"
#include "surface/boundary_edges.h"
#include "surface/primitives.h"
#include "surface/topology.h"
#include "test_support.h"

using namespace jz;

namespace {

// An ellipsoid stretched along x: its principal axis 0 is x, so "plane 0" is x = 0.
surface::Mesh ellipsoid() {
  const surface::Mesh s = surface::makeIcosphere(4);
  std::vector<Vec3> p = s.positions();
  for (Vec3& q : p) q.x *= 2;
  return surface::Mesh::fromTriangles(p, s.triangles());
}

Vec2 pixelOf(const Camera& c, const Vec3& p) {
  const Vec3 q = c.project(p);
  return {q.x + 0.5, q.y + 0.5};
}

}  // namespace

TEST(ViewerMirror, MirroredEntryCutsBothAndThePartnerFollowsTheCursor) {
  const auto dir = test::freshTempDir("viewer-mirror");
  const surface::Mesh mesh = ellipsoid();
  io::writeMesh(dir / "ellipsoid.obj", mesh);
  scene::Scene s;
  s.meshPath = "ellipsoid.obj";
  s.camera = Camera::framing(mesh.bounds(), {0, 0, 1}, 1280, 720);
  io::writeScene(dir / "ellipsoid.scene.json", s);

  const Vec3 a(0.9, 0.2, std::sqrt(1 - 0.81 / 4 - 0.04));  // on the surface, front, right
  const Vec3 partner(-a.x, a.y, a.z);
  const Vec2 pa = pixelOf(s.camera, a), pp = pixelOf(s.camera, partner);
  const Vec2 dropped = pp + Vec2(-30, 25);
  ASSERT_GT(pp.x, 420) << "the partner is right of the panel";
  nlohmann::json events = {{"events", {
      {{"type", "wait"}, {"frames", 2}},
      {{"type", "click"}, {"x", pa.x}, {"y", pa.y}},          // eye1 at a, selected
      {{"type", "key"}, {"key", "m"}},                        // mirrored (auto plane)
      {{"type", "wait"}, {"frames", 2}},
      {{"type", "button"}, {"label", "plane 0"}},             // the plane normal to x
      {{"type", "wait"}, {"frames", 2}},
      {{"type", "drag"}, {"from", {pp.x, pp.y}}, {"to", {dropped.x, dropped.y}}, {"steps", 8}},
      {{"type", "wait"}, {"frames", 2}}}}};
  std::ofstream(dir / "events.json") << events.dump(1);
  const auto r = test::runCli("xvfb-run -a " + std::string(JZ_BINARY) + " -v view " +
                                  (dir / "ellipsoid.scene.json").string() + " --replay " +
                                  (dir / "events.json").string() + " --screenshot " + (dir / "shot.png").string() +
                                  " --save " + (dir / "out.scene.json").string() + " --export " +
                                  (dir / "cut.obj").string() + " --exit",
                              true, true);
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_NE(r.output.find("mirrored placement 0"), std::string::npos) << r.output;

  // One entry, mirrored in principal plane 0.
  const scene::Scene out = io::readScene(dir / "out.scene.json");
  ASSERT_EQ(out.placements.size(), 1u);
  ASSERT_TRUE(out.placements[0].mirror.has_value());
  EXPECT_EQ(out.placements[0].mirror->plane, scene::MirrorPlaneKind::Principal);
  EXPECT_EQ(out.placements[0].mirror->axis, 0);
  ASSERT_TRUE(out.placements[0].anchor.surface.has_value());
  // The partner was dragged: the entry's anchor is the reflection of where the cursor let go.
  const Vec3 anchor = app::anchorPoint(mesh, *out.placements[0].anchor.surface);
  EXPECT_GT(anchor.x, 0.3) << "the entry stayed on its side";
  EXPECT_LT(glm::length(pixelOf(s.camera, Vec3(-anchor.x, anchor.y, anchor.z)) - dropped), 3.0);
  EXPECT_GT(glm::length(pixelOf(s.camera, anchor) - pa), 20.0) << "the entry moved with its partner";

  // Both eyes are cut (three loops each), mirror images of each other about x = 0.
  const surface::Mesh cut = io::readMesh(dir / "cut.obj");
  const auto topo = surface::analyzeTopology(cut);
  EXPECT_TRUE(topo.isManifold());
  EXPECT_EQ(topo.boundaryLoops, 6u);
  const TriangleSoup soup = cut.toSoup();
  Vec3 left(0), right(0);
  int nl = 0, nr = 0;
  for (const auto& e : surface::boundaryEdges(soup)) {
    const Vec3 p(soup.positions[e.a]);
    if (p.x < 0) left += p, ++nl; else right += p, ++nr;
  }
  ASSERT_GT(nl, 0);
  ASSERT_GT(nr, 0);
  left /= double(nl);
  right /= double(nr);
  EXPECT_LT(glm::length(left - Vec3(-right.x, right.y, right.z)), 0.02);
  EXPECT_NEAR(right.x, anchor.x, 0.05);
}

// "auto" in the viewer is the command line's: on the bull (whose pose makes no principal plane
// a good mirror: the partner of an eye lands on the neck, 3.25% symmetry error, with apply as
// with the viewer) the viewer picks the plane `jianzhi apply` picks for the saved scene. Where
// auto is not good enough, "partner here" gives the plane: the partner lands where clicked.
TEST(ViewerMirror, AutoIsTheCommandLinesPlaneAndPartnerHereGivesOne) {
  const auto dir = test::freshTempDir("viewer-mirror-bull");
  auto planeLine = [](const std::string& out) {
    // "placement 0 (eye1): mirrored in HOW (point ..., normal ...)" as scene/mirror.cpp logs it.
    const auto at = out.find("placement 0 (eye1): mirrored in ");
    if (at == std::string::npos) return std::string();
    return out.substr(at, out.find(';', at) - at);
  };
  for (const bool partnerHere : {false, true}) {
    SCOPED_TRACE(partnerHere ? "partner here" : "auto");
    const Vec2 eye(585, 285), other(655, 262);  // the bull's left eye; a point on the other side
    nlohmann::json ev = {{"events", nlohmann::json::array({{{"type", "wait"}, {"frames", 2}},
                                                           {{"type", "click"}, {"x", eye.x}, {"y", eye.y}},
                                                           {{"type", "key"}, {"key", "m"}},
                                                           {{"type", "wait"}, {"frames", 2}}})}};
    if (partnerHere) {
      ev["events"].push_back({{"type", "button"}, {"label", "partner here"}});
      ev["events"].push_back({{"type", "click"}, {"x", other.x}, {"y", other.y}});
      ev["events"].push_back({{"type", "wait"}, {"frames", 2}});
    }
    std::ofstream(dir / "events.json") << ev.dump(1);
    const auto r = test::runCli("xvfb-run -a " + std::string(JZ_BINARY) + " -v view " +
                                    test::examplePath("bull.scene.json").string() + " --replay " +
                                    (dir / "events.json").string() + " --save " + (dir / "out.scene.json").string() +
                                    " --exit",
                                true, true);
    ASSERT_EQ(r.code, 0) << r.output;
    // (auto's partner on the neck may not be cut: --keep-going still says the plane)
    const auto a = test::run("-v apply --keep-going " + (dir / "out.scene.json").string() + " -o " +
                             (dir / "cut.obj").string());
    ASSERT_TRUE(a.code == 0 || (a.code == 4 && !partnerHere)) << a.output;
    // The viewer's last plane (the auto one comes first when "partner here" follows).
    const auto last = r.output.rfind("placement 0 (eye1): mirrored in ");
    ASSERT_NE(last, std::string::npos) << r.output;
    const std::string mine = planeLine(r.output.substr(last)), theirs = planeLine(a.output);
    ASSERT_FALSE(theirs.empty()) << a.output;
    EXPECT_EQ(mine, theirs);
    const scene::Scene out = io::readScene(dir / "out.scene.json");
    ASSERT_TRUE(out.placements[0].mirror.has_value());
    if (!partnerHere) {
      EXPECT_EQ(out.placements[0].mirror->plane, scene::MirrorPlaneKind::Auto);
      EXPECT_NE(theirs.find("principal plane"), std::string::npos) << theirs;
      continue;
    }
    // The given plane mirrors the anchor onto the point clicked: the partner is cut there.
    EXPECT_EQ(out.placements[0].mirror->plane, scene::MirrorPlaneKind::Given);
    const surface::Mesh base = io::readMesh(test::examplePath("cgal_bull.obj"));
    const Vec3 anchor = app::anchorPoint(base, *out.placements[0].anchor.surface);
    const scene::MirrorPlane plane{out.placements[0].mirror->point, glm::normalize(out.placements[0].mirror->normal), "", 0};
    EXPECT_LT(glm::length(pixelOf(out.camera, plane.reflect(anchor)) - other), 3.0);
    EXPECT_NE(a.output.find("placement 0 (mirror partner) (eye1): 3 loops cut"), std::string::npos) << a.output;
  }
}

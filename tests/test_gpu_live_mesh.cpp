// The viewer's GPU copy of the engine's live mesh (render/live_gpu_mesh.h), patched after each
// edit from the faces the engine changed: after cuts and undos the patched buffers hold what
// a fresh upload of the same mesh holds, the fresh upload shades as uploadMesh does (the
// crease normals of surface/crease_normals.h), and a patch writes a small part of the mesh.
#include <gtest/gtest.h>

#include <algorithm>
#include <set>
#include <tuple>

#include "gpu_fixture.h"
#include "render/gpu_mesh.h"
#include "render/live_gpu_mesh.h"
#include "scene/engine.h"
#include "surface/crease_normals.h"
#include "surface/primitives.h"

namespace jz {
namespace {

class GpuLiveMesh : public test::GpuTest {};

struct Contents {
  std::vector<glm::vec3> positions, normals;
  std::set<std::tuple<float, float, float, float, float, float, std::uint32_t>> rims;
};

Contents readBack(const render::LiveGpuMesh& m) {
  const render::GpuMesh& g = m.mesh();
  Contents c;
  const std::size_t corners = std::size_t(g.faceCount) * 3;
  c.positions.resize(corners);
  c.normals.resize(corners);
  g.positions.read(c.positions.data(), corners * sizeof(glm::vec3));
  g.normals.read(c.normals.data(), corners * sizeof(glm::vec3));
  struct Rim {
    glm::vec3 a, b;
    std::uint32_t face;
  };
  std::vector<Rim> rims(g.rimEdgeCount);
  if (!rims.empty()) g.rimEdges.read(rims.data(), rims.size() * sizeof(Rim));
  for (const Rim& r : rims) c.rims.insert({r.a.x, r.a.y, r.a.z, r.b.x, r.b.y, r.b.z, r.face});
  return c;
}

void expectSame(const Contents& patched, const Contents& fresh) {
  ASSERT_EQ(patched.positions.size(), fresh.positions.size());
  std::size_t bad = 0;
  for (std::size_t i = 0; i < fresh.positions.size(); ++i) {
    bad += glm::length(patched.positions[i] - fresh.positions[i]) > 1e-6f;
    bad += glm::length(patched.normals[i] - fresh.normals[i]) > 1e-5f;
  }
  EXPECT_EQ(bad, 0u) << "slots differ between the patched and the fresh copy";
  EXPECT_EQ(patched.rims, fresh.rims);
}

scene::Scene circleAt(const surface::Mesh& mesh, std::vector<scene::SurfaceAnchor>& anchors, int n) {
  scene::Scene s;
  anchors.clear();
  for (int i = 0; i < n; ++i) {
    scene::Placement p;
    p.pattern = "circular";
    p.scale = 0.25;
    s.placements.push_back(p);
    // Faces far apart on the sphere.
    anchors.push_back({surface::FaceId((i * 997) % int(mesh.faceCount())), Vec3(1.0 / 3)});
  }
  return s;
}

TEST_F(GpuLiveMesh, PatchesAfterCutsAndUndosEqualAFreshUpload) {
  const surface::Mesh base = surface::makeIcosphere(4);
  scene::Engine engine(base);
  render::LiveGpuMesh live(ctx());
  live.rebuild(engine.live());
  std::uint64_t rev = engine.revision();
  EXPECT_EQ(live.mesh().rimEdgeCount, 0u) << "a closed sphere has no rims";

  auto step = [&](int placements) {
    std::vector<scene::SurfaceAnchor> anchors;
    const scene::Scene doc = circleAt(base, anchors, placements);
    engine.update(doc, anchors);
    const auto changed = engine.facesChangedSince(rev);
    ASSERT_TRUE(changed.has_value());
    ASSERT_FALSE(changed->empty());
    live.patch(engine.live(), *changed);
    rev = engine.revision();
    EXPECT_FALSE(live.lastStats().rebuilt);
    EXPECT_LT(live.lastStats().slotsWritten, engine.live().faceCount() / 3)
        << "a patch writes the faces around the edit, not the mesh";
    render::LiveGpuMesh fresh(ctx());
    fresh.rebuild(engine.live());
    const Contents a = readBack(live), b = readBack(fresh);
    expectSame(a, b);
    if (placements > 0) {
      EXPECT_GT(b.rims.size(), 0u) << "holes have rims";
    }
  };
  step(1);  // one hole
  step(2);  // a second one
  step(1);  // the second undone
  step(0);  // none: back to the sphere
}

TEST_F(GpuLiveMesh, AFreshUploadShadesAsUploadMesh) {
  const surface::Mesh base = surface::makeIcosphere(3);
  scene::Engine engine(base);
  std::vector<scene::SurfaceAnchor> anchors;
  engine.update(circleAt(base, anchors, 1), anchors);
  render::LiveGpuMesh live(ctx());
  live.rebuild(engine.live());
  const Contents c = readBack(live);
  std::vector<surface::FaceId> faceOf;
  const TriangleSoup soup = engine.live().toSoup(&faceOf);
  const surface::CreaseNormals want = surface::creaseNormals(soup, 40.0);
  const Vec3 centre = live.mesh().centre;
  std::size_t bad = 0;
  for (std::size_t t = 0; t < faceOf.size(); ++t)
    for (int k = 0; k < 3; ++k) {
      const std::size_t slot = std::size_t(faceOf[t]) * 3 + std::size_t(k);
      const std::uint32_t v = want.soup.triangles[t][k];
      bad += glm::length(c.normals[slot] - want.normals[v]) > 1e-5f;
      bad += glm::length(Vec3(c.positions[slot]) + centre - Vec3(want.soup.positions[v])) > 1e-5;
    }
  EXPECT_EQ(bad, 0u);
  // Deleted slots draw nothing: their three corners coincide.
  std::size_t deleted = 0;
  for (std::size_t f = 0; f < engine.live().faceCount(); ++f) {
    if (!engine.live().isDeleted(surface::FaceId(f))) continue;
    ++deleted;
    EXPECT_EQ(c.positions[3 * f], c.positions[3 * f + 1]);
    EXPECT_EQ(c.positions[3 * f], c.positions[3 * f + 2]);
  }
  EXPECT_GT(deleted, 0u);
}

}  // namespace
}  // namespace jz

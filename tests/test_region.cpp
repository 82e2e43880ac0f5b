// Circular regions (§4.1): every face within the radius is in, none reaches beyond radius +
// longest edge; topology of the region; small holes are closed.
#include <gtest/gtest.h>

#include <numeric>
#include <optional>
#include <random>
#include <unordered_set>

#include "io/mesh_io.h"
#include "surface/primitives.h"
#include "surface/region.h"
#include "surface/topology.h"
#include "surface/triangle_geometry.h"
#include "test_support.h"

using namespace jz;

namespace {

double faceDistance(const surface::Mesh& m, surface::FaceId f, const Vec3& c) {
  const auto p = m.facePositions(f);
  return surface::pointTriangleDistance(c, p[0], p[1], p[2]);
}

}  // namespace

TEST(CircularRegion, ContainsEveryFaceWithinRadiusAndNothingFar) {
  const surface::Mesh sphere = surface::makeIcosphere(4);
  const double longest = sphere.longestEdge();
  for (surface::FaceId seed : {0, 777, 4000}) {
    const auto p = sphere.facePositions(seed);
    const Vec3 c = (p[0] + p[1] + p[2]) / 3.0;
    for (double T : {0.05, 0.3, 0.9}) {
      const surface::Region r = surface::growCircularRegion(sphere, seed, c, T);
      std::unordered_set<surface::FaceId> in(r.faces.begin(), r.faces.end());
      EXPECT_EQ(in.size(), r.faces.size()) << "no face twice";
      EXPECT_EQ(r.faces.front(), seed);
      for (std::size_t f = 0; f < sphere.faceCount(); ++f) {
        const double d = faceDistance(sphere, surface::FaceId(f), c);
        // On a sphere the faces within T of a surface point form one connected cap.
        if (d < T) {
          EXPECT_TRUE(in.count(surface::FaceId(f))) << "face " << f << " at " << d << " < " << T;
        }
      }
      for (surface::FaceId f : r.faces)
        for (const Vec3& q : sphere.facePositions(f)) EXPECT_LE(glm::length(q - c), T + longest);
      EXPECT_TRUE(surface::regionTopology(sphere, r).isDisk());
    }
  }
}

TEST(CircularRegion, UsesTheGivenDistanceFunction) {
  // The GPU path passes precomputed distances: a function that calls everything far keeps
  // only the seed.
  const surface::Mesh sphere = surface::makeIcosphere(3);
  const surface::Region r = surface::growCircularRegion(sphere, 5, Vec3(0, 0, 1), 0.5,
                                                        [](surface::FaceId) { return 1e9; });
  EXPECT_EQ(r.faces.size(), 1u);
}

TEST(CircularRegion, GrowsOnlyThroughConnectedSurface) {
  // blobby_3cc has three components: a ball that reaches another component's faces in 3D
  // must not jump to them.
  const surface::Mesh m = io::readMesh(test::dataPath("cgal_blobby_3cc.obj"));
  const surface::Region all = surface::growCircularRegion(m, 0, m.facePositions(0)[0], 1e9);
  EXPECT_LT(all.faces.size(), m.faceCount());
  EXPECT_EQ(surface::regionTopology(m, all).components, 1u);
}

TEST(RegionHoles, SmallHolesAreClosedLargeOutsideIsNot) {
  const surface::Mesh grid = surface::makeGrid(10, 1.0);
  surface::Region r;
  for (std::size_t f = 0; f < grid.faceCount(); ++f)
    if (f != 90 && f != 91) r.faces.push_back(surface::FaceId(f));
  // Remove a block of faces in the middle: two triangles of one cell near the centre.
  const std::size_t before = r.faces.size();
  EXPECT_EQ(surface::regionTopology(grid, r).boundaryLoops, 2u);
  surface::fillRegionHoles(grid, r, 16);
  EXPECT_EQ(r.faces.size(), before + 2);
  EXPECT_TRUE(surface::regionTopology(grid, r).isDisk());

  // A region that is a strip: the rest of the grid touches the mesh boundary, so it stays out.
  surface::Region strip;
  for (std::size_t f = 0; f < 40; ++f) strip.faces.push_back(surface::FaceId(f));
  surface::fillRegionHoles(grid, strip, 1000);
  EXPECT_EQ(strip.faces.size(), 40u);
}

TEST(RegionTopology, ClosedSurfaceAndAnnulusAreNotDisks) {
  const surface::Mesh sphere = surface::makeIcosphere(2);
  surface::Region all;
  for (std::size_t f = 0; f < sphere.faceCount(); ++f) all.faces.push_back(surface::FaceId(f));
  const auto t = surface::regionTopology(sphere, all);
  EXPECT_EQ(t.boundaryLoops, 0u);
  EXPECT_FALSE(t.isPlanar());
  EXPECT_EQ(t.eulerCharacteristic, 2);
}

TEST(RegionHoles, TheOutsideOfABigRegionOnAClosedMeshIsNotFilled) {
  // All of a sphere but a small cap: the cap is the region's outside, not a hole.
  const surface::Mesh sphere = surface::makeIcosphere(3);
  surface::Region r;
  for (std::size_t f = 0; f < sphere.faceCount(); ++f) {
    const auto p = sphere.facePositions(surface::FaceId(f));
    if (((p[0] + p[1] + p[2]) / 3.0).z > -0.9) r.faces.push_back(surface::FaceId(f));
  }
  const std::size_t before = r.faces.size();
  ASSERT_LT(before, sphere.faceCount());
  surface::fillRegionHoles(sphere, r, before);
  EXPECT_EQ(r.faces.size(), before);
  EXPECT_TRUE(surface::regionTopology(sphere, r).isDisk());
}

// regionTopology walks the mesh's adjacency; analyzeTopology measures the region's face list
// with code that shares nothing with it. They must agree on every region, including regions
// that wrap a handle (torus), reach mesh holes (elephant) or touch themselves at a vertex.
TEST(CircularRegion, FastTopologyAgreesWithTheIndependentOne) {
  std::vector<surface::Mesh> meshes;
  meshes.push_back(io::readMesh(test::dataPath("npm_bunny.obj")));
  meshes.push_back(io::readMesh(test::dataPath("cgal_elephant-with-holes.obj")));
  meshes.push_back(surface::makeTorus(1.0, 0.3, 40, 16));
  std::size_t regions = 0, nonDisks = 0;
  for (const auto& m : meshes) {
    const double diag = m.bounds().diagonal();
    for (int s = 0; s < 40; ++s) {
      const surface::FaceId seed = surface::FaceId((s * 7919) % m.faceCount());
      const auto p = m.facePositions(seed);
      const Vec3 c = (p[0] + p[1] + p[2]) / 3.0;
      surface::Region r = surface::growCircularRegion(m, seed, c, diag * (0.02 + 0.02 * (s % 12)));
      if (s % 3 == 0) r.faces.resize(r.faces.size() * 2 / 3 + 1);  // ragged, may pinch at vertices
      std::vector<std::array<int, 3>> tris;
      for (surface::FaceId f : r.faces) tris.push_back(m.faceVertices(f));
      const auto fast = surface::regionTopology(m, r);
      const auto ref = surface::analyzeTopology(tris);
      ++regions;
      nonDisks += !fast.isDisk();
      EXPECT_EQ(fast.eulerCharacteristic, ref.eulerCharacteristic()) << "seed " << seed;
      EXPECT_EQ(fast.components, ref.components) << "seed " << seed;
      EXPECT_EQ(fast.nonManifoldVertices, ref.nonManifoldVertices) << "seed " << seed;
      if (ref.nonManifoldVertices == 0) {
        EXPECT_EQ(fast.boundaryLoops, ref.boundaryLoops) << "seed " << seed;
      }
    }
  }
  EXPECT_EQ(regions, 120u);
  EXPECT_GT(nonDisks, 0u);  // the comparison covered regions that are not disks
}

// Two faces of a grid that touch at one vertex only: two border loops (one per fan), whatever
// ids the faces and vertices have. (The loops were once followed in id order, and a walk
// that crossed the pinch went round both faces as one loop; the engine's live mesh and a
// from-scratch mesh, with other ids, then gave different messages.)
TEST(RegionTopology, ARegionPinchedAtAVertexHasOneLoopPerFanWhateverTheIds) {
  const surface::Mesh grid = surface::makeGrid(4, 1.0);
  const auto positions = grid.positions();
  const auto triangles = grid.triangles();
  // The first pair of faces that share exactly one vertex.
  std::optional<std::pair<std::size_t, std::size_t>> pair;
  for (std::size_t f = 0; f < triangles.size() && !pair; ++f)
    for (std::size_t g = f + 1; g < triangles.size() && !pair; ++g) {
      int shared = 0;
      for (int a : triangles[f])
        for (int b : triangles[g]) shared += a == b;
      if (shared == 1) pair = {f, g};
    }
  ASSERT_TRUE(pair);
  std::mt19937 rng(5);
  for (int trial = 0; trial < 24; ++trial) {
    std::vector<int> vperm(positions.size()), fperm(triangles.size());
    std::iota(vperm.begin(), vperm.end(), 0);
    std::iota(fperm.begin(), fperm.end(), 0);
    std::shuffle(vperm.begin(), vperm.end(), rng);
    std::shuffle(fperm.begin(), fperm.end(), rng);
    std::vector<Vec3> p(positions.size());
    for (std::size_t v = 0; v < positions.size(); ++v) p[std::size_t(vperm[v])] = positions[v];
    std::vector<std::array<int, 3>> t(triangles.size());
    for (std::size_t f = 0; f < triangles.size(); ++f)
      for (int k = 0; k < 3; ++k) t[std::size_t(fperm[f])][std::size_t(k)] = vperm[std::size_t(triangles[f][std::size_t(k)])];
    const surface::Mesh m = surface::Mesh::fromTriangles(p, t);
    ASSERT_EQ(m.faceCount(), triangles.size());
    surface::Region r;
    r.faces = {fperm[pair->first], fperm[pair->second]};
    const auto topo = surface::regionTopology(m, r);
    EXPECT_EQ(topo.boundaryLoops, 2u) << "trial " << trial;
    EXPECT_EQ(topo.nonManifoldVertices, 1u) << "trial " << trial;
    EXPECT_EQ(topo.components, 2u) << "trial " << trial;
  }
}

// The box of a face list (the engine's box of what an attempt read): every listed face's
// corners, repeats counted once, against the box of each face's positions.
TEST(FacesBox, IsTheBoxOfEveryListedFacesCorners) {
  const surface::Mesh sphere = surface::makeIcosphere(3);
  std::mt19937 rng(3);
  for (int trial = 0; trial < 20; ++trial) {
    std::vector<surface::FaceId> faces;
    const std::size_t n = 1 + rng() % 60;
    for (std::size_t i = 0; i < n; ++i) {
      faces.push_back(surface::FaceId(rng() % sphere.faceCount()));
      if (rng() % 3 == 0) faces.push_back(faces.back());  // read again
    }
    Box3 expected;
    for (surface::FaceId f : faces)
      for (const Vec3& q : sphere.facePositions(f)) expected.extend(q);
    const Box3 box = surface::facesBox(sphere, faces);
    EXPECT_EQ(box.lo, expected.lo);
    EXPECT_EQ(box.hi, expected.hi);
  }
  EXPECT_TRUE(surface::facesBox(sphere, {}).empty());
}

// The region code's visit marks are per-thread arrays reused from call to call (surface/id_marks.h)
// and its growth can stop at an area (growCircularRegionUpTo): a region, its holes, its
// canonical order and its topology must be the same as with fresh marks, on any mesh, after
// any earlier call, and nested inside a distance function.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <thread>

#include "io/mesh_io.h"
#include "surface/primitives.h"
#include "surface/region.h"
#include "surface/region_defects.h"
#include "surface/triangle_geometry.h"
#include "test_support.h"

using namespace jz;

namespace {

// One region stage as scene/place_pattern.cpp runs it, everything it decides kept.
struct Stage {
  std::vector<surface::FaceId> grown, filled, sorted;
  std::optional<surface::VertexId> defect;
  surface::RegionTopology topo;
};

Stage runStage(const surface::Mesh& m, surface::FaceId seed, double radius) {
  const auto p = m.facePositions(seed);
  const Vec3 c = (p[0] + p[1] + p[2]) / 3.0;
  Stage s;
  surface::Region r = surface::growCircularRegion(m, seed, c, radius);
  s.grown = r.faces;
  surface::fillRegionHoles(m, r, std::max<std::size_t>(8, r.faces.size() / 8));
  s.filled = r.faces;
  s.defect = surface::firstDefectVertex(m, r);
  surface::sortCanonically(m, r.faces);
  s.sorted = r.faces;
  s.topo = surface::regionTopology(m, r);
  return s;
}

void expectSame(const Stage& a, const Stage& b, const std::string& what) {
  EXPECT_EQ(a.grown, b.grown) << what;
  EXPECT_EQ(a.filled, b.filled) << what;
  EXPECT_EQ(a.sorted, b.sorted) << what;
  EXPECT_EQ(a.defect, b.defect) << what;
  EXPECT_EQ(a.topo.boundaryLoops, b.topo.boundaryLoops) << what;
  EXPECT_EQ(a.topo.eulerCharacteristic, b.topo.eulerCharacteristic) << what;
  EXPECT_EQ(a.topo.components, b.topo.components) << what;
  EXPECT_EQ(a.topo.nonManifoldVertices, b.topo.nonManifoldVertices) << what;
}

struct Case {
  const surface::Mesh* mesh;
  surface::FaceId seed;
  double radius;
};

std::vector<Case> cases(const std::vector<const surface::Mesh*>& meshes) {
  std::vector<Case> out;
  std::mt19937 rng(7);
  for (const surface::Mesh* m : meshes) {
    const double diag = m->bounds().diagonal();
    for (int i = 0; i < 12; ++i)
      out.push_back({m, surface::FaceId(rng() % m->faceCount()), diag * (0.02 + 0.05 * (i % 6))});
  }
  return out;
}

}  // namespace

TEST(RegionReuse, ReusedMarksGiveTheStagesOfFreshOnes) {
  const surface::Mesh cow = io::readMesh(test::dataPath("cgal_cow.obj"));
  const surface::Mesh defects = io::readMesh(test::dataPath("defect_cow.obj"));
  const surface::Mesh bunny = io::readMesh(test::dataPath("npm_bunny.obj"));
  const surface::Mesh sphere = surface::makeIcosphere(3);
  std::vector<Case> all = cases({&cow, &defects, &bunny, &sphere});
  all.push_back({&defects, 0, 0.05 * defects.bounds().diagonal()});  // the fin on face 0's edge
  // Each stage on a thread of its own: marks that no earlier call has used.
  std::vector<Stage> fresh(all.size());
  for (std::size_t i = 0; i < all.size(); ++i)
    std::thread([&, i] { fresh[i] = runStage(*all[i].mesh, all[i].seed, all[i].radius); }).join();
  // On this thread, one after the other and then backwards: marks left by other meshes (larger
  // and smaller) and other regions of the same mesh.
  for (std::size_t i = 0; i < all.size(); ++i)
    expectSame(runStage(*all[i].mesh, all[i].seed, all[i].radius), fresh[i], "case " + std::to_string(i));
  for (std::size_t i = all.size(); i-- > 0;)
    expectSame(runStage(*all[i].mesh, all[i].seed, all[i].radius), fresh[i], "backwards, case " + std::to_string(i));
  // The stages are not all alike (the comparison above could not pass by accident).
  std::size_t nonDisks = 0, withDefects = 0;
  for (const Stage& s : fresh) {
    nonDisks += !s.topo.isDisk();
    withDefects += s.defect.has_value();
  }
  EXPECT_GT(nonDisks, 0u);
  EXPECT_GT(withDefects, 0u);
  EXPECT_LT(nonDisks, all.size());
}

TEST(RegionReuse, GrowthNestedInADistanceFunctionIsTheSame) {
  // A distance function that itself grows a region (its own marks, leased while the outer
  // growth holds its own) changes nothing about the outer growth.
  const surface::Mesh cow = io::readMesh(test::dataPath("cgal_cow.obj"));
  const double diag = cow.bounds().diagonal();
  const auto p = cow.facePositions(100);
  const Vec3 c = (p[0] + p[1] + p[2]) / 3.0;
  auto plain = [&](surface::FaceId f) {
    const auto q = cow.facePositions(f);
    return surface::pointTriangleDistance(c, q[0], q[1], q[2]);
  };
  std::size_t inner = 0;
  auto nesting = [&](surface::FaceId f) {
    inner += surface::growCircularRegion(cow, f, cow.facePositions(f)[0], 0.02 * diag).faces.size();
    return plain(f);
  };
  const surface::Region a = surface::growCircularRegion(cow, 100, c, 0.15 * diag, plain);
  const surface::Region b = surface::growCircularRegion(cow, 100, c, 0.15 * diag, nesting);
  EXPECT_EQ(a.faces, b.faces);
  EXPECT_EQ(a.faces, surface::growCircularRegion(cow, 100, c, 0.15 * diag).faces);
  EXPECT_GT(inner, a.faces.size());
  EXPECT_GT(a.faces.size(), 100u);
}

TEST(RegionReuse, GrowthUpToAnAreaStopsExactlyWhenTheRegionWouldExceedIt) {
  const surface::Mesh bunny = io::readMesh(test::dataPath("npm_bunny.obj"));
  const double diag = bunny.bounds().diagonal();
  std::mt19937 rng(3);
  for (int i = 0; i < 20; ++i) {
    const surface::FaceId seed = surface::FaceId(rng() % bunny.faceCount());
    const auto p = bunny.facePositions(seed);
    const Vec3 c = (p[0] + p[1] + p[2]) / 3.0;
    const double radius = diag * (0.03 + 0.03 * (i % 5));
    std::vector<surface::FaceId> seenFull, seenUpTo;
    const surface::Region full = surface::growCircularRegion(bunny, seed, c, radius, {}, &seenFull);
    // The area the growth cap sums (scene/growth_cap.cpp), in the region's order.
    double area = 0;
    for (surface::FaceId f : full.faces) area += bunny.faceArea(f);
    EXPECT_EQ(surface::regionArea(bunny, full.faces), area);
    // At the region's own area it is not exceeded: the same region and the same faces looked at.
    const auto same = surface::growCircularRegionUpTo(bunny, seed, c, radius, area, {}, &seenUpTo);
    ASSERT_TRUE(same.has_value());
    EXPECT_EQ(same->faces, full.faces);
    EXPECT_EQ(seenUpTo, seenFull);
    // Just below it, or at half of it, it is: nothing, after looking at fewer faces (or as
    // many when the last face decides).
    for (double limit : {std::nextafter(area, 0.0), 0.5 * area}) {
      seenUpTo.clear();
      EXPECT_FALSE(surface::growCircularRegionUpTo(bunny, seed, c, radius, limit, {}, &seenUpTo).has_value());
      EXPECT_LE(seenUpTo.size(), seenFull.size());
      EXPECT_TRUE(std::equal(seenUpTo.begin(), seenUpTo.end(), seenFull.begin())) << "a prefix of the full growth";
    }
  }
}

TEST(RegionReuse, AreaWithinIsTheSumOfTheFacesWithinReach) {
  const surface::Mesh cow = io::readMesh(test::dataPath("cgal_cow.obj"));
  const double diag = cow.bounds().diagonal();
  const auto p = cow.facePositions(7);
  const Vec3 c = (p[0] + p[1] + p[2]) / 3.0;
  const surface::Region r = surface::growCircularRegion(cow, 7, c, 0.2 * diag);
  for (double reach : {0.0, 0.05 * diag, 0.1 * diag, diag}) {
    double a = 0;
    for (surface::FaceId f : r.faces) {
      const auto q = cow.facePositions(f);
      if (surface::pointTriangleDistance(c, q[0], q[1], q[2]) <= reach) a += cow.faceArea(f);
    }
    EXPECT_EQ(surface::areaWithin(cow, r.faces, c, reach), a) << reach;
  }
  EXPECT_GT(surface::areaWithin(cow, r.faces, c, 0.1 * diag), surface::areaWithin(cow, r.faces, c, 0.05 * diag));
}

TEST(RegionReuse, DefectFreeMeshesHaveNoDefectVertex) {
  const surface::Mesh clean = io::readMesh(test::dataPath("cgal_cow.obj"));
  const surface::Mesh broken = io::readMesh(test::dataPath("defect_cow.obj"));
  EXPECT_FALSE(surface::hasDefectVertex(clean));
  EXPECT_TRUE(surface::hasDefectVertex(broken));
  EXPECT_FALSE(surface::hasDefectVertex(surface::makeIcosphere(2)));  // not an input mesh
  // The whole clean mesh as one region: no defect vertex in it.
  surface::Region all;
  for (std::size_t f = 0; f < clean.faceCount(); ++f) all.faces.push_back(surface::FaceId(f));
  EXPECT_FALSE(surface::firstDefectVertex(clean, all).has_value());
}

TEST(CanonicalOrder, IsTheOrderOfTheFullKeysWithSignedZerosAndTwins) {
  // A grid whose x runs through negative values, -0 and +0 (equal, so later corners decide),
  // with a twin of every face a little above it (same x): the integer form of x must order as
  // the doubles compare.
  std::vector<Vec3> pos;
  std::vector<std::array<surface::VertexId, 3>> tris;
  const int n = 9;
  for (double lift : {0.0, 0.25})
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i) {
        double x = (i - n / 2) * 0.5;
        if (i == n / 2) x = (j % 2) ? -0.0 : 0.0;
        pos.push_back({x, j * 0.5, lift});
      }
  for (int layer = 0; layer < 2; ++layer)
    for (int j = 0; j + 1 < n; ++j)
      for (int i = 0; i + 1 < n; ++i) {
        const int a = layer * n * n + j * n + i;
        tris.push_back({a, a + 1, a + n + 1});
        tris.push_back({a, a + n + 1, a + n});
      }
  const surface::Mesh m = surface::Mesh::fromTriangles(pos, tris);
  ASSERT_EQ(m.faceCount(), tris.size());
  std::vector<surface::FaceId> faces(m.faceCount());
  for (std::size_t f = 0; f < faces.size(); ++f) faces[f] = surface::FaceId(f);
  std::shuffle(faces.begin(), faces.end(), std::mt19937(5));
  std::vector<surface::FaceId> want = faces;
  auto lessV = [](const Vec3& a, const Vec3& b) {
    if (a.x != b.x) return a.x < b.x;
    if (a.y != b.y) return a.y < b.y;
    return a.z < b.z;
  };
  std::sort(want.begin(), want.end(), [&](surface::FaceId a, surface::FaceId b) {
    const auto pa = m.facePositions(a), pb = m.facePositions(b);
    for (int k = 0; k < 3; ++k) {
      if (lessV(pa[std::size_t(k)], pb[std::size_t(k)])) return true;
      if (lessV(pb[std::size_t(k)], pa[std::size_t(k)])) return false;
    }
    return a < b;
  });
  surface::sortCanonically(m, faces);
  EXPECT_EQ(faces, want);
  // -0 and +0 both start faces here, so the signed zeros were compared.
  std::size_t negZero = 0;
  for (surface::FaceId f : faces) negZero += std::signbit(m.facePositions(f)[0].x) && m.facePositions(f)[0].x == 0;
  EXPECT_GT(negZero, 0u);
}

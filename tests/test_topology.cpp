// Topology measured from face lists (surface/topology.h), the checker the cut tests rely on.
#include <gtest/gtest.h>

#include "surface/primitives.h"
#include "surface/topology.h"

using namespace jz;

TEST(Topology, ClosedSphere) {
  const auto t = surface::analyzeTopology(surface::makeIcosphere(3));
  EXPECT_TRUE(t.isManifold());
  EXPECT_EQ(t.boundaryLoops, 0u);
  EXPECT_EQ(t.eulerCharacteristic(), 2);
  EXPECT_EQ(t.components, 1u);
}

TEST(Topology, GridIsADisk) {
  const auto t = surface::analyzeTopology(surface::makeGrid(5, 1.0));
  EXPECT_TRUE(t.isManifold());
  EXPECT_EQ(t.boundaryLoops, 1u);
  EXPECT_EQ(t.eulerCharacteristic(), 1);
}

TEST(Topology, DetectsNonManifoldAndFlippedFaces) {
  // Three triangles on one edge.
  EXPECT_EQ(surface::analyzeTopology({{0, 1, 2}, {1, 0, 3}, {0, 1, 4}}).nonManifoldEdges, 1u);
  // Two faces with the same edge direction (inconsistent orientation).
  EXPECT_EQ(surface::analyzeTopology({{0, 1, 2}, {0, 1, 3}}).nonManifoldEdges, 1u);
  // Their consistent counterparts have none.
  EXPECT_EQ(surface::analyzeTopology({{0, 1, 2}, {1, 0, 3}}).nonManifoldEdges, 0u);
  EXPECT_TRUE(surface::analyzeTopology({{0, 1, 2}, {1, 0, 3}}).isManifold());
  // Two fans touching at one vertex (bow tie).
  const auto bow = surface::analyzeTopology({{0, 1, 2}, {0, 3, 4}});
  EXPECT_EQ(bow.nonManifoldVertices, 1u);
  EXPECT_FALSE(bow.isManifold());
}

// The geodesic sphere of any frequency (tests' and benchmarks' meshes of a chosen size): a
// closed sphere of 20 n^2 outward faces, every vertex on the sphere.
TEST(Topology, GeodesicSphereOfAnyFrequency) {
  for (int n : {1, 3, 7}) {
    const surface::Mesh m = surface::makeGeodesicSphere(n, 2.0);
    EXPECT_EQ(m.faceCount(), std::size_t(20 * n * n));
    const auto t = surface::analyzeTopology(m);
    EXPECT_TRUE(t.isManifold());
    EXPECT_EQ(t.boundaryLoops, 0u);
    EXPECT_EQ(t.eulerCharacteristic(), 2);
    for (std::size_t v = 0; v < m.vertexCount(); ++v) EXPECT_NEAR(glm::length(m.position(surface::VertexId(v))), 2.0, 1e-12);
    for (std::size_t f = 0; f < m.faceCount(); ++f) {
      const auto p = m.facePositions(surface::FaceId(f));
      EXPECT_GT(glm::dot(glm::cross(p[1] - p[0], p[2] - p[0]), p[0] + p[1] + p[2]), 0) << "face " << f << " winds inward";
    }
  }
}

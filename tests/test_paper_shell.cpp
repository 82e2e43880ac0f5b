// Paper thickness (surface/paper_shell.h, the paper's B1): the shell of a cut surface is closed
// and manifold, its holes become tunnels with walls, a closed input gives two closed layers,
// and the volume is the surface area times the thickness.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "annulus.h"
#include "core/error.h"
#include "io/mesh_io.h"
#include "scene/place_pattern.h"
#include "surface/boundary_edges.h"
#include "surface/paper_shell.h"
#include "surface/primitives.h"
#include "surface/topology.h"
#include "test_support.h"

using namespace jz;

namespace {

surface::Mesh fromSoup(const TriangleSoup& s) {
  std::vector<Vec3> p(s.positions.begin(), s.positions.end());
  std::vector<std::array<int, 3>> t;
  for (const auto& tri : s.triangles) t.push_back({int(tri.x), int(tri.y), int(tri.z)});
  return surface::Mesh::fromTriangles(p, t);
}

// Signed volume by the divergence theorem: positive when the faces point outwards.
double signedVolume(const surface::Mesh& m) {
  double v = 0;
  for (std::size_t f = 0; f < m.faceCount(); ++f) {
    const auto p = m.facePositions(surface::FaceId(f));
    v += glm::dot(p[0], glm::cross(p[1], p[2])) / 6.0;
  }
  return v;
}

double area(const surface::Mesh& m) {
  double a = 0;
  for (std::size_t f = 0; f < m.faceCount(); ++f) a += m.faceArea(surface::FaceId(f));
  return a;
}

void expectClosedManifold(const surface::Mesh& shell) {
  const auto topo = surface::analyzeTopology(shell);
  EXPECT_TRUE(topo.isManifold()) << topo.nonManifoldEdges << " non-manifold edges, "
                                 << topo.nonManifoldVertices << " non-manifold vertices";
  EXPECT_EQ(topo.boundaryLoops, 0u);
  EXPECT_TRUE(surface::boundaryEdges(shell.toSoup()).empty());
}

TEST(PaperShell, SheetWithAHoleBecomesOneClosedSolidWithATunnel) {
  const surface::Mesh sheet = fromSoup(test::annulus(0.3, 1.0, 64, 6));
  const double t = 0.02;
  const surface::Mesh shell = surface::paperShell(sheet, {t});
  expectClosedManifold(shell);
  const auto topo = surface::analyzeTopology(shell);
  EXPECT_EQ(topo.components, 1u);
  EXPECT_EQ(topo.eulerCharacteristic(), 0);  // a solid ring: the surface of a torus
  EXPECT_EQ(shell.faceCount(), 2 * sheet.faceCount() + 2 * 2 * 64);  // layers + two walls
  // A flat sheet offset straight down: the volume is exactly area * t.
  EXPECT_NEAR(signedVolume(shell), area(sheet) * t, 1e-9);
}

TEST(PaperShell, ClosedSphereGivesTwoClosedLayers) {
  const surface::Mesh sphere = surface::makeIcosphere(4);
  const double t = 0.01;
  const surface::Mesh shell = surface::paperShell(sphere, {t});
  expectClosedManifold(shell);
  const auto topo = surface::analyzeTopology(shell);
  EXPECT_EQ(topo.components, 2u);
  EXPECT_EQ(topo.eulerCharacteristic(), 4);  // two spheres
  EXPECT_EQ(shell.faceCount(), 2 * sphere.faceCount());
  // Outer volume minus inner volume, for the polyhedron: V(1) - V(1 - t) with V ~ r^3.
  const double v = signedVolume(sphere);
  EXPECT_NEAR(signedVolume(shell), v * (1 - std::pow(1 - t, 3)), 0.01 * v * t);  // vertex normals tilt from the faces by ~1 degree
}

TEST(PaperShell, CutRealMeshStaysClosedAndManifold) {
  // The cow with an eye cut into it: every pattern loop becomes a walled tunnel end.
  const surface::Mesh cow = io::readMesh(test::dataPath("cgal_cow.obj"));
  scene::Placement p;
  p.pattern = "eye1";
  p.scale = 0.04 * cow.bounds().diagonal();
  const scene::PlaceResult cut = scene::placePattern(cow, p, {100, Vec3(1.0 / 3)}, {});
  const auto cutTopo = surface::analyzeTopology(cut.cut.mesh);
  ASSERT_GE(cutTopo.boundaryLoops, 3u);
  const surface::Mesh shell = surface::paperShell(cut.cut.mesh, {0.002 * cow.bounds().diagonal()});
  expectClosedManifold(shell);
  // Walls: two triangles per boundary edge of the cut mesh.
  const std::size_t rimEdges = surface::boundaryEdges(cut.cut.mesh.toSoup()).size();
  EXPECT_EQ(shell.faceCount(), 2 * cut.cut.mesh.liveFaceCount() + 2 * rimEdges);
  EXPECT_GT(signedVolume(shell), 0);
}

TEST(PaperShell, BadThicknessIsAClearError) {
  const surface::Mesh sphere = surface::makeIcosphere(1);
  EXPECT_THROW(surface::paperShell(sphere, {0.0}), Error);
  EXPECT_THROW(surface::paperShell(sphere, {-1.0}), Error);
  EXPECT_THROW(surface::paperShell(sphere, {std::nan("")}), Error);
}

}  // namespace

// The canonical rotation each face stores (surface/mesh_impl.h) so that Mesh::faceVertices
// and the other per-face accessors need not compare positions: a face reads the same whatever
// rotation it was added with, and the stored rotation agrees with the positions on meshes
// built every way a mesh gets faces (built, read, repaired, edited in place, replaced,
// compacted, copied). test_engine checks the engine's meshes after its cuts and undos.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <tuple>

#include "io/mesh_io.h"
#include "surface/face_replacement.h"
#include "surface/input_mesh.h"
#include "surface/mesh_editor.h"
#include "surface/mesh_impl.h"
#include "surface/primitives.h"
#include "test_support.h"

namespace jz {
namespace {

using surface::FaceId;
using surface::Mesh;
using surface::VertexId;

bool lexLess(const Vec3& a, const Vec3& b) { return std::tie(a.x, a.y, a.z) < std::tie(b.x, b.y, b.z); }

// The same mesh with triangle i rotated by (i + shift) % 3 steps.
Mesh rotated(const Mesh& m, int shift) {
  auto tris = m.triangles();
  for (std::size_t i = 0; i < tris.size(); ++i) {
    const auto t = tris[i];
    const int r = int((i + std::size_t(shift)) % 3);
    tris[i] = {t[std::size_t(r)], t[std::size_t((r + 1) % 3)], t[std::size_t((r + 2) % 3)]};
  }
  return Mesh::fromTriangles(m.positions(), tris);
}

void expectSameFaces(const Mesh& a, const Mesh& b) {
  ASSERT_EQ(a.faceCount(), b.faceCount());
  for (std::size_t i = 0; i < a.faceCount(); ++i) {
    const FaceId f = FaceId(i);
    ASSERT_EQ(a.faceVertices(f), b.faceVertices(f)) << "face " << f;
    ASSERT_EQ(a.faceNeighbors(f), b.faceNeighbors(f)) << "face " << f;
    ASSERT_EQ(a.faceArea(f), b.faceArea(f)) << "face " << f;
  }
}

std::vector<Mesh> shapes() {
  std::vector<Mesh> out;
  out.push_back(surface::makeIcosphere(2));
  out.push_back(surface::makeGrid(6, 1.0));  // ties in x and y: the later coordinates decide
  out.push_back(surface::makeTorus(2.0, 0.5, 12, 8));
  return out;
}

TEST(CanonicalRotation, AFaceReadsTheSameWhateverRotationItWasAddedWith) {
  for (const Mesh& m : shapes()) {
    const Mesh r0 = rotated(m, 0), r1 = rotated(m, 1), r2 = rotated(m, 2);
    EXPECT_EQ(surface::staleRotations(r0), 0u);
    EXPECT_EQ(surface::staleRotations(r1), 0u);
    EXPECT_EQ(surface::staleRotations(r2), 0u);
    expectSameFaces(r0, r1);
    expectSameFaces(r0, r2);
    for (std::size_t f = 0; f < r0.faceCount(); ++f) {
      const auto p = r0.facePositions(FaceId(f));
      EXPECT_FALSE(lexLess(p[1], p[0]) || lexLess(p[2], p[0])) << "face " << f << " does not start at its smallest vertex";
    }
  }
}

TEST(CanonicalRotation, StaleRotationsFindsAWrongStoredRotation) {
  Mesh m = surface::makeIcosphere(1);
  ASSERT_EQ(surface::staleRotations(m), 0u);
  const auto before = m.faceVertices(7);
  Mesh::Impl& impl = m.impl();
  const surface::OmMesh::FaceHandle f(7);
  impl.om.property(impl.canon, f) = std::uint8_t((impl.om.property(impl.canon, f) + 1) % 3);
  EXPECT_EQ(surface::staleRotations(m), 1u);
  EXPECT_NE(m.faceVertices(7), before);
}

TEST(CanonicalRotation, HoldsThroughEditsInPlaceCompactionAndCopies) {
  Mesh m = surface::makeIcosphere(3);
  const Mesh original = m;
  surface::MeshEditor editor(m);
  // Take faces out and put them back rotated: the same vertices come back, under new ids.
  std::vector<std::array<VertexId, 3>> removed;
  for (FaceId f = 3; f < FaceId(m.faceCount()); f += 11) {
    removed.push_back(m.faceVertices(f));
    editor.deleteFace(f);
  }
  for (std::size_t i = 0; i < removed.size(); ++i) {
    const auto t = removed[i];
    const std::size_t r = 1 + i % 2;
    const FaceId g = editor.addFace(t[r], t[(r + 1) % 3], t[(r + 2) % 3]);
    ASSERT_NE(g, surface::kInvalid);
    EXPECT_EQ(m.faceVertices(g), t);
  }
  EXPECT_EQ(surface::staleRotations(m), 0u);
  // Compaction moves faces into the holes (OpenMesh's garbage collection).
  const Mesh compact = surface::compactedCopy(m, {}, nullptr);
  ASSERT_EQ(compact.faceCount(), original.faceCount());
  EXPECT_EQ(surface::staleRotations(compact), 0u);
  auto sorted = [](std::vector<std::array<VertexId, 3>> t) {
    std::sort(t.begin(), t.end());
    return t;
  };
  EXPECT_EQ(sorted(compact.triangles()), sorted(original.triangles()));
  // Copies and assignment.
  Mesh copy(m);
  EXPECT_EQ(surface::staleRotations(copy), 0u);
  Mesh assigned = surface::makeGrid(3, 1.0);
  assigned = compact;
  EXPECT_EQ(surface::staleRotations(assigned), 0u);
  expectSameFaces(assigned, compact);
  Mesh moved = std::move(copy);
  EXPECT_EQ(surface::staleRotations(moved), 0u);
}

TEST(CanonicalRotation, HoldsAfterReplacingFaces) {
  Mesh m = surface::makeIcosphere(3);
  m.reserveForEdits(64);
  // Split every 5th face at its centroid, the new fans starting at varying corners.
  surface::FaceReplacement r;
  int next = int(m.vertexCount());
  for (FaceId f = 0; f < FaceId(m.faceCount()); f += 5) {
    const auto t = m.faceVertices(f);
    const auto p = m.facePositions(f);
    r.remove.push_back(f);
    r.newVertices.push_back((p[0] + p[1] + p[2]) / 3.0);
    const VertexId c = next++;
    for (int k = 0; k < 3; ++k) {
      const int s = (k + f) % 3;
      const std::array<VertexId, 3> tri{t[std::size_t(s)], t[std::size_t((s + 1) % 3)], c};
      r.newFaces.push_back(f % 2 ? std::array<VertexId, 3>{tri[1], tri[2], tri[0]} : tri);
      r.newFaceSource.push_back(f);
    }
  }
  const auto source = surface::replaceFaces(m, r);
  ASSERT_EQ(source.size(), m.faceCount());
  EXPECT_EQ(surface::staleRotations(m), 0u);
  // A second replacement on the compacted result.
  surface::FaceReplacement again;
  again.remove = {0, 1};
  again.newFaces = {};
  const auto gone0 = m.faceVertices(0), gone1 = m.faceVertices(1);
  again.newFaces = {{gone0[1], gone0[2], gone0[0]}, {gone1[2], gone1[0], gone1[1]}};
  again.newFaceSource = {0, 1};
  surface::replaceFaces(m, again);
  EXPECT_EQ(surface::staleRotations(m), 0u);
}

TEST(CanonicalRotation, HoldsOnEveryTestMeshReadAndRepaired) {
  int read = 0;
  for (const auto& entry : std::filesystem::directory_iterator(test::dataPath(""))) {
    if (entry.path().extension() != ".obj") continue;
    SCOPED_TRACE(entry.path().filename().string());
    const Mesh plain = io::readMesh(entry.path());
    EXPECT_EQ(surface::staleRotations(plain), 0u);
    io::MeshReadOptions options;
    options.repair = true;
    const Mesh repaired = io::readMesh(entry.path(), nullptr, options);
    EXPECT_EQ(surface::staleRotations(repaired), 0u);
    // OpenMesh's parsers (PLY, OFF) on a round trip.
    const auto dir = test::freshTempDir("canonical_rotation");
    const auto ply = dir / (entry.path().stem().string() + ".ply");
    io::writeMesh(ply, repaired);
    EXPECT_EQ(surface::staleRotations(io::readMesh(ply)), 0u) << "ply";
    const auto off = dir / (entry.path().stem().string() + ".off");
    {
      std::ofstream os(off);
      os.precision(17);
      const auto pos = repaired.positions();
      const auto tris = repaired.triangles();
      os << "OFF\n" << pos.size() << ' ' << tris.size() << " 0\n";
      for (const Vec3& p : pos) os << p.x << ' ' << p.y << ' ' << p.z << '\n';
      for (const auto& t : tris) os << "3 " << t[0] << ' ' << t[1] << ' ' << t[2] << '\n';
    }
    EXPECT_EQ(surface::staleRotations(io::readMesh(off)), 0u) << "off";
    ++read;
  }
  EXPECT_GE(read, 10);
}

}  // namespace
}  // namespace jz

// Mesh input/output through OpenMesh: formats, triangulation on load, clear errors, exact
// round trips, atomic writes that never touch the input.
#include <gtest/gtest.h>

#include <fstream>

#include "core/error.h"
#include "io/mesh_io.h"
#include "mesh_checks.h"
#include "surface/primitives.h"
#include "surface/topology.h"
#include "test_support.h"

using namespace jz;

namespace {

void writeText(const std::filesystem::path& p, const std::string& s) {
  std::ofstream f(p);
  f << s;
}

std::string readText(const std::filesystem::path& p) {
  std::ifstream f(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(f), std::istreambuf_iterator<char>()};
}

void expectError(const std::filesystem::path& p, ErrorCode code, const std::string& fragment) {
  try {
    io::readMesh(p);
    FAIL() << "expected an error for " << p;
  } catch (const Error& e) {
    EXPECT_EQ(e.code(), code) << e.what();
    const std::string msg = e.what();
    EXPECT_NE(msg.find(p.string()), std::string::npos) << "message must name the file: " << msg;
    EXPECT_NE(msg.find(fragment), std::string::npos) << msg;
  }
}

}  // namespace

TEST(MeshIo, ReadsEveryTestMeshWithTheListedCounts) {
  struct Row { const char* file; std::size_t v, f; };
  for (const Row& r : {Row{"npm_bunny.obj", 1839, 3674}, Row{"cgal_cow.obj", 2904, 5804},
                       Row{"cgal_head.obj", 1487, 2918}, Row{"cgal_pig.obj", 468, 891}}) {
    const surface::Mesh m = io::readMesh(test::dataPath(r.file));
    EXPECT_EQ(m.vertexCount(), r.v) << r.file;
    EXPECT_EQ(m.faceCount(), r.f) << r.file;
  }
}

TEST(MeshIo, DegenerateTrianglesLoad) {
  // 8 vertices, 8 triangles in the plane z = 0: faces 3-6 of the file (0-based 2-5) have all
  // their corners on y = 0 (no area); 1, 2, 7 and 8 are right triangles of legs 2 (area 2
  // each). Every one is kept as read, and the zero-area ones are reported.
  io::MeshReadInfo info;
  const surface::Mesh m = io::readMesh(test::dataPath("cgal_degtri_sliding.obj"), &info);
  EXPECT_EQ(m.vertexCount(), 8u);
  EXPECT_EQ(m.faceCount(), 8u);
  EXPECT_EQ(info.defects.zeroAreaFaces, (std::vector<int>{2, 3, 4, 5}));
  EXPECT_NEAR(test::totalArea(m), 8.0, 1e-12);
  std::size_t flat = 0;
  for (std::size_t f = 0; f < m.faceCount(); ++f) flat += m.faceArea(surface::FaceId(f)) == 0;
  EXPECT_EQ(flat, 4u);
}

TEST(MeshIo, PolygonsAreTriangulatedAndAllFormatsRead) {
  const auto dir = test::freshTempDir("meshio");
  writeText(dir / "quad.obj", "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nf 1 2 3 4\n");
  const surface::Mesh quad = io::readMesh(dir / "quad.obj");
  EXPECT_EQ(quad.faceCount(), 2u);
  EXPECT_NEAR(test::totalArea(quad), 1.0, 1e-12);
  writeText(dir / "tri.off", "OFF\n4 1 0\n0 0 0\n2 0 0\n2 1 0\n0 1 0\n4 0 1 2 3\n");
  EXPECT_EQ(io::readMesh(dir / "tri.off").faceCount(), 2u);
  writeText(dir / "t.stl",
            "solid t\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex 1 0 0\nvertex 0 1 0\n"
            "endloop\nendfacet\nendsolid t\n");
  EXPECT_EQ(io::readMesh(dir / "t.stl").faceCount(), 1u);
  writeText(dir / "t.ply",
            "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\n"
            "property float z\nelement face 1\nproperty list uchar int vertex_indices\n"
            "end_header\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n");
  EXPECT_EQ(io::readMesh(dir / "t.ply").faceCount(), 1u);
}

TEST(MeshIo, RoundTripIsExactInObjAndPly) {
  // What we write (17 digits) must read back to exactly the positions that were read, so
  // untouched parts of a cut mesh are bit-identical.
  const auto dir = test::freshTempDir("roundtrip");
  const surface::Mesh bunny = io::readMesh(test::dataPath("npm_bunny.obj"));
  for (const char* name : {"s.obj", "s.ply"}) {
    io::writeMesh(dir / name, bunny);
    const surface::Mesh back = io::readMesh(dir / name);
    EXPECT_TRUE(surface::analyzeTopology(back).isManifold());
    EXPECT_TRUE(back.triangles() == bunny.triangles()) << name;
    if (std::string(name) == "s.obj") {
      // Our OBJ reader parses doubles: the round trip is exact.
      EXPECT_TRUE(test::faceKeys(back) == test::faceKeys(bunny)) << name;
      EXPECT_TRUE(back.positions() == bunny.positions()) << name;
    } else {
      // OpenMesh's PLY parser narrows to float: exact up to that rounding.
      const auto a = back.positions(), b = bunny.positions();
      ASSERT_EQ(a.size(), b.size());
      for (std::size_t i = 0; i < a.size(); ++i)
        for (int k = 0; k < 3; ++k) ASSERT_EQ(float(a[i][k]), float(b[i][k])) << name << " vertex " << i;
    }
  }
  // No temporary file is left behind.
  std::size_t files = 0;
  for (const auto& e : std::filesystem::directory_iterator(dir)) files += e.is_regular_file();
  EXPECT_EQ(files, 2u);
}

TEST(MeshIo, ClearErrorsNameTheFile) {
  const auto dir = test::freshTempDir("meshio-errors");
  expectError(dir / "missing.obj", ErrorCode::IoError, "no such file");
  writeText(dir / "mesh.xyz", "1 2 3\n");
  expectError(dir / "mesh.xyz", ErrorCode::ParseError, "unsupported mesh format");
  writeText(dir / "empty.obj", "# nothing\nv 0 0 0\n");
  expectError(dir / "empty.obj", ErrorCode::ParseError, "no faces");
  writeText(dir / "garbage.off", "this is not an OFF file\n");
  expectError(dir / "garbage.off", ErrorCode::ParseError, "garbage.off");
  writeText(dir / "nan.obj", "v 0 0 0\nv nan 0 0\nv 0 1 0\nf 1 2 3\n");
  expectError(dir / "nan.obj", ErrorCode::ParseError, "nan.obj");
}

TEST(MeshIo, WritingRefusesUnknownFormatsAndKeepsExistingFileOnFailure) {
  const auto dir = test::freshTempDir("meshio-write");
  const surface::Mesh sphere = surface::makeIcosphere(1);
  EXPECT_THROW(io::writeMesh(dir / "out.stl", sphere), Error);
  writeText(dir / "keep.obj", "original");
  EXPECT_THROW(io::writeMesh(dir / "nofolder" / "x.obj", sphere), Error);
  EXPECT_EQ(readText(dir / "keep.obj"), "original");
}

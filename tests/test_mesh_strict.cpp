// Strict reading (io/obj_reader.h, io/mesh_io.h): a coordinate that is not a finite number, a
// face index 0 or out of range, a malformed line is an error naming file and line (exit 2 on
// the command line); coordinates are read at full double precision; nothing is dropped.
#include <gtest/gtest.h>

#include <fstream>

#include "cli_run.h"
#include "core/error.h"
#include "io/mesh_io.h"
#include "io/obj_reader.h"
#include "test_support.h"

using namespace jz;

namespace {

void expectObjError(const std::string& text, int line, const std::string& fragment) {
  try {
    io::parseObj(text, "bad.obj");
    FAIL() << "expected an error for:\n" << text;
  } catch (const Error& e) {
    EXPECT_EQ(e.code(), ErrorCode::ParseError) << e.what();
    const std::string msg = e.what();
    EXPECT_EQ(msg.rfind("bad.obj:" + std::to_string(line) + ": ", 0), 0u) << msg;
    EXPECT_NE(msg.find(fragment), std::string::npos) << msg;
  }
}

const std::string kTri = "v 0 0 0\nv 1 0 0\nv 0 1 0\n";

}  // namespace

TEST(ObjStrict, NonFiniteAndOverflowingCoordinatesNameTheLine) {
  expectObjError("v 0 0 0\nv nan 0 0\nv 0 1 0\nf 1 2 3\n", 2, "not a finite number");
  expectObjError("v 0 0 0\nv 1 0 0\nv 0 inf 0\nf 1 2 3\n", 3, "not a finite number");
  expectObjError("v 0 0 0\nv 1 0 -infinity\n", 2, "not a finite number");
  expectObjError("v 0 0 0\nv 1e999 0 0\n", 2, "overflows");
  expectObjError("v 0 0 0\nv 1 0 0\nv 0 -1e400 0\n", 3, "overflows");
  expectObjError("v 0 0 0x\n", 1, "not a number");
  expectObjError("v 0 0 1.0.0\n", 1, "not a number");
  // An underflow is not an error: it is the nearest double.
  EXPECT_EQ(io::parseObj("v 1e-400 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n", "u.obj").positions[0].x, 0.0);
}

TEST(ObjStrict, FaceIndicesZeroOutOfRangeOrMalformed) {
  expectObjError(kTri + "f 0 1 2\n", 4, "face index 0");
  expectObjError(kTri + "f 1 2 3\n\nf 1 2 4\n", 6, "past the last vertex");
  expectObjError(kTri + "f -1 -2 -4\n", 4, "before the first vertex");
  expectObjError(kTri + "f 1 2\n", 4, "at least 3 vertices");
  expectObjError(kTri + "f 1 2 x\n", 4, "not an index");
  expectObjError(kTri + "f 1/1/1 2/a 3\n", 4, "not an index");
  expectObjError(kTri + "f 1// 2 3\n", 4, "malformed");
  expectObjError(kTri + "v 1 2\n", 4, "3 coordinates");
  expectObjError(kTri + "vertex 1 2 3\n", 4, "unknown statement");
}

TEST(ObjStrict, RelativeIndicesCommentsAndPolygons) {
  // Negative indices count back from the last vertex read so far (OBJ specification).
  const io::RawMesh m = io::parseObj(
      "# comment\nv 0 0 0\nv 1 0 0 1\nv 1 1 0 # trailing comment\r\nv 0 1 0 0.5 0.5 0.5\n"
      "vt 0 0\nvn 0 0 1\ng group\nusemtl paper\ns off\nf -4/1/1 -3//1 -2 -1\nf 1 3 4\n", "ok.obj");
  ASSERT_EQ(m.positions.size(), 4u);
  ASSERT_EQ(m.triangles.size(), 3u);  // the quad fans into 2
  EXPECT_EQ(m.triangles[0], (std::array<int, 3>{0, 1, 2}));
  EXPECT_EQ(m.triangles[1], (std::array<int, 3>{0, 2, 3}));
  EXPECT_EQ(m.triangles[2], (std::array<int, 3>{0, 2, 3}));
  EXPECT_EQ(m.triangleLine[0], 11);
  EXPECT_EQ(m.triangleLine[2], 12);
}

TEST(ObjStrict, CoordinatesAtFullDoublePrecision) {
  // 0.1 + 0.2 is not a float; the nearest double must come back bit for bit.
  const surface::Mesh m = io::parseMesh("v 0.1 0.2 0.30000000000000004\nv 1 0 0\nv 0 1 0\nf 1 2 3\n", ".obj", "p.obj");
  EXPECT_EQ(m.position(0).z, 0.1 + 0.2);
  EXPECT_EQ(m.position(0).x, 0.1);
  EXPECT_NE(double(float(0.1)), 0.1);
}

TEST(ObjStrict, TheReportedFileLoadsAllOrNothing) {
  // 6 vertices and 8 faces, one vertex NaN: an error, never 5 vertices and 4 faces.
  std::string text = "v 0 0 1\nv 0 0 -1\nv 1 0 0\nv -1 0 0\nv 0 1 0\nv 0 nan 0\n";
  for (const char* f : {"1 3 5", "1 5 4", "1 4 6", "1 6 3", "2 5 3", "2 4 5", "2 6 4", "2 3 6"})
    text += std::string("f ") + f + "\n";
  expectObjError(text, 6, "not a finite number");
  text.replace(text.find("nan"), 3, "-1");
  const surface::Mesh m = io::parseMesh(text, ".obj", "octa.obj");
  EXPECT_EQ(m.vertexCount(), 6u);
  EXPECT_EQ(m.faceCount(), 8u);
}

TEST(MeshStrict, OtherFormatsAreCheckedToo) {
  auto expectError = [](const std::string& bytes, const std::string& ext, const std::string& fragment) {
    try {
      io::parseMesh(bytes, ext, "m" + ext);
      FAIL() << "expected an error for " << ext << ":\n" << bytes;
    } catch (const Error& e) {
      EXPECT_EQ(e.code(), ErrorCode::ParseError) << e.what();
      const std::string msg = e.what();
      EXPECT_EQ(msg.rfind("m" + ext + ": ", 0), 0u) << msg;
      EXPECT_NE(msg.find(fragment), std::string::npos) << msg;
    }
  };
  expectError("OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 7\n", ".off", "refers to vertex 7");
  expectError("ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\n"
              "property float z\nelement face 1\nproperty list uchar int vertex_indices\nend_header\n"
              "0 0 0\n1 0 0\n0 1 0\n3 0 1 3\n", ".ply", "refers to vertex 3");
  expectError("OFF\n3 0 0\n0 0 0\n1 0 0\n0 1 0\n", ".off", "no faces");
  expectError("solid x\nendsolid x\n", ".stl", "m.stl");
  // A PLY file that holds doubles is read as doubles.
  const surface::Mesh m = io::parseMesh(
      "ply\nformat ascii 1.0\nelement vertex 3\nproperty double x\nproperty double y\n"
      "property double z\nelement face 1\nproperty list uchar int vertex_indices\nend_header\n"
      "0.1 0 0\n1 0 0\n0 1 0\n3 0 1 2\n", ".ply", "d.ply");
  EXPECT_EQ(m.faceCount(), 1u);
}

TEST(MeshStrict, CommandLineExitsTwoNamingFileAndLine) {
  const auto dir = test::freshTempDir("strict-cli");
  std::ofstream(dir / "bad.obj") << "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 4\n";
  const test::CliResult r = test::runCli("info " + (dir / "bad.obj").string());
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_NE(r.output.find((dir / "bad.obj").string() + ":4: face index 4 is past the last vertex"),
            std::string::npos) << r.output;
}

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

namespace {

// OFF and PLY go through OpenMesh after io/openmesh_precheck.h has walked them: a count the
// bytes cannot back, a value that does not parse, a layout OpenMesh would misread are errors
// "NAME:LINE: ..." (ParseError, exit 2), raised before OpenMesh allocates anything.
// line 0: the message starts with the name only (formats whose reader gives no line).
void expectLineError(const std::string& bytes, const std::string& ext, int line, const std::string& fragment) {
  try {
    io::parseMesh(bytes, ext, "m" + ext);
    FAIL() << "expected an error for " << ext << ":\n" << bytes;
  } catch (const Error& e) {
    EXPECT_EQ(e.code(), ErrorCode::ParseError) << e.what();
    const std::string msg = e.what();
    std::string prefix = std::string("m").append(ext).append(":");
    if (line > 0) prefix.append(std::to_string(line)).append(": ");
    EXPECT_EQ(msg.rfind(prefix, 0), 0u) << msg;
    EXPECT_NE(msg.find(fragment), std::string::npos) << msg;
  }
}

}  // namespace

TEST(MeshStrict, OtherFormatsAreCheckedToo) {
  expectLineError("OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 7\n", ".off", 0, "refers to vertex 7");
  expectLineError("ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\n"
              "property float z\nelement face 1\nproperty list uchar int vertex_indices\nend_header\n"
              "0 0 0\n1 0 0\n0 1 0\n3 0 1 3\n", ".ply", 0, "refers to vertex 3");
  expectLineError("OFF\n3 0 0\n0 0 0\n1 0 0\n0 1 0\n", ".off", 0, "no faces");
  expectLineError("solid x\nendsolid x\n", ".stl", 0, "m.stl");
  // A PLY file that holds doubles is read as doubles.
  const surface::Mesh m = io::parseMesh(
      "ply\nformat ascii 1.0\nelement vertex 3\nproperty double x\nproperty double y\n"
      "property double z\nelement face 1\nproperty list uchar int vertex_indices\nend_header\n"
      "0.1 0 0\n1 0 0\n0 1 0\n3 0 1 2\n", ".ply", "d.ply");
  EXPECT_EQ(m.faceCount(), 1u);
}

namespace {

std::string fileBytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  EXPECT_TRUE(in) << path;
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

const std::string kOffTri = "0 0 0\n1 0 0\n0 1 0\n";
const std::string kPlyHead =
    "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\nproperty float z\n"
    "element face 1\nproperty list uchar int vertex_indices\nend_header\n";

std::string binaryPly(const std::string& format, int corners, std::size_t extraBytes) {
  std::string s = "ply\nformat " + format + " 1.0\nelement vertex 3\nproperty float x\nproperty float y\n"
                  "property float z\nelement face 1\nproperty list uchar int vertex_indices\nend_header\n";
  const float xyz[9] = {0, 0, 0, 1, 0, 0, 0, 1, 0};
  const bool big = format == "binary_big_endian";
  auto put = [&](const void* p, std::size_t n) {
    const char* c = static_cast<const char*>(p);
    for (std::size_t k = 0; k < n; ++k) s += c[big ? n - 1 - k : k];  // x86-64 is little-endian
  };
  for (float v : xyz) put(&v, 4);
  s += char(corners);
  for (int k = 0; k < std::min(corners, 3); ++k) put(&k, 4);
  s += std::string(extraBytes, '\0');
  return s;
}

}  // namespace

TEST(OffStrict, CountsThatTheFileCannotHoldAreRefusedWithTheirLine) {
  // A face that claims 2^32 - 1 corners: OpenMesh read it as unsigned and pushed that many
  // handles (fuzz_mesh_off); -1 is the same number to it.
  expectLineError("OFF\n3 1 0\n" + kOffTri + "4294967295 0 1 2\n", ".off", 6, "not a corner count");
  expectLineError("OFF\n3 1 0\n" + kOffTri + "-1 0 1 2\n", ".off", 6, "not a corner count");
  expectLineError("OFF\n3 1 0\n" + kOffTri + "2000000000 0 1 2\n", ".off", 6, "only 3 vertex indices");
  expectLineError("OFF\n3 1 0\n" + kOffTri + "2 0 1 \n", ".off", 6, "at least 3");
  expectLineError("OFF\n2000000000 1 0\n" + kOffTri + "3 0 1 2\n", ".off", 2, "more than the 26 bytes after it");
  expectLineError("OFF\n3 2 0\n" + kOffTri + "3 0 1 2\n", ".off", 2, "claims 3 vertices and 2 faces, more than the 26");
  expectLineError("OFF\n3 2 0\n0.0 0.0 0.0\n1.0 0.0 0.0\n0.0 1.0 0.0\n3 0 1 2\n", ".off", 6,
                  "ends after 1 of the 2 faces");
  expectLineError("OFF\n3 1 0\n" + kOffTri + "3 0 1 2\n3 0 1 2\n", ".off", 7, "more data after the 1 faces");
  expectLineError("OFF\n3 1\n" + kOffTri + "3 0 1 2\n", ".off", 2, "vertex, face and edge counts");
  // No newline at the end is fine.
  EXPECT_EQ(io::parseMesh("OFF\n3 1 0\n" + kOffTri + "3 0 1 2", ".off", "m.off").faceCount(), 1u);
  // What fuzz_mesh_off found: a first line that only starts like "OFF".
  expectLineError(fileBytes(std::string(JZ_SOURCE_DIR) + "/fuzz/corpus/mesh_off/face-corners-oom"), ".off", 1,
                  "found 'OFF62'");
}

TEST(OffStrict, ValuesAndLayoutsOpenMeshWouldMisreadAreRefused) {
  expectLineError("OFF\n3 1 0\n0 0\n1.0 0 0\n0 1 0\n3 0 1 2\n", ".off", 3, "vertex 0: expected 3 coordinates");
  expectLineError("OFF\n3 1 0\n0 0 0\n1 nan 0\n0 1 0\n3 0 1 2\n", ".off", 4, "vertex 1: 'nan' is not a finite");
  expectLineError("OFF\n3 1 0\n0 0 0\n1 0 0\n0 1e39 0\n3 0 1 2\n", ".off", 5, "float's range");
  expectLineError("OFF\n3 1 0\n" + kOffTri + "3 0 1 x\n", ".off", 6, "'x' is not a vertex index");
  expectLineError("OFF\n3 1 0\n" + kOffTri + "3 0 1 2 255 0 0\n", ".off", 6, "values after its 3 corners");
  expectLineError("OFF\n# made by hand\n3 1 0\n" + kOffTri + "3 0 1 2\n", ".off", 2, "comments");
  expectLineError("OFF 3 1 0\n" + kOffTri + "3 0 1 2\n", ".off", 1, "the counts go on the line after 'OFF'");
  expectLineError("OFF BINARY\n", ".off", 1, "binary OFF is not supported");
  expectLineError("\nOFF\n3 1 0\n" + kOffTri + "3 0 1 2\n", ".off", 1, "found an empty line");
  expectLineError("4OFF\n3 1 0\n" + kOffTri + "3 0 1 2\n", ".off", 1, "3-dimensional");
}

TEST(OffStrict, ValidVariantsStillRead) {
  // Normals and colours after the coordinates, CR LF line ends, blank lines, a quad.
  for (const std::string& text :
       {std::string("NOFF\n4 1 0\n0 0 0 0 0 1\n2 0 0 0 0 1\n2 1 0 0 0 1\n0 1 0 0 0 1\n4 0 1 2 3\n"),
        std::string("COFF\r\n4 1 0\r\n\r\n0 0 0 255 0 0 255\r\n2 0 0 255 0 0 255\r\n2 1 0 1 1 1 1\r\n"
                    "0 1 0 0 0 0 0\r\n4 0 1 2 3\r\n\r\n")}) {
    const surface::Mesh m = io::parseMesh(text, ".off", "ok.off");
    EXPECT_EQ(m.faceCount(), 2u) << text;
    EXPECT_EQ(m.vertexCount(), 4u) << text;
    double maxX = 0, maxZ = 0;
    for (std::size_t v = 0; v < m.vertexCount(); ++v) {
      maxX = std::max(maxX, m.position(surface::VertexId(v)).x);
      maxZ = std::max(maxZ, m.position(surface::VertexId(v)).z);
    }
    EXPECT_EQ(maxX, 2.0) << "the coordinates, not the normals or colours, are the positions: " << text;
    EXPECT_EQ(maxZ, 0.0) << text;
  }
}

TEST(PlyStrict, HeaderCountsAreCheckedAgainstTheBytesPresent) {
  // ascii: at least one byte per value.
  std::string big = kPlyHead;
  big.replace(big.find("vertex 3"), 8, "vertex 2000000000");
  expectLineError(big + kOffTri + "3 0 1 2\n", ".ply", 3, "more than the");
  // binary: exactly the bytes the header and the list counts add up to.
  EXPECT_EQ(io::parseMesh(binaryPly("binary_little_endian", 3, 0), ".ply", "b.ply").faceCount(), 1u);
  EXPECT_EQ(io::parseMesh(binaryPly("binary_big_endian", 3, 0), ".ply", "b.ply").faceCount(), 1u);
  std::string bigBinary = binaryPly("binary_little_endian", 3, 0);
  bigBinary.replace(bigBinary.find("face 1"), 6, "face 100000");
  expectLineError(bigBinary, ".ply", 7, "more than the");
  expectLineError(binaryPly("binary_little_endian", 255, 0), ".ply", 7, "ends inside face 0");
  expectLineError(binaryPly("binary_little_endian", 3, 5), ".ply", 7, "5 bytes after the last element");
  // A list count past the end of an ascii line.
  expectLineError(kPlyHead + kOffTri + "200 0 1 2\n", ".ply", 13, "fewer values");
}

TEST(PlyStrict, MalformedHeadersAndValuesNameTheirLine) {
  // What fuzz_mesh_ply found: a count that is a type name, an unknown type, no end_header.
  expectLineError(fileBytes(std::string(JZ_SOURCE_DIR) + "/fuzz/corpus/mesh_ply/header-count-oom"), ".ply", 3,
                  "element NAME COUNT");
  const std::string h = kPlyHead;
  auto edit = [&](const std::string& from, const std::string& to) {
    std::string s = h;
    return s.replace(s.find(from), from.size(), to);
  };
  expectLineError(edit("uchar", "uchaz") + kOffTri + "3 0 1 2\n", ".ply", 8, "known types");
  expectLineError(edit("end_header", "end_he.der") + kOffTri + "3 0 1 2\n", ".ply", 9, "unknown header line");
  expectLineError(h.substr(0, h.find("end_header")), ".ply", 8, "no end_header");
  expectLineError(edit("property float z\n", "") + kOffTri + "3 0 1 2\n", ".ply", 3, "x, y and z");
  expectLineError(h + "0 0 0\n1 x 0\n0 1 0\n3 0 1 2\n", ".ply", 11, "'x' is not a valid value of 'y'");
  expectLineError(h + kOffTri + "3 0 1.5 2\n", ".ply", 13, "'1.5' is not a valid value");
  expectLineError(h + "0 0\n1 0 0\n0 1 0\n3 0 1 2\n", ".ply", 10, "fewer values");
  expectLineError(h + kOffTri + "3 0 1 2\nextra\n", ".ply", 14, "more data after");
  std::string crlf = binaryPly("binary_little_endian", 3, 0);
  crlf.replace(crlf.find("end_header\n"), 11, "end_header\r\n");
  expectLineError(crlf, ".ply", 9, "CR LF");
  // ascii with CR LF line ends reads.
  std::string dos;
  for (char c : h + kOffTri + "3 0 1 2\n") dos += c == '\n' ? std::string("\r\n") : std::string(1, c);
  EXPECT_EQ(io::parseMesh(dos, ".ply", "dos.ply").faceCount(), 1u);
}

TEST(MeshStrict, CommandLineExitsTwoNamingFileAndLine) {
  const auto dir = test::freshTempDir("strict-cli");
  std::ofstream(dir / "bad.obj") << "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 4\n";
  const test::CliResult r = test::runCli("info " + (dir / "bad.obj").string());
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_NE(r.output.find((dir / "bad.obj").string() + ":4: face index 4 is past the last vertex"),
            std::string::npos) << r.output;
}

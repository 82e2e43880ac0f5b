// Mesh repair (surface/mesh_repair.h, docs/repair.md): every defect kind of tests/data is
// repaired as counted into a 2-manifold with no defect and nothing moved; a clean mesh comes
// back bit for bit (the arrays, the mesh in memory, the written file); surface anchors keep
// their point through the renumbering; `apply --repair` cuts where `apply` refused; the repair
// command writes atomically, never over its input, and says what it could not fix.
#include <gtest/gtest.h>

#include <cstring>
#include <fstream>
#include <nlohmann/json.hpp>
#include <random>
#include <regex>
#include <set>

#include "cli_run.h"
#include "core/error.h"
#include "io/mesh_io.h"
#include "io/obj_reader.h"
#include "io/repaired_anchors.h"
#include "mesh_assets.h"
#include "mesh_checks.h"
#include "scene/place_pattern.h"
#include "surface/input_mesh.h"
#include "surface/mesh_repair.h"
#include "surface/topology.h"
#include "test_support.h"

using namespace jz;
using Tri = std::array<int, 3>;

namespace {

std::string slurp(const std::filesystem::path& p) {
  std::ifstream f(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(f), std::istreambuf_iterator<char>()};
}

io::RawMesh readRaw(const std::filesystem::path& p) { return io::parseObj(slurp(p), p.string()); }

struct Repaired {
  io::RawMesh in, out;
  surface::MeshRepairReport report;
};

Repaired repairFile(const std::string& file, surface::RepairOptions options = {}) {
  Repaired r;
  r.in = readRaw(test::dataPath(file));
  r.out = r.in;
  r.report = surface::repairMesh(r.out.positions, r.out.triangles, options);
  return r;
}

double area(const std::vector<Vec3>& P, const std::vector<Tri>& T) {
  double a = 0;
  for (const Tri& t : T) a += 0.5 * glm::length(glm::cross(P[t[1]] - P[t[0]], P[t[2]] - P[t[0]]));
  return a;
}

// Bit for bit, not ==: -0.0 and 0.0 differ here.
bool sameBits(const std::vector<Vec3>& a, const std::vector<Vec3>& b) {
  return a.size() == b.size() && (a.empty() || std::memcmp(a.data(), b.data(), a.size() * sizeof(Vec3)) == 0);
}

std::multiset<std::array<double, 3>> positionsOf(const std::vector<Vec3>& P, const Tri& t) {
  std::multiset<std::array<double, 3>> s;
  for (int v : t) s.insert({P[std::size_t(v)].x, P[std::size_t(v)].y, P[std::size_t(v)].z});
  return s;
}

std::vector<int> editedFaces(const surface::MeshRepairReport& r, surface::RepairEdit::Kind k) {
  std::vector<int> f;
  for (const auto& e : r.edits)
    if (e.kind == k) f.push_back(e.face);
  std::sort(f.begin(), f.end());
  return f;
}

}  // namespace

// What each mesh was built to hold (tests/data/SOURCES.md) is what repair changes.
TEST(MeshRepair, EachDefectKindIsRepairedAsCounted) {
  {  // a face with a repeated vertex, a reversed duplicate, a zero-area face: a square is left
    const Repaired r = repairFile("defect_faces.obj");
    EXPECT_EQ(r.report.repeatedVertexFaces, 1u);
    EXPECT_EQ(r.report.duplicateFaces, 1u);
    EXPECT_EQ(r.report.zeroAreaFaces, 1u);
    EXPECT_EQ(r.report.verticesDropped, 3u);
    EXPECT_EQ(editedFaces(r.report, surface::RepairEdit::Kind::DuplicateFace), std::vector<int>{2});
    EXPECT_EQ(r.report.faceOrigin, (std::vector<int>{0, 1}));  // the square, as it was
    EXPECT_EQ(r.out.triangles, (std::vector<Tri>{r.in.triangles[0], r.in.triangles[1]}));
  }
  {  // three faces on one edge: two stay joined, the third comes off
    const Repaired r = repairFile("defect_fin.obj");
    EXPECT_EQ(r.report.edgesCut, 1u);
    EXPECT_EQ(r.report.edgesStitched, 1u);
    EXPECT_EQ(r.report.verticesSplit, 2u);
    const auto t = surface::analyzeTopology(r.out.triangles);
    EXPECT_EQ(t.components, 2u);
    EXPECT_EQ(t.boundaryLoops, 2u);
  }
  {  // two tetrahedra on one vertex: two closed tetrahedra
    const Repaired r = repairFile("defect_pinch.obj");
    EXPECT_EQ(r.report.verticesSplit, 1u);
    EXPECT_EQ(r.report.vertexCopies, 1u);
    EXPECT_EQ(r.out.positions.size(), 8u);
    const auto t = surface::analyzeTopology(r.out.triangles);
    EXPECT_EQ(t.components, 2u);
    EXPECT_EQ(t.boundaryLoops, 0u);
  }
  {  // CGAL's sliding triangles: the four collinear faces go, the four others stay as they were
    const Repaired r = repairFile("cgal_degtri_sliding.obj");
    EXPECT_EQ(r.report.zeroAreaFaces, 4u);
    EXPECT_EQ(r.report.faceOrigin, (std::vector<int>{0, 1, 6, 7}));
  }
  {  // the cow with a fin and a pinched tetrahedron: the cow stays closed and whole
    const Repaired r = repairFile("defect_cow.obj");
    EXPECT_EQ(r.report.edgesCut, 1u);
    EXPECT_EQ(r.out.triangles.size(), r.in.triangles.size());
    const auto t = surface::analyzeTopology(r.out.triangles);
    EXPECT_EQ(t.components, 3u);     // cow, tetrahedron, fin
    EXPECT_EQ(t.boundaryLoops, 1u);  // the fin's
  }
  {  // repeated faces: the cube they repeat, face for face
    const Repaired r = repairFile("repair_duplicates.obj");
    EXPECT_EQ(r.report.duplicateFaces, 9u);
    EXPECT_EQ(r.out.triangles, std::vector<Tri>(r.in.triangles.begin(), r.in.triangles.begin() + 432));
    EXPECT_TRUE(sameBits(r.out.positions, r.in.positions));
  }
  {  // caps and a needle: a closed cube of the same area, the needle's two vertices one
    const Repaired r = repairFile("repair_zero_area.obj");
    EXPECT_EQ(r.report.zeroAreaFaces, 5u);
    EXPECT_EQ(r.report.verticesWelded, 1u);
    const auto t = surface::analyzeTopology(r.out.triangles);
    EXPECT_EQ(t.components, 1u);
    EXPECT_EQ(t.boundaryLoops, 0u);
    EXPECT_NEAR(area(r.out.positions, r.out.triangles), 6 * 36.0, 1e-9);
  }
  {  // two cubes on one corner
    const Repaired r = repairFile("repair_pinch.obj");
    EXPECT_EQ(r.report.verticesSplit, 1u);
    const auto t = surface::analyzeTopology(r.out.triangles);
    EXPECT_EQ(t.components, 2u);
    EXPECT_EQ(t.boundaryLoops, 0u);
  }
  {  // two cubes sharing a side: the wall goes both ways, their union is one closed box
    const Repaired r = repairFile("repair_shared_face.obj");
    EXPECT_EQ(r.report.duplicateFaces, 144u);
    EXPECT_EQ(r.report.verticesDropped, 25u);  // the wall's inner grid points
    const auto t = surface::analyzeTopology(r.out.triangles);
    EXPECT_EQ(r.out.triangles.size(), 720u);
    EXPECT_EQ(t.components, 1u);
    EXPECT_EQ(t.boundaryLoops, 0u);
    EXPECT_NEAR(area(r.out.positions, r.out.triangles), 2 * 216.0 - 2 * 36.0, 1e-9);
  }
  {  // a fin on a cube: the cube stays closed, the fin is a strip of its own
    const Repaired r = repairFile("repair_fin.obj");
    EXPECT_EQ(r.report.edgesCut, 3u);
    const auto t = surface::analyzeTopology(r.out.triangles);
    EXPECT_EQ(t.components, 2u);
    EXPECT_EQ(t.boundaryLoops, 1u);
    std::vector<Tri> cube;
    for (std::size_t f = 0; f < r.out.triangles.size(); ++f)
      if (r.report.faceOrigin[f] < 432) cube.push_back(r.out.triangles[f]);
    EXPECT_EQ(cube.size(), 432u);
    EXPECT_EQ(surface::analyzeTopology(cube).boundaryLoops, 0u);
  }
  {  // faces wound the wrong way: exactly those are turned
    const Repaired r = repairFile("repair_flipped.obj");
    EXPECT_EQ(r.report.reorientedFaces, 5u);
    EXPECT_EQ(editedFaces(r.report, surface::RepairEdit::Kind::Reoriented), (std::vector<int>{7, 77, 177, 277, 377}));
  }
}

class RepairedMeshes : public testing::TestWithParam<std::string> {};

// Every defect mesh: a 2-manifold with no defect, every vertex at its input vertex's exact
// position, input vertices first in input order then the copies, each kept face on its input
// face's positions; a second repair has nothing to do; read with repair, no face touches a defect.
TEST_P(RepairedMeshes, AreManifoldWithNoDefectAndNothingMoved) {
  const Repaired r = repairFile(GetParam());
  const auto& P = r.out.positions;
  const auto& T = r.out.triangles;
  EXPECT_TRUE(r.report.changed());
  EXPECT_TRUE(r.report.left.empty()) << r.report.leftListing(P, T);
  EXPECT_TRUE(surface::findMeshDefects(P, T).empty());
  EXPECT_TRUE(surface::analyzeTopology(T).isManifold());
  ASSERT_EQ(r.report.vertexOrigin.size(), P.size());
  ASSERT_EQ(r.report.faceOrigin.size(), T.size());
  std::set<int> seen;
  int last = -1;
  bool copies = false;
  for (std::size_t i = 0; i < P.size(); ++i) {
    const int o = r.report.vertexOrigin[i];
    ASSERT_GE(o, 0) << "vertex " << i;
    EXPECT_EQ(std::memcmp(&P[i], &r.in.positions[std::size_t(o)], sizeof(Vec3)), 0) << "vertex " << i << " moved";
    if (seen.insert(o).second) {
      EXPECT_FALSE(copies) << "input vertex " << o << " after the copies";
      EXPECT_GT(o, last);
      last = o;
    } else {
      copies = true;
    }
  }
  for (std::size_t f = 0; f < T.size(); ++f)
    if (const int o = r.report.faceOrigin[f]; o >= 0) {
      EXPECT_EQ(positionsOf(P, T[f]), positionsOf(r.in.positions, r.in.triangles[std::size_t(o)])) << "face " << f;
    }
  std::vector<Vec3> again = P;
  std::vector<Tri> againT = T;
  EXPECT_FALSE(surface::repairMesh(again, againT).changed()) << "a repaired mesh needs no repair";
  EXPECT_FALSE(surface::needsRepair(P, T));
  io::MeshReadInfo info;
  const surface::Mesh m = io::readMesh(test::dataPath(GetParam()), &info, {.repair = true});
  EXPECT_TRUE(info.defects.empty());
  for (std::size_t f = 0; f < m.faceCount(); ++f) ASSERT_FALSE(m.touchesDefect(surface::FaceId(f))) << "face " << f;
}

INSTANTIATE_TEST_SUITE_P(Catalog, RepairedMeshes, testing::ValuesIn(test::meshAssetsIn(test::kDefective)),
                         [](const auto& info) { return test::assetTestName(info.param); });

class CleanMeshesUnderRepair : public testing::TestWithParam<std::string> {};

// A clean mesh: every step of repair leaves it alone (run without the early return), and read
// with repair it is the same mesh in memory and the same file written.
TEST_P(CleanMeshesUnderRepair, StayBitForBit) {
  const Repaired r = repairFile(GetParam(), {.skipIfClean = false});
  EXPECT_FALSE(r.report.changed()) << r.report.listing();
  EXPECT_TRUE(sameBits(r.out.positions, r.in.positions));
  EXPECT_EQ(r.out.triangles, r.in.triangles);
  EXPECT_FALSE(surface::needsRepair(r.in.positions, r.in.triangles));
  const surface::Mesh plain = io::readMesh(test::dataPath(GetParam()));
  const surface::Mesh repaired = io::readMesh(test::dataPath(GetParam()), nullptr, {.repair = true});
  ASSERT_EQ(repaired.vertexCount(), plain.vertexCount());
  ASSERT_EQ(repaired.faceCount(), plain.faceCount());
  EXPECT_TRUE(sameBits(repaired.positions(), plain.positions()));
  EXPECT_EQ(repaired.triangles(), plain.triangles());
  for (std::size_t v = 0; v < plain.vertexCount(); ++v)
    ASSERT_EQ(repaired.inputVertex(surface::VertexId(v)), plain.inputVertex(surface::VertexId(v)));
  const auto dir = test::freshTempDir("repair-clean-" + test::assetTestName(GetParam()));
  io::writeMesh(dir / "plain.obj", plain);
  io::writeMesh(dir / "repaired.obj", repaired);
  EXPECT_EQ(slurp(dir / "plain.obj"), slurp(dir / "repaired.obj"));
}

INSTANTIATE_TEST_SUITE_P(ClosedAndOpen, CleanMeshesUnderRepair,
                         testing::ValuesIn(test::meshAssetsIn(test::kClosed | test::kOpen)),
                         [](const auto& info) { return test::assetTestName(info.param); });

// Scenes' surface anchors name the file's faces: on the repaired mesh they are the same point,
// and back on the file the same anchor (for faces repair kept).
TEST(MeshRepair, SurfaceAnchorsKeepTheirPointThroughTheRenumbering) {
  for (const char* file : {"repair_duplicates.obj", "repair_flipped.obj", "repair_zero_area.obj", "repair_pinch.obj",
                           "cgal_degtri_sliding.obj"}) {
    const surface::Mesh before = io::readMesh(test::dataPath(file));
    io::MeshReadInfo info;
    const surface::Mesh after = io::readMesh(test::dataPath(file), &info, {.repair = true});
    const io::FaceRenumbering map(before, after, info.repair.faceOrigin);
    std::set<int> kept(info.repair.faceOrigin.begin(), info.repair.faceOrigin.end());
    std::mt19937 rng(5);
    std::uniform_real_distribution<double> u(0, 1);
    std::size_t moved = 0;
    for (std::size_t f = 0; f < before.faceCount(); ++f) {
      double a = u(rng), b = u(rng);
      if (a + b > 1) a = 1 - a, b = 1 - b;
      const scene::SurfaceAnchor s{surface::FaceId(f), Vec3(a, b, 1 - a - b)};
      const scene::SurfaceAnchor t = map.toRepaired(s);
      ASSERT_GE(t.face, 0);
      ASSERT_LT(std::size_t(t.face), after.faceCount());
      const double d = glm::length(after.pointAt(t.face, t.bary) - before.pointAt(s.face, s.bary));
      if (kept.count(int(f))) {
        EXPECT_LT(d, 1e-12) << file << " face " << f;
        const scene::SurfaceAnchor back = map.toFile(t);
        EXPECT_EQ(back.face, s.face) << file;
        EXPECT_LT(glm::length(back.bary - s.bary), 1e-15) << file;
      } else {
        ++moved;  // a face repair removed: the closest point of the repaired surface
        EXPECT_LT(d, 1e-9 * before.bounds().diagonal() + 1e-12) << file << " face " << f;
      }
    }
    EXPECT_EQ(moved, before.faceCount() - kept.size() + kept.count(-1)) << file;
  }
}

// A placement on a defect, refused on the mesh as read, cuts on the repaired mesh at the same
// point: a 2-manifold whose boundary loops grew by the pattern's loops.
TEST(MeshRepair, PlacementsRefusedForADefectCutAfterRepair) {
  for (const std::string& file : test::meshAssetsIn(test::kDefective)) {
    const surface::Mesh& before = test::loadAsset(file);
    if (before.faceCount() < 100) continue;  // the tiny ones hold no pattern
    io::MeshReadInfo info;
    const surface::Mesh after = io::readMesh(test::dataPath(file), &info, {.repair = true});
    const io::FaceRenumbering map(before, after, info.repair.faceOrigin);
    const std::size_t loops = surface::analyzeTopology(after).boundaryLoops;
    scene::Placement p;
    p.pattern = "eye1";
    p.scale = 0.03 * before.bounds().diagonal();
    std::size_t refused = 0, cut = 0;
    for (std::size_t f = 0; f < before.faceCount() && refused < 8; ++f) {
      if (!before.touchesDefect(surface::FaceId(f))) continue;
      const scene::SurfaceAnchor a{surface::FaceId(f), Vec3(1.0 / 3)};
      try {
        scene::placePattern(before, p, a);
        continue;
      } catch (const Error& e) {
        if (e.code() != ErrorCode::MeshDefect) continue;
        EXPECT_NE(std::string(e.what()).find("--repair"), std::string::npos) << e.what();
      }
      ++refused;
      try {
        const scene::PlaceResult r = scene::placePattern(after, p, map.toRepaired(a));
        ++cut;
        const auto t = surface::analyzeTopology(r.cut.mesh);
        EXPECT_TRUE(t.isManifold()) << file << " face " << f;
        EXPECT_EQ(t.boundaryLoops, loops + r.report.patternLoops) << file << " face " << f;
      } catch (const Error& e) {
        EXPECT_NE(e.code(), ErrorCode::MeshDefect) << file << " face " << f << ": " << e.what();
      }
    }
    EXPECT_GT(refused, 0u) << file;
    EXPECT_GE(cut * 2, refused) << file << ": most placements refused for a defect cut after repair";
  }
}

// The unrepairable: a cap whose flip would make an edge the mesh has, on a vertex of degree 4
// (CGAL's remove_degenerate_faces can neither flip nor remove it) is left and named; a mesh
// of nothing but zero-area faces is refused.
TEST(MeshRepair, WhatCannotBeRepairedIsSaidWithWhere) {
  const auto dir = test::freshTempDir("repair-left");
  std::ofstream(dir / "cap.obj") << "v 0 0 0\nv 2 0 0\nv 1 0 0\nv 1 1 0\nv 1 0 1\n"
                                    "f 1 2 3\nf 2 1 4\nf 1 3 4\nf 3 2 5\nf 4 3 5\nf 2 4 5\n";
  const test::CliResult r = test::run("-v repair " + (dir / "cap.obj").string() + " -o " + (dir / "out.obj").string());
  EXPECT_EQ(r.code, 0) << r.output;
  EXPECT_NE(r.output.find("left: 1 zero-area face"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("zero-area face: face 1 (vertices 1 2 3) at (1, 0, 0)"), std::string::npos) << r.output;
  // ... and a cut there is still refused, as for any defect.
  io::MeshReadInfo info;
  const surface::Mesh m = io::readMesh(dir / "cap.obj", &info, {.repair = true});
  EXPECT_EQ(info.defects.zeroAreaFaces.size(), 1u);
  EXPECT_TRUE(m.touchesDefect(0));

  std::ofstream(dir / "flat.obj") << "v 0 0 0\nv 1 0 0\nv 2 0 0\nv 3 0 0\nf 1 2 3\nf 2 3 4\n";
  try {
    io::readMesh(dir / "flat.obj", nullptr, {.repair = true});
    ADD_FAILURE() << "a mesh of zero-area faces only was repaired into nothing";
  } catch (const Error& e) {
    EXPECT_EQ(e.code(), ErrorCode::MeshDefect);
    EXPECT_NE(std::string(e.what()).find("flat.obj: mesh repair: no face is left"), std::string::npos) << e.what();
  }
  const test::CliResult flat = test::run("repair " + (dir / "flat.obj").string() + " -o " + (dir / "flat_out.obj").string());
  EXPECT_EQ(flat.code, 2) << flat.output;
  EXPECT_FALSE(std::filesystem::exists(dir / "flat_out.obj"));
}

// jianzhi repair: the repaired file, the report, never over its input, all or nothing.
TEST(RepairCommand, WritesTheRepairAtomicallyAndNeverOverItsInput) {
  const auto dir = test::freshTempDir("repair-cli");
  std::filesystem::copy_file(test::dataPath("defect_faces.obj"), dir / "in.obj");
  const std::string in = slurp(dir / "in.obj");
  test::CliResult r = test::run("-v repair " + (dir / "in.obj").string() + " -o " + (dir / "out.obj").string());
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_NE(r.output.find("removed 1 duplicate face"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("removed face 3 (vertices 3 2 1): a duplicate of face 1, at ("), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("left: no defect"), std::string::npos) << r.output;
  {
    // -v's list is on stdout, once, after the summary line it details and before "wrote".
    const test::CliResult so =
        test::runCli("-v repair " + (dir / "in.obj").string() + " -o " + (dir / "out.obj").string(), false);
    ASSERT_EQ(so.code, 0) << so.output;
    const std::size_t summary = so.output.find("removed 1 duplicate face");
    const std::size_t where = so.output.find("removed face 3 (vertices 3 2 1): a duplicate of face 1, at (");
    const std::size_t wrote = so.output.find("wrote ");
    ASSERT_NE(where, std::string::npos) << so.output;
    EXPECT_LT(summary, where) << so.output;
    EXPECT_LT(where, wrote) << so.output;
    EXPECT_EQ(r.output.find("removed face 3 (", r.output.find("removed face 3 (") + 1), std::string::npos)
        << "listed twice: " << r.output;
    EXPECT_EQ(so.output.find("-v lists where"), std::string::npos) << so.output;
  }
  const io::RawMesh out = readRaw(dir / "out.obj");
  EXPECT_EQ(out.triangles.size(), 2u);
  EXPECT_TRUE(surface::findMeshDefects(out.positions, out.triangles).empty());
  EXPECT_EQ(slurp(dir / "in.obj"), in);
  std::set<std::string> files;
  for (const auto& e : std::filesystem::directory_iterator(dir)) files.insert(e.path().filename().string());
  EXPECT_EQ(files, (std::set<std::string>{"in.obj", "out.obj"})) << "no temporary is left";

  // Never over the input (by another name too), never half a file.
  r = test::run("repair " + (dir / "in.obj").string() + " -o " + (dir / "in.obj").string());
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_NE(r.output.find("in.obj"), std::string::npos) << r.output;
  r = test::run("repair " + (dir / "in.obj").string() + " -o " + (dir / "." / "in.obj").string());
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_EQ(slurp(dir / "in.obj"), in);
  r = test::run("repair " + (dir / "in.obj").string() + " -o " + (dir / "no_such_folder" / "x.obj").string());
  EXPECT_EQ(r.code, 2) << r.output;
  std::ofstream(dir / "broken.obj") << "v 0 0 0\nf 1 2 3\n";
  const std::string before = slurp(dir / "out.obj");
  r = test::run("repair " + (dir / "broken.obj").string() + " -o " + (dir / "out.obj").string());
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_EQ(slurp(dir / "out.obj"), before) << "a failed repair leaves the old output";

  // JSON: the counts.
  r = test::runCli("repair " + (dir / "in.obj").string() + " -o " + (dir / "out2.ply").string() + " --json", false);
  ASSERT_EQ(r.code, 0) << r.output;
  const auto j = nlohmann::json::parse(r.output);
  EXPECT_EQ(j["repaired"]["duplicate_faces_removed"], 1);
  EXPECT_EQ(j["repaired"]["faces_with_repeated_vertex_removed"], 1);
  EXPECT_EQ(j["repaired"]["zero_area_faces_removed"], 1);
  EXPECT_EQ(j["left"]["zero_area_faces"], 0);
  EXPECT_EQ(j["faces"]["out"], 2);

  // A clean mesh: the file jianzhi writes for it without repair, byte for byte.
  r = test::run("repair " + test::dataPath("npm_bunny.obj").string() + " -o " + (dir / "bunny.obj").string());
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_NE(r.output.find("nothing to repair"), std::string::npos) << r.output;
  io::writeMesh(dir / "bunny_plain.obj", io::readMesh(test::dataPath("npm_bunny.obj")));
  EXPECT_EQ(slurp(dir / "bunny.obj"), slurp(dir / "bunny_plain.obj"));
}

// apply refuses a placement on the fin and names --repair; apply --repair cuts it: the
// cube with the pattern's loops, the fin apart.
TEST(ApplyRepair, CutsWhereApplyRefusedForADefect) {
  const auto dir = test::freshTempDir("apply-repair");
  // Face 390 of repair_fin.obj lies on the top side beside the fin (file numbering).
  const nlohmann::json scene = {
      {"mesh", test::dataPath("repair_fin.obj").string()},
      {"camera", {{"eye", {3, -8, 14}}, {"target", {3, 3, 3}}, {"up", {0, 0, 1}}, {"width", 320}, {"height", 240}}},
      {"placements", {{{"pattern", "eye1"}, {"scale", 1.5},
                       {"anchor", {{"face", 389}, {"barycentric", {1.0 / 3, 1.0 / 3, 1.0 / 3}}}}}}}};
  std::ofstream(dir / "fin.scene.json") << scene.dump(1);
  const std::string args = "apply " + (dir / "fin.scene.json").string() + " -o " + (dir / "cut.obj").string();
  test::CliResult r = test::run(args);
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_NE(r.output.find("touches a defect"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("--repair"), std::string::npos) << r.output;
  EXPECT_FALSE(std::filesystem::exists(dir / "cut.obj"));
  r = test::run(args + " --repair");
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_NE(r.output.find("repaired: cut 3 non-manifold edges"), std::string::npos) << r.output;
  std::smatch m;
  ASSERT_TRUE(std::regex_search(r.output, m, std::regex(R"((\d+) loops? cut)"))) << r.output;
  const std::size_t loops = std::stoul(m[1]);
  EXPECT_GE(loops, 1u);
  const auto t = surface::analyzeTopology(io::readMesh(dir / "cut.obj"));
  EXPECT_TRUE(t.isManifold());
  EXPECT_EQ(t.components, 2u);
  EXPECT_EQ(t.boundaryLoops, 1 + loops);  // the fin's border and the pattern's loops
}

// Random soups on a small grid (coincident points, collinear triples, repeated and reversed
// faces, fins and pinches all likely): repair never fails but for "no face is left"; what it
// returns has nothing moved and, when it says nothing is left, is a 2-manifold with no defect
// that needs no further repair.
TEST(MeshRepair, RandomSoupsComeOutManifoldOrSayWhatIsLeft) {
  std::mt19937 rng(2024);
  std::size_t clean = 0, left = 0, empty = 0;
  for (int trial = 0; trial < 2000; ++trial) {
    const int n = 4 + int(rng() % 9), m = 1 + int(rng() % 24);
    std::vector<Vec3> P;
    for (int i = 0; i < n; ++i) P.push_back(Vec3(double(rng() % 3), double(rng() % 3), double(rng() % 2)));
    std::vector<Tri> T;
    for (int f = 0; f < m; ++f) T.push_back({int(rng() % n), int(rng() % n), int(rng() % n)});
    std::vector<Vec3> outP = P;
    std::vector<Tri> outT = T;
    surface::MeshRepairReport r;
    try {
      r = surface::repairMesh(outP, outT);
    } catch (const Error& e) {
      ASSERT_EQ(e.code(), ErrorCode::MeshDefect) << "trial " << trial << ": " << e.what();
      ASSERT_NE(std::string(e.what()).find("no face is left"), std::string::npos) << e.what();
      ++empty;
      continue;
    }
    for (std::size_t i = 0; i < outP.size(); ++i) {
      ASSERT_GE(r.vertexOrigin[i], 0);
      ASSERT_EQ(outP[i], P[std::size_t(r.vertexOrigin[i])]) << "trial " << trial << ": vertex " << i << " moved";
    }
    (void)surface::buildInputMesh(outP, outT);  // the half-edge mesh takes it
    if (!r.left.empty()) {
      ++left;
      continue;
    }
    ++clean;
    EXPECT_TRUE(surface::analyzeTopology(outT).isManifold()) << "trial " << trial;
    EXPECT_TRUE(surface::findMeshDefects(outP, outT).empty()) << "trial " << trial;
  }
  EXPECT_GT(clean, 1600u) << left << " left something, " << empty << " had no face left";
  std::printf("random soups: %zu repaired clean, %zu with something left, %zu with no face left\n", clean, left, empty);
}

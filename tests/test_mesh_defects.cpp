// Lose nothing at load (surface/input_mesh.h, surface/mesh_defects.h): meshes with
// non-manifold edges, pinch vertices, duplicate, degenerate and zero-area faces keep every
// face, report their defects, and are written back with the same vertices shared by the same
// faces; regions can tell when they reach a defect; a cut away from the defects leaves them.
#include <gtest/gtest.h>

#include <algorithm>
#include <fstream>
#include <nlohmann/json.hpp>
#include <set>

#include "cli_run.h"
#include "core/error.h"
#include "io/mesh_io.h"
#include "io/obj_reader.h"
#include "scene/place_pattern.h"
#include "surface/input_mesh.h"
#include "surface/primitives.h"
#include "surface/region.h"
#include "surface/region_defects.h"
#include "surface/topology.h"
#include "test_support.h"

using namespace jz;

namespace {

std::string slurp(const std::filesystem::path& p) {
  std::ifstream f(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(f), std::istreambuf_iterator<char>()};
}

io::RawMesh readRaw(const std::filesystem::path& p) { return io::parseObj(slurp(p), p.string()); }

// A triangle as its corner indices rotated to start at the smallest (orientation kept).
std::array<int, 3> canonical(std::array<int, 3> t) {
  while (t[0] > t[1] || t[0] > t[2]) t = {t[1], t[2], t[0]};
  return t;
}

std::multiset<std::array<int, 3>> faceSet(const std::vector<std::array<int, 3>>& tris) {
  std::multiset<std::array<int, 3>> s;
  for (const auto& t : tris) s.insert(canonical(t));
  return s;
}

// The file written from what was read is the file read: same vertex list (bit for bit, same
// order) and the same faces on the same vertex numbers.
void expectSameWelding(const std::filesystem::path& in, const std::filesystem::path& out) {
  const io::RawMesh a = readRaw(in), b = readRaw(out);
  EXPECT_TRUE(a.positions == b.positions) << in << ": " << a.positions.size() << " vs " << b.positions.size();
  EXPECT_TRUE(faceSet(a.triangles) == faceSet(b.triangles)) << in;
}

}  // namespace

// Counts per file (faces kept, defects found) are checked over the whole catalog by
// test_mesh_assets (AllMeshes.ReadsAsCatalogued); here, which faces and vertices are named.
TEST(MeshDefects, TheDefectsFoundAreTheOnesBuiltIn) {
  io::MeshReadInfo fin;
  io::readMesh(test::dataPath("defect_fin.obj"), &fin);
  EXPECT_EQ(fin.defects.nonManifoldEdges[0], (std::array<int, 2>{0, 1}));
  io::MeshReadInfo faces;
  io::readMesh(test::dataPath("defect_faces.obj"), &faces);
  EXPECT_EQ(faces.defects.duplicateFaces, std::vector<int>{2});
  EXPECT_EQ(faces.defects.degenerateFaces, std::vector<int>{3});
  EXPECT_EQ(faces.defects.zeroAreaFaces, std::vector<int>{4});
}

TEST(MeshDefects, WrittenBackWithTheSameWelding) {
  const auto dir = test::freshTempDir("defects-weld");
  for (const char* file : {"defect_fin.obj", "defect_pinch.obj", "defect_faces.obj", "defect_cow.obj"}) {
    const surface::Mesh m = io::readMesh(test::dataPath(file));
    // A copy (what the engine hands the writer) keeps the input-vertex bookkeeping.
    const surface::Mesh copy = m;
    io::writeMesh(dir / file, copy);
    expectSameWelding(test::dataPath(file), dir / file);
    // The split copies exist in the half-edge mesh; the file does not see them.
    std::set<int> inputs;
    for (std::size_t v = 0; v < m.vertexCount(); ++v) inputs.insert(m.inputVertex(surface::VertexId(v)));
    EXPECT_EQ(inputs.size(), readRaw(test::dataPath(file)).positions.size()) << file;
  }
  // The pinched tetrahedra come back as 7 vertices (not 8), the fin as one edge of 3 faces.
  const auto pinch = surface::analyzeTopology(readRaw(dir / "defect_pinch.obj").triangles);
  EXPECT_EQ(pinch.vertices, 7u);
  EXPECT_EQ(pinch.components, 2u);
  EXPECT_EQ(pinch.boundaryLoops, 0u);
}

TEST(MeshDefects, RegionsCanTellWhenTheyReachADefect) {
  const surface::Mesh m = io::readMesh(test::dataPath("defect_cow.obj"));
  const auto raw = readRaw(test::dataPath("defect_cow.obj"));
  const auto& fin = raw.triangles[0];  // the fin sits on the first edge of face 0
  EXPECT_TRUE(m.isDefectVertex(fin[0]));
  EXPECT_TRUE(m.isDefectVertex(fin[1]));
  EXPECT_TRUE(m.touchesDefect(0));
  const auto p = m.facePositions(0);
  const Vec3 c = (p[0] + p[1] + p[2]) / 3.0;
  const surface::Region near = surface::growCircularRegion(m, 0, c, 0.05);
  const auto hit = surface::firstDefectVertex(m, near);
  ASSERT_TRUE(hit.has_value());
  EXPECT_TRUE(*hit == fin[0] || *hit == fin[1] || m.inputVertex(*hit) == int(raw.positions.size()) - 4);
  // The same vertex whatever order the region's faces come in: the lowest-numbered one.
  surface::Region reversed = near;
  std::reverse(reversed.faces.begin(), reversed.faces.end());
  EXPECT_EQ(surface::firstDefectVertex(m, reversed), hit);
  for (surface::FaceId f : near.faces)
    for (surface::VertexId v : m.faceVertices(f))
      if (m.isDefectVertex(v)) {
        EXPECT_LE(m.inputVertex(*hit), m.inputVertex(v));
      }
  // Far away (the face whose centre is farthest from face 0 and from the pinch) there is none.
  std::set<int> defectInputs;
  for (std::size_t v = 0; v < m.vertexCount(); ++v)
    if (m.isDefectVertex(surface::VertexId(v))) defectInputs.insert(m.inputVertex(surface::VertexId(v)));
  const int pinch = int(raw.positions.size()) - 4;
  EXPECT_TRUE(defectInputs.count(fin[0]) && defectInputs.count(fin[1]) && defectInputs.count(pinch));
  EXPECT_LE(defectInputs.size(), 7u);  // fin edge + apex, pinch vertex + its tetrahedron
  // A clean mesh has none.
  const surface::Mesh bunny = io::readMesh(test::dataPath("npm_bunny.obj"));
  for (std::size_t f = 0; f < bunny.faceCount(); ++f) ASSERT_FALSE(bunny.touchesDefect(surface::FaceId(f)));
}

TEST(MeshDefects, ACutAwayFromTheDefectsLeavesThemAsTheyWere) {
  const auto dir = test::freshTempDir("defects-cut");
  const surface::Mesh m = io::readMesh(test::dataPath("defect_cow.obj"));
  const io::RawMesh raw = readRaw(test::dataPath("defect_cow.obj"));
  // Anchors at least a fifth of the diagonal away from both defects; the first that cuts.
  const Vec3 finAt = raw.positions[std::size_t(raw.triangles[0][0])];
  const Vec3 pinchAt = raw.positions[raw.positions.size() - 4];
  const double diag = m.bounds().diagonal();
  scene::Placement p;
  p.pattern = "eye1";
  p.scale = 0.04 * diag;
  scene::PlaceResult r;
  bool cut = false;
  for (std::size_t f = 0; f < m.faceCount() && !cut; f += 97) {
    const auto q = m.facePositions(surface::FaceId(f));
    const Vec3 c = (q[0] + q[1] + q[2]) / 3.0;
    if (std::min(glm::length(c - finAt), glm::length(c - pinchAt)) < 0.2 * diag) continue;
    try {
      r = scene::placePattern(m, p, {surface::FaceId(f), Vec3(1.0 / 3)}, {});
      cut = true;
    } catch (const Error& e) {
      EXPECT_NE(e.code(), ErrorCode::MeshDefect) << "face " << f << " is far from the defects: " << e.what();
    }
  }
  ASSERT_TRUE(cut);
  io::writeMesh(dir / "cut.obj", r.cut.mesh);
  const io::RawMesh out = readRaw(dir / "cut.obj");
  // Every input vertex but the ones the pattern removed is written at its input position, in
  // input order, and the defects are there as they were.
  io::MeshReadInfo info;
  io::readMesh(dir / "cut.obj", &info);
  EXPECT_EQ(info.defects.nonManifoldEdges.size(), 1u);
  EXPECT_EQ(info.defects.nonManifoldVertices.size(), 1u);
  const auto before = surface::analyzeTopology(raw.triangles);
  const auto after = surface::analyzeTopology(out.triangles);
  EXPECT_EQ(after.components, before.components);
  EXPECT_GT(after.boundaryLoops, before.boundaryLoops);
  // The fin face and the tetrahedron are in the output, on the same positions.
  auto hasFace = [&](const std::array<int, 3>& t) {
    for (const auto& o : out.triangles) {
      for (int rot = 0; rot < 3; ++rot) {
        bool same = true;
        for (int k = 0; k < 3; ++k)
          same &= out.positions[std::size_t(o[(k + rot) % 3])] == raw.positions[std::size_t(t[k])];
        if (same) return true;
      }
    }
    return false;
  };
  for (std::size_t f = raw.triangles.size() - 5; f < raw.triangles.size(); ++f)
    EXPECT_TRUE(hasFace(raw.triangles[f])) << "defect face " << f;
}

TEST(MeshDefects, InfoPrintsTheTopologyReport) {
  const test::CliResult r = test::runCli("info " + test::dataPath("defect_cow.obj").string() + " --json", false);
  ASSERT_EQ(r.code, 0) << r.output;
  const auto j = nlohmann::json::parse(r.output);
  EXPECT_EQ(j["faces"], 5809);
  EXPECT_EQ(j["vertices"], 2908);
  EXPECT_EQ(j["non_manifold_edges"], 1);
  EXPECT_EQ(j["non_manifold_vertices"], 1);
  EXPECT_EQ(j["components"], 2);  // the fin hangs on the cow; the tetrahedron only touches it
  const test::CliResult v = test::runCli("info -v " + test::dataPath("defect_fin.obj").string());
  EXPECT_EQ(v.code, 0) << v.output;
  EXPECT_NE(v.output.find("non-manifold edge: vertices 1 2"), std::string::npos) << v.output;
  EXPECT_NE(v.output.find("1 non-manifold edge"), std::string::npos) << v.output;
}

TEST(MeshDefects, APlacementOnADefectIsRefusedAsAUserError) {
  // An anchor on a zero-area face (it tripped an assertion once) and one beside the fin.
  io::MeshReadInfo info;
  const surface::Mesh deg = io::readMesh(test::dataPath("cgal_degtri_sliding.obj"), &info);
  ASSERT_FALSE(info.defects.zeroAreaFaces.empty());
  const surface::Mesh cow = io::readMesh(test::dataPath("defect_cow.obj"));
  struct Case { const surface::Mesh* mesh; surface::FaceId face; double scale; };
  std::vector<Case> cases{{&cow, 0, 0.03}};
  for (int f : info.defects.zeroAreaFaces) cases.push_back({&deg, f, 0.2});
  for (const Case& c : cases) {
    scene::Placement p;
    p.pattern = "eye1";
    p.scale = c.scale * c.mesh->bounds().diagonal();
    try {
      scene::placePattern(*c.mesh, p, {c.face, Vec3(1.0 / 3)}, {});
      ADD_FAILURE() << "a cut on a defect was made (face " << c.face << ")";
    } catch (const Error& e) {
      EXPECT_EQ(e.code(), ErrorCode::MeshDefect) << e.what();
      EXPECT_TRUE(e.isUserError());
      EXPECT_NE(std::string(e.what()).find("defect of the input mesh at vertex"), std::string::npos) << e.what();
    }
  }
}

// A closed mesh exported inside out (faces clockwise seen from outside) is counted per closed
// component; open and consistently outward meshes are not. `info` prints the count.
TEST(MeshDefects, InfoCountsClosedComponentsWoundInsideOut) {
  const surface::Mesh sphere = surface::makeIcosphere(2);
  std::vector<Vec3> pos;
  std::vector<std::array<int, 3>> tris;
  surface::weldedGeometry(sphere, pos, tris);
  EXPECT_EQ(surface::inwardClosedComponents(pos, tris), 0u);
  std::vector<std::array<int, 3>> flipped = tris;
  for (auto& t : flipped) std::swap(t[1], t[2]);
  EXPECT_EQ(surface::inwardClosedComponents(pos, flipped), 1u);
  // Two spheres, one far off and flipped: one of two. Moving the mesh changes nothing.
  std::vector<Vec3> two = pos;
  for (const Vec3& p : pos) two.push_back(p + Vec3(100, -50, 7));
  std::vector<std::array<int, 3>> both = tris;
  for (auto t : flipped) both.push_back({t[0] + int(pos.size()), t[1] + int(pos.size()), t[2] + int(pos.size())});
  EXPECT_EQ(surface::inwardClosedComponents(two, both), 1u);
  // An open cap of the flipped sphere is not closed: not counted.
  std::vector<std::array<int, 3>> cap(flipped.begin(), flipped.end() - 20);
  EXPECT_EQ(surface::inwardClosedComponents(pos, cap), 0u);

  const auto dir = test::freshTempDir("inward");
  {
    std::ofstream out(dir / "inside_out.obj");
    for (const Vec3& p : pos) out << "v " << p.x << " " << p.y << " " << p.z << "\n";
    for (const auto& t : flipped) out << "f " << t[0] + 1 << " " << t[1] + 1 << " " << t[2] + 1 << "\n";
  }
  const test::CliResult r = test::runCli("info " + (dir / "inside_out.obj").string() + " --json", false);
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_EQ(nlohmann::json::parse(r.output)["inward_components"], 1);
  const test::CliResult text = test::runCli("info " + (dir / "inside_out.obj").string(), false);
  EXPECT_NE(text.output.find("inside-out components 1 (closed"), std::string::npos) << text.output;
  // Every command that loads it warns (stderr), naming the file.
  const test::CliResult warned = test::runCli("info " + (dir / "inside_out.obj").string(), true);
  EXPECT_NE(warned.output.find("inside_out.obj: 1 closed component is wound inside out"), std::string::npos)
      << warned.output;
  const test::CliResult quiet = test::runCli("info " + test::dataPath("cgal_pig.obj").string(), true);
  EXPECT_EQ(quiet.output.find("inside out"), std::string::npos) << quiet.output;
  const test::CliResult ok = test::runCli("info " + test::dataPath("defect_cow.obj").string() + " --json", false);
  EXPECT_EQ(nlohmann::json::parse(ok.output)["inward_components"], 0);
}

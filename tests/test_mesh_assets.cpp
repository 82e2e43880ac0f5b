// Property tests over the committed meshes, by group (tests/support/mesh_assets.h): every mesh
// reads as catalogued and comes back unchanged from a zero-placement write; on the clean
// meshes (closed and open) a cut adds one boundary loop per pattern loop and removes exactly
// the hole's area; a cut on one component leaves the others as they were; a placement on a
// defect is refused. Each mesh is read once per program.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <regex>
#include <set>

#include "core/error.h"
#include "io/mesh_io.h"
#include "io/obj_reader.h"
#include "mesh_assets.h"
#include "mesh_checks.h"
#include "scene/place_pattern.h"
#include "surface/topology.h"
#include "test_support.h"

using namespace jz;

namespace {

std::string slurp(const std::filesystem::path& p) {
  std::ifstream f(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(f), std::istreambuf_iterator<char>()};
}

// A triangle as its corners rotated to start at the smallest index (orientation kept).
std::array<int, 3> canonical(std::array<int, 3> t) {
  while (t[0] > t[1] || t[0] > t[2]) t = {t[1], t[2], t[0]};
  return t;
}

// Face-connected (across edges) component of every face of m.
std::vector<int> faceComponents(const surface::Mesh& m) {
  std::vector<int> comp(m.faceCount(), -1);
  int next = 0;
  for (std::size_t s = 0; s < m.faceCount(); ++s) {
    if (comp[s] >= 0) continue;
    std::vector<surface::FaceId> stack{surface::FaceId(s)};
    comp[s] = next;
    while (!stack.empty()) {
      const surface::FaceId f = stack.back();
      stack.pop_back();
      for (surface::FaceId n : m.faceNeighbors(f))
        if (n != surface::kInvalid && comp[std::size_t(n)] < 0) comp[std::size_t(n)] = next, stack.push_back(n);
    }
    ++next;
  }
  return comp;
}

// Twelve anchors spread over the mesh (faces at a fixed stride), each a face centre.
std::vector<surface::FaceId> spreadFaces(const surface::Mesh& m, std::size_t count = 12) {
  std::vector<surface::FaceId> faces;
  const std::size_t stride = std::max<std::size_t>(1, m.faceCount() / count);
  for (std::size_t f = stride / 2; f < m.faceCount() && faces.size() < count; f += stride)
    faces.push_back(surface::FaceId(f));
  return faces;
}

scene::Placement eyeAt(const surface::Mesh& m, double share) {
  scene::Placement p;
  p.pattern = "eye1";
  p.scale = share * m.bounds().diagonal();
  return p;
}

std::vector<std::string> allFiles() {
  std::vector<std::string> files;
  for (const auto& a : test::meshAssets()) files.push_back(a.file);
  return files;
}

std::string paramName(const testing::TestParamInfo<std::string>& info) { return test::assetTestName(info.param); }

}  // namespace

// The catalog is the table of tests/data/SOURCES.md, and lists every mesh in tests/data.
TEST(MeshAssets, CatalogAgreesWithSourcesMdAndTheFolder) {
  const std::string md = slurp(test::dataPath("SOURCES.md"));
  // | file | from | license | vertices | faces | boundary loops | non-manifold edges | components | closed | why |
  const std::regex row(R"(\|\s*([\w.-]+\.obj)\s*\|[^|]*\|[^|]*\|\s*(\d+)\s*\|\s*(\d+)\s*\|\s*(\d+)\s*\|\s*(\d+)\s*\|\s*(\d+)\s*\|\s*(yes|no)\s*\|)");
  std::size_t rows = 0;
  for (auto it = std::sregex_iterator(md.begin(), md.end(), row); it != std::sregex_iterator(); ++it, ++rows) {
    const auto& m = *it;
    const test::MeshAsset& a = test::meshAsset(m[1]);
    EXPECT_EQ(a.vertices, std::stoul(m[2])) << a.file;
    EXPECT_EQ(a.faces, std::stoul(m[3])) << a.file;
    EXPECT_EQ(a.boundaryLoops, std::stoul(m[4])) << a.file;
    EXPECT_EQ(a.nonManifoldEdges, std::stoul(m[5])) << a.file;
    EXPECT_EQ(a.components, std::stoul(m[6])) << a.file;
    EXPECT_EQ(a.in(test::kClosed), m[7] == "yes") << a.file;
  }
  EXPECT_EQ(rows, 7u);
  std::set<std::string> onDisk, listed;
  for (const auto& e : std::filesystem::directory_iterator(test::dataPath("")))
    if (e.path().extension() == ".obj") onDisk.insert(e.path().filename().string());
  for (const auto& a : test::meshAssets()) {
    listed.insert(a.file);
    EXPECT_NE(md.find("| " + a.file + " |"), std::string::npos) << a.file << " is not in tests/data/SOURCES.md";
  }
  EXPECT_EQ(onDisk, listed);
  // Groups are exclusive where they must be: clean closed and open meshes have no defect.
  for (const auto& a : test::meshAssets()) {
    EXPECT_FALSE(a.in(test::kClosed) && a.in(test::kOpen)) << a.file;
    EXPECT_EQ(a.in(test::kMultiComponent), a.components > 1) << a.file;
    EXPECT_EQ(a.in(test::kDefective), a.nonManifoldEdges + a.nonManifoldVertices + a.degenerateFaces +
                                          a.duplicateFaces + a.zeroAreaFaces > 0)
        << a.file;
  }
}

class AllMeshes : public testing::TestWithParam<std::string> {};

// What the reader built is what the catalog says the file holds: every face, the defects
// found, and the topology measured independently from the face list.
TEST_P(AllMeshes, ReadsAsCatalogued) {
  const test::MeshAsset& a = test::meshAsset(GetParam());
  io::MeshReadInfo info;
  const surface::Mesh& m = test::loadAsset(a.file, &info);
  EXPECT_EQ(m.faceCount(), a.faces);
  EXPECT_EQ(info.inputFaces, a.faces);
  EXPECT_EQ(info.inputVertices, a.vertices);
  EXPECT_EQ(info.defects.nonManifoldEdges.size(), a.nonManifoldEdges);
  EXPECT_EQ(info.defects.nonManifoldVertices.size(), a.nonManifoldVertices);
  EXPECT_EQ(info.defects.degenerateFaces.size(), a.degenerateFaces);
  EXPECT_EQ(info.defects.duplicateFaces.size(), a.duplicateFaces);
  EXPECT_EQ(info.defects.zeroAreaFaces.size(), a.zeroAreaFaces);
  const auto raw = io::parseObj(slurp(test::dataPath(a.file)), a.file);
  const auto t = surface::analyzeTopology(raw.triangles);
  EXPECT_EQ(t.faces, a.faces);
  EXPECT_EQ(t.components, a.components);
  EXPECT_EQ(t.degenerateFaces, a.degenerateFaces);
  EXPECT_EQ(t.nonManifoldEdges > 0, a.nonManifoldEdges > 0);
  if (a.nonManifoldEdges == 0) {  // the face-list analysis counts a fin's edge ends as pinches too
    EXPECT_EQ(t.boundaryLoops, a.boundaryLoops);
    EXPECT_EQ(t.nonManifoldVertices, a.nonManifoldVertices);
  }
  if (!a.in(test::kDefective)) {
    EXPECT_TRUE(t.isManifold());
    // The half-edge mesh of a clean file is the file: same loops and components.
    const auto h = surface::analyzeTopology(m);
    EXPECT_EQ(h.boundaryLoops, a.boundaryLoops);
    EXPECT_EQ(h.components, a.components);
    EXPECT_EQ(m.vertexCount(), a.vertices);
  }
}

// A zero-placement write gives the file back: same vertices bit for bit in the same order,
// the same faces on the same vertex numbers (split copies of defect vertices welded back).
TEST_P(AllMeshes, WrittenBackUnchanged) {
  const test::MeshAsset& a = test::meshAsset(GetParam());
  const auto dir = test::freshTempDir("assets-" + test::assetTestName(a.file));
  io::writeMesh(dir / a.file, test::loadAsset(a.file));
  const auto in = io::parseObj(slurp(test::dataPath(a.file)), a.file);
  const auto out = io::parseObj(slurp(dir / a.file), a.file);
  EXPECT_TRUE(in.positions == out.positions) << in.positions.size() << " vs " << out.positions.size();
  std::multiset<std::array<int, 3>> fi, fo;
  for (const auto& t : in.triangles) fi.insert(canonical(t));
  for (const auto& t : out.triangles) fo.insert(canonical(t));
  EXPECT_TRUE(fi == fo);
}

INSTANTIATE_TEST_SUITE_P(Catalog, AllMeshes, testing::ValuesIn(allFiles()), paramName);

class CleanMeshes : public testing::TestWithParam<std::string> {};

// On a clean mesh, closed or open, a cut is a clean hole: the result is manifold, has the
// same components, one more boundary loop per loop of the pattern, and lost exactly the
// area the report says it cut. Most spread anchors cut (a refusal is a user error, never a
// defect): a cutter that refuses everything fails here.
TEST_P(CleanMeshes, ACutAddsOneBoundaryLoopPerPatternLoopAndRemovesTheHolesArea) {
  const surface::Mesh& m = test::loadAsset(GetParam());
  const auto before = surface::analyzeTopology(m);
  const double area = test::totalArea(m);
  const auto anchors = spreadFaces(m);
  std::size_t cuts = 0;
  for (surface::FaceId f : anchors) {
    scene::PlaceResult r;
    try {
      r = scene::placePattern(m, eyeAt(m, 0.03), {f, Vec3(1.0 / 3)}, {});
    } catch (const Error& e) {
      EXPECT_TRUE(e.isUserError()) << "face " << f << ": " << e.what();
      EXPECT_NE(e.code(), ErrorCode::MeshDefect) << "face " << f << ": " << e.what();
      continue;
    }
    ++cuts;
    const auto after = surface::analyzeTopology(r.cut.mesh);
    EXPECT_TRUE(after.isManifold()) << "face " << f;
    EXPECT_EQ(after.components, before.components) << "face " << f;
    EXPECT_GE(r.report.patternLoops, 1u);
    EXPECT_EQ(after.boundaryLoops, before.boundaryLoops + r.report.patternLoops) << "face " << f;
    EXPECT_NEAR(area - test::totalArea(r.cut.mesh), r.report.holeArea, 1e-6 * area) << "face " << f;
    EXPECT_GT(r.report.holeArea, 0.0) << "face " << f;
  }
  // Open meshes refuse more: a region reaching one of the elephant's 106 holes is no disk.
  const bool closed = test::meshAsset(GetParam()).in(test::kClosed);
  EXPECT_GE(cuts, closed ? anchors.size() * 3 / 4 : anchors.size() / 3) << "of " << anchors.size() << " spread anchors";
}

INSTANTIATE_TEST_SUITE_P(ClosedAndOpen, CleanMeshes,
                         testing::ValuesIn(test::meshAssetsIn(test::kClosed | test::kOpen)), paramName);

class MultiComponentMeshes : public testing::TestWithParam<std::string> {};

// A cut on one component leaves every face of the other components where it was.
TEST_P(MultiComponentMeshes, ACutLeavesTheOtherComponentsAsTheyWere) {
  const surface::Mesh& m = test::loadAsset(GetParam());
  const std::vector<int> comp = faceComponents(m);
  std::size_t cuts = 0;
  for (surface::FaceId f : spreadFaces(m)) {
    scene::PlaceResult r;
    try {
      r = scene::placePattern(m, eyeAt(m, 0.03), {f, Vec3(1.0 / 3)}, {});
    } catch (const Error& e) {
      EXPECT_TRUE(e.isUserError()) << "face " << f << ": " << e.what();
      continue;
    }
    ++cuts;
    const auto keys = test::faceKeys(r.cut.mesh);
    std::size_t others = 0;
    for (std::size_t g = 0; g < m.faceCount(); ++g) {
      if (comp[g] == comp[std::size_t(f)]) continue;
      ++others;
      EXPECT_TRUE(std::binary_search(keys.begin(), keys.end(), test::faceKey(m, surface::FaceId(g))))
          << "face " << g << " of another component than the anchor's face " << f << " changed";
    }
    EXPECT_GT(others, 0u);
  }
  // The small defect meshes refuse every anchor (each face touches a defect); the others cut.
  if (m.faceCount() > 100) {
    EXPECT_GT(cuts, 0u);
  }
}

INSTANTIATE_TEST_SUITE_P(Catalog, MultiComponentMeshes,
                         testing::ValuesIn(test::meshAssetsIn(test::kMultiComponent)), paramName);

class DefectiveMeshes : public testing::TestWithParam<std::string> {};

// An anchor on a face that touches a defect is refused as the user's to fix, naming the
// defect; the mesh read has such faces (else the group is wrong).
TEST_P(DefectiveMeshes, APlacementOnADefectIsRefused) {
  const surface::Mesh& m = test::loadAsset(GetParam());
  std::size_t tried = 0;
  for (std::size_t f = 0; f < m.faceCount() && tried < 20; ++f) {
    if (!m.touchesDefect(surface::FaceId(f))) continue;
    ++tried;
    try {
      scene::placePattern(m, eyeAt(m, 0.03), {surface::FaceId(f), Vec3(1.0 / 3)}, {});
      ADD_FAILURE() << "face " << f << " touches a defect and was cut";
    } catch (const Error& e) {
      EXPECT_EQ(e.code(), ErrorCode::MeshDefect) << "face " << f << ": " << e.what();
      EXPECT_TRUE(e.isUserError());
    }
  }
  EXPECT_GT(tried, 0u);
}

INSTANTIATE_TEST_SUITE_P(Catalog, DefectiveMeshes, testing::ValuesIn(test::meshAssetsIn(test::kDefective)),
                         paramName);

// Patterns smaller than the model's coordinates can represent: refused with a
// message naming the placement, the scale and the smallest scale that works, never cut into
// degenerate faces; patterns just above that size cut cleanly. Integer parameters in scene
// files refuse fractions.
#include <gtest/gtest.h>

#include <fstream>
#include <nlohmann/json.hpp>

#include "cli_run.h"
#include "core/error.h"
#include "io/mesh_io.h"
#include "io/scene_json.h"
#include "scene/engine.h"
#include "scene/validate.h"
#include "surface/mesh_defects.h"
#include "test_support.h"

using namespace jz;

namespace {

surface::MeshDefects defectsOf(const surface::Mesh& m) {
  std::vector<Vec3> positions;
  for (std::size_t v = 0; v < m.vertexCount(); ++v) positions.push_back(m.position(surface::VertexId(v)));
  std::vector<std::array<int, 3>> triangles;
  for (std::size_t f = 0; f < m.faceCount(); ++f) {
    if (m.isDeleted(surface::FaceId(f))) continue;
    const auto t = m.faceVertices(surface::FaceId(f));
    triangles.push_back({int(t[0]), int(t[1]), int(t[2])});
  }
  return surface::findMeshDefects(positions, triangles);
}

std::size_t badFaces(const surface::MeshDefects& d) {
  return d.degenerateFaces.size() + d.zeroAreaFaces.size() + d.duplicateFaces.size();
}

// The anchor faces of a mesh: spread over its face list.
std::vector<scene::SurfaceAnchor> anchorsOn(const surface::Mesh& m, int n) {
  std::vector<scene::SurfaceAnchor> a;
  for (int i = 0; i < n; ++i) a.push_back({surface::FaceId(std::size_t(i) * m.faceCount() / std::size_t(n)), Vec3(0.3, 0.3, 0.4)});
  return a;
}

}  // namespace

// On each test mesh, eye1 and circular at 1e-9, 1e-7 and 1e-5 of the diagonal: every cut
// adds no degenerate, zero-area or duplicate face; 1e-9 is always refused, by the size check
// and with a message saying so.
TEST(TinyPatterns, AreRefusedOrCutWithoutDegenerateFaces) {
  int refusedTiny = 0, cutSmall = 0;
  for (const char* file : {"npm_bunny.obj", "cgal_cow.obj", "cgal_head.obj", "cgal_pig.obj"}) {
    SCOPED_TRACE(file);
    const surface::Mesh base = io::readMesh(test::dataPath(file));
    const std::size_t before = badFaces(defectsOf(base));
    const double diag = base.bounds().diagonal();
    for (const char* pattern : {"eye1", "circular"})
      for (double rel : {1e-9, 1e-7, 1e-5})
        for (const scene::SurfaceAnchor& a : anchorsOn(base, 3)) {
          SCOPED_TRACE(std::string(pattern) + " at " + std::to_string(rel) + " x diagonal, face " + std::to_string(a.face));
          scene::Placement p;
          p.pattern = pattern;
          p.scale = rel * diag;
          scene::Scene s;
          s.placements = {p};
          scene::Engine engine(base);
          try {
            engine.update(s, {a});
          } catch (const Error& e) {
            ASSERT_TRUE(e.isUserError()) << e.what();
            const std::string m = e.what();
            EXPECT_EQ(m.rfind("placement 0 (" + std::string(pattern) + "): ", 0), 0u) << m;
            if (rel == 1e-9) {
              EXPECT_NE(m.find("is too small for this model"), std::string::npos) << m;
              EXPECT_NE(m.find("use a scale of at least"), std::string::npos) << m;
              ++refusedTiny;
            }
            continue;
          }
          ASSERT_NE(rel, 1e-9) << "a pattern at 1e-9 of the diagonal was cut";
          EXPECT_EQ(badFaces(defectsOf(engine.exportMesh())), before) << defectsOf(engine.exportMesh()).summary();
          ++cutSmall;
        }
  }
  EXPECT_EQ(refusedTiny, 4 * 2 * 3);
  // The size check leaves patterns the model can hold alone: most small ones are cut.
  EXPECT_GE(cutSmall, 4 * 2 * 3);
}

// The scale the message suggests passes the size check; a tenth of it does not.
TEST(TinyPatterns, TheSuggestedScalePassesTheCheck) {
  scene::Placement p;
  p.pattern = "eye1";
  p.scale = 1e-12;
  const pattern::PatternInput in = scene::patternInputFor(scene::validate(p));
  const double bound = 10.0;
  try {
    scene::checkRepresentable(scene::validate(p), in, bound);
    FAIL() << "scale 1e-12 on coordinates up to 10 must be refused";
  } catch (const Error& e) {
    const std::string m = e.what();
    const std::string key = "use a scale of at least ";
    ASSERT_NE(m.find(key), std::string::npos) << m;
    const double suggested = std::stod(m.substr(m.find(key) + key.size()));
    p.scale = suggested * 1.0001;
    EXPECT_NO_THROW(scene::checkRepresentable(scene::validate(p), scene::patternInputFor(scene::validate(p)), bound));
    p.scale = suggested * 0.1;
    EXPECT_THROW(scene::checkRepresentable(scene::validate(p), scene::patternInputFor(scene::validate(p)), bound), Error);
  }
  // A length parameter below the limit is named even when the sampling tolerance is fine.
  p.scale = 1;
  p.params = {{"l_w", 0.002}};
  pattern::PatternInput fine = scene::patternInputFor(scene::validate(p));
  fine.tolerance = 1;  // above the limit: only l_w is too small
  try {
    scene::checkRepresentable(scene::validate(p), fine, 1e9);
    FAIL() << "l_w = 0.002 on coordinates up to 1e9 must be refused";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("parameter 'l_w'"), std::string::npos) << e.what();
  }
}

// Integer parameters (counts) refuse fractions in scene files (the JSON reader checks them):
// n = 7.5 must not silently cut 8.
TEST(TinyPatterns, IntegerParametersRefuseFractions) {
  const auto dir = test::freshTempDir("intparam");
  const nlohmann::json j = {{"mesh", test::dataPath("npm_bunny.obj").string()},
                            {"camera", {{"eye", {0, 0, 30}}, {"target", {0, 0, 0}}, {"width", 64}, {"height", 64}}},
                            {"placements", {{{"pattern", "circular"}, {"params", {{"n", 7.5}}}, {"anchor", {{"face", 1}}}}}}};
  std::ofstream(dir / "s.json") << j.dump();
  try {
    io::readScene(dir / "s.json");
    FAIL() << "n = 7.5 was accepted";
  } catch (const Error& e) {
    EXPECT_EQ(e.code(), ErrorCode::InvalidArgument);
    EXPECT_NE(std::string(e.what()).find("placements[0].params.n"), std::string::npos) << e.what();
  }
  nlohmann::json whole = j;
  whole["placements"][0]["params"]["n"] = 7;
  std::ofstream(dir / "w.json") << whole.dump();
  EXPECT_EQ(io::readScene(dir / "w.json").placements[0].params.at("n"), 7.0);
}

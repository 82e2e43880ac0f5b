// --repair where meshes are drawn (docs/repair.md): the viewer cuts a placement on a defect
// that it otherwise keeps as a failed preview and saves the scene's anchors in the mesh file's
// face numbers; render and animate draw the cut that apply makes. Vulkan on lavapipe, the viewer
// under xvfb-run.
#include <gtest/gtest.h>

#include <fstream>
#include <nlohmann/json.hpp>

#include "cli_run.h"
#include "io/mesh_io.h"
#include "io/png.h"
#include "io/scene_json.h"
#include "surface/topology.h"
#include "test_support.h"

using namespace jz;

namespace {

// A placement beside the fin of repair_fin.obj (face 390 of the file, on the top side): the
// region reaches the fin, so it is refused unless the mesh is repaired.
std::filesystem::path finScene(const std::filesystem::path& dir, bool animated = false) {
  nlohmann::json s = {
      {"mesh", test::dataPath("repair_fin.obj").string()},
      {"camera", {{"eye", {3, -8, 14}}, {"target", {3, 3, 3}}, {"up", {0, 0, 1}}, {"width", 320}, {"height", 240}}},
      {"placements", {{{"pattern", "eye1"}, {"scale", 1.5},
                       {"anchor", {{"face", 389}, {"barycentric", {0.2, 0.3, 0.5}}}}}}}};
  if (animated)
    s["animation"] = nlohmann::json::parse(
        R"({"duration": 1, "tracks": [{"target": "placements[0].scale",
            "keys": [{"t": 0, "value": 1.5}, {"t": 1, "value": 1.6}]}]})");
  const auto path = dir / (animated ? "fin_anim.scene.json" : "fin.scene.json");
  std::ofstream(path) << s.dump(1);
  return path;
}

test::CliResult view(const std::string& args) {
  return test::runShell(std::string("JZ_VULKAN_VALIDATION=1 xvfb-run -a ") + JZ_BINARY + " " + args + " 2>&1");
}

std::string slurpFile(const std::filesystem::path& p) {
  std::ifstream f(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(f), std::istreambuf_iterator<char>()};
}

std::size_t differingPixels(const std::filesystem::path& a, const std::filesystem::path& b) {
  int w = 0, h = 0, w2 = 0, h2 = 0;
  const auto pa = io::readPng(a, &w, &h), pb = io::readPng(b, &w2, &h2);
  if (w != w2 || h != h2) return std::size_t(-1);
  std::size_t n = 0;
  for (std::size_t i = 0; i < pa.size(); i += 4)
    n += std::abs(int(pa[i]) - int(pb[i])) + std::abs(int(pa[i + 1]) - int(pb[i + 1])) +
             std::abs(int(pa[i + 2]) - int(pb[i + 2])) > 30;
  return n;
}

}  // namespace

TEST(ViewerRepair, CutsOnARepairedMeshAndSavesTheFilesFaceNumbers) {
  const auto dir = test::freshTempDir("viewer-repair");
  const auto scene = finScene(dir);
  std::ofstream(dir / "events.json") << R"({"events": [{"type": "wait", "frames": 3}]})";
  const std::string common = "view " + scene.string() + " --replay " + (dir / "events.json").string() + " --exit";
  // As read: the placement touches the fin and is not cut.
  test::CliResult r = view(common + " --export " + (dir / "plain.obj").string());
  ASSERT_EQ(r.code, 0) << r.output;
  const auto asRead = surface::analyzeTopology(io::readMesh(test::dataPath("repair_fin.obj")));
  EXPECT_EQ(surface::analyzeTopology(io::readMesh(dir / "plain.obj")).boundaryLoops, asRead.boundaryLoops);
  // Repaired: cut, the cube keeps the pattern's three loops and the fin its border.
  r = view(common + " --repair --export " + (dir / "cut.obj").string() + " --save " + (dir / "saved.scene.json").string());
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_NE(r.output.find("repaired: cut 3 non-manifold edges"), std::string::npos) << r.output;
  const auto cut = surface::analyzeTopology(io::readMesh(dir / "cut.obj"));
  EXPECT_TRUE(cut.isManifold());
  EXPECT_EQ(cut.components, 2u);
  EXPECT_EQ(cut.boundaryLoops, 1u + 3u);  // eye1: a pupil and two crescents
  // The saved anchor names the file's face, as the scene did.
  const scene::Scene saved = io::readScene(dir / "saved.scene.json");
  ASSERT_EQ(saved.placements.size(), 1u);
  ASSERT_TRUE(saved.placements[0].anchor.surface.has_value());
  EXPECT_EQ(saved.placements[0].anchor.surface->face, 389);
  const Vec3 before = io::readScene(scene).placements[0].anchor.surface->bary;
  EXPECT_LT(glm::length(saved.placements[0].anchor.surface->bary - before), 1e-12);
}

TEST(RenderRepair, DrawsTheCutApplyMakesAndLeavesACleanMeshAsItIs) {
  const auto dir = test::freshTempDir("render-repair");
  const auto scene = finScene(dir);
  test::CliResult r = test::run("render " + scene.string() + " -o " + (dir / "refused.png").string());
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_NE(r.output.find("--repair"), std::string::npos) << r.output;
  r = test::run("render " + scene.string() + " --repair -o " + (dir / "cut.png").string());
  ASSERT_EQ(r.code, 0) << r.output;
  // The same scene without its placement: the mesh as the scene camera sees it.
  nlohmann::json s = nlohmann::json::parse(std::ifstream(scene));
  s["placements"] = nlohmann::json::array();
  std::ofstream(dir / "empty.scene.json") << s.dump(1);
  r = test::run("render " + (dir / "empty.scene.json").string() + " -o " + (dir / "uncut.png").string());
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_GT(differingPixels(dir / "cut.png", dir / "uncut.png"), 50u) << "the cut shows";
  // A clean mesh renders the same with and without --repair.
  const std::string bunny = test::dataPath("npm_bunny.obj").string();
  ASSERT_EQ(test::run("render " + bunny + " -o " + (dir / "a.png").string()).code, 0);
  ASSERT_EQ(test::run("render " + bunny + " --repair -o " + (dir / "b.png").string()).code, 0);
  EXPECT_EQ(differingPixels(dir / "a.png", dir / "b.png"), 0u);
}

TEST(AnimateRepair, FramesOfAPlacementOnADefect) {
  const auto dir = test::freshTempDir("animate-repair");
  const auto scene = finScene(dir, true);
  test::CliResult r = test::run("animate " + scene.string() + " -o " + (dir / "refused").string() + " --fps 2");
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_NE(r.output.find("--repair"), std::string::npos) << r.output;
  r = test::run("animate " + scene.string() + " -o " + (dir / "frames").string() + " --fps 2 --repair");
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_TRUE(std::filesystem::exists(dir / "frames" / "frame_00003.png")) << r.output;
}

// A mesh opened on its own with --repair: a click places a pattern on the repaired mesh, and
// the saved scene names the file's faces, so apply --repair of it makes the same cut. (Repair
// drops 144 faces of repair_shared_face.obj before the second cube's: its faces have other
// numbers in the repaired mesh.)
TEST(ViewerRepair, ASceneSavedFromARepairedMeshCutsTheSameWithApply) {
  const auto dir = test::freshTempDir("viewer-repair-mesh");
  std::ofstream(dir / "events.json")
      << R"({"events": [{"type": "wait", "frames": 2}, {"type": "click", "x": 820, "y": 350}, {"type": "wait", "frames": 2}]})";
  const test::CliResult r =
      view("view " + test::dataPath("repair_shared_face.obj").string() + " --repair --replay " +
           (dir / "events.json").string() + " --save " + (dir / "s.scene.json").string() + " --export " +
           (dir / "viewer.obj").string() + " --exit");
  ASSERT_EQ(r.code, 0) << r.output;
  const scene::Scene s = io::readScene(dir / "s.scene.json");
  ASSERT_EQ(s.placements.size(), 1u) << r.output;
  ASSERT_TRUE(s.placements[0].anchor.surface.has_value());
  EXPECT_GE(s.placements[0].anchor.surface->face, 432 + 72) << "a face of the second cube, in the file's numbers";
  const test::CliResult a = test::run("apply " + (dir / "s.scene.json").string() + " --repair -o " + (dir / "apply.obj").string());
  ASSERT_EQ(a.code, 0) << a.output;
  const auto tv = surface::analyzeTopology(io::readMesh(dir / "viewer.obj"));
  EXPECT_GE(tv.boundaryLoops, 1u) << "the click cut";
  EXPECT_TRUE(slurpFile(dir / "viewer.obj") == slurpFile(dir / "apply.obj")) << "the viewer's cut and apply's differ";
}

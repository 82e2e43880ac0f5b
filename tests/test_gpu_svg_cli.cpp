// The command line with SVG designs, mirrored pairs and the compute switch (label gpu: pixel
// anchors and PNGs go through lavapipe, with the validation layer on): `patterns --svg`
// previews a design, the cow example cuts both flowers, `--compute cpu` and `--compute gpu`
// cut the same mesh, bad designs exit 2 naming the file.
#include <gtest/gtest.h>

#include <array>
#include <cstdio>
#include <fstream>
#include <sys/wait.h>

#include "io/mesh_io.h"
#include "io/png.h"
#include "io/scene_json.h"
#include "mesh_checks.h"
#include "surface/topology.h"
#include "cli_run.h"
#include "test_support.h"

using namespace jz;

namespace {

using test::CliRun;
using test::run;

void write(const std::filesystem::path& p, const std::string& text) { std::ofstream(p) << text; }

}  // namespace

TEST(SvgCli, PatternsSvgPrintsWhatItReadAndWritesAPreview) {
  const auto dir = test::freshTempDir("svgpreview");
  const auto preview = dir / "flower.svg";
  const CliRun r = run("patterns --svg " + test::examplePath("window_flower.svg").string() + " --preview " + preview.string());
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_NE(r.output.find("37 filled shapes"), std::string::npos) << r.output;  // star, 12 petals, 12 beads, 12 clouds
  EXPECT_NE(r.output.find("path 'petal1'"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("fill none"), std::string::npos) << r.output;  // the frame is an outline
  EXPECT_NE(r.output.find("37 pieces to cut, 0 paper islands"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("paper stays one piece"), std::string::npos) << r.output;
  EXPECT_TRUE(std::filesystem::exists(preview));
  EXPECT_TRUE(std::filesystem::exists(dir / "flower.png"));
  // A design that falls apart is previewed with the problem, not refused.
  const auto ring = dir / "ring.svg";
  write(ring, "<svg xmlns='http://www.w3.org/2000/svg'><path fill-rule='evenodd' d='M0 0H10V10H0Z M3 3H7V7H3Z'/></svg>");
  const CliRun r2 = run("patterns --svg " + ring.string() + " --preview " + (dir / "ring.preview.svg").string());
  ASSERT_EQ(r2.code, 0) << r2.output;
  EXPECT_NE(r2.output.find("1 paper islands"), std::string::npos) << r2.output;
  EXPECT_NE(r2.output.find("falls apart"), std::string::npos) << r2.output;
}

TEST(SvgCli, BadDesignsExitTwoNamingTheFile) {
  const auto dir = test::freshTempDir("svgbad");
  const auto text = dir / "text.svg";
  write(text, "<svg xmlns='http://www.w3.org/2000/svg'>\n<text>福</text></svg>");
  CliRun r = run("patterns --svg " + text.string() + " --preview " + (dir / "p.svg").string());
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_NE(r.output.find(text.string() + ":2"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("convert the text to paths"), std::string::npos) << r.output;
  // In a scene, the error names the scene key too.
  const auto sceneFile = dir / "s.json";
  write(sceneFile, R"({"mesh": ")" + test::dataPath("cgal_cow.obj").string() +
                       R"(", "camera": {"eye": [0, 0, 2], "target": [0, 0, 0], "width": 64, "height": 64},
      "placements": [{"pattern": "svg", "svg": "text.svg", "anchor": {"face": 10}}]})");
  r = run("apply " + sceneFile.string() + " -o " + (dir / "o.obj").string());
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_NE(r.output.find("placements[0].svg"), std::string::npos) << r.output;
  EXPECT_FALSE(std::filesystem::exists(dir / "o.obj"));
  r = run("apply " + sceneFile.string() + " -o " + (dir / "o.obj").string() + " --compute fast");
  EXPECT_EQ(r.code, 2) << r.output;
}

TEST(SvgCli, CowExampleCutsBothFlowersAndBothComputePathsAgree) {
  const auto dir = test::freshTempDir("svgcow");
  const std::string scene = test::examplePath("cow_window_flower.scene.json").string();
  const CliRun cpu = run("apply " + scene + " -o " + (dir / "cpu.obj").string() + " --png " + (dir / "cow.png").string() + " --compute cpu");
  ASSERT_EQ(cpu.code, 0) << cpu.output;
  EXPECT_NE(cpu.output.find("region distances: cpu"), std::string::npos) << cpu.output;
  EXPECT_NE(cpu.output.find("placement 0 (mirror partner) (svg): 37 loops cut"), std::string::npos) << cpu.output;
  const CliRun gpu = run("apply " + scene + " -o " + (dir / "gpu.obj").string() + " --compute gpu");
  ASSERT_EQ(gpu.code, 0) << gpu.output;
  EXPECT_NE(gpu.output.find("region distances: gpu"), std::string::npos) << gpu.output;
  // auto on lavapipe is the CPU twin (gpu/compute_policy.h).
  const CliRun automatic = run("apply " + scene + " -o " + (dir / "auto.obj").string());
  ASSERT_EQ(automatic.code, 0) << automatic.output;
  EXPECT_NE(automatic.output.find("region distances: cpu"), std::string::npos) << automatic.output;
  // The same regions, so the same cut mesh.
  const surface::Mesh a = io::readMesh(dir / "cpu.obj"), b = io::readMesh(dir / "gpu.obj");
  EXPECT_TRUE(test::faceKeys(a) == test::faceKeys(b));
  // Both flowers: 2 x 37 holes in the closed cow, still a manifold.
  const auto topo = surface::analyzeTopology(a);
  EXPECT_TRUE(topo.isManifold());
  EXPECT_EQ(topo.boundaryLoops, surface::analyzeTopology(io::readMesh(test::dataPath("cgal_cow.obj"))).boundaryLoops + 74u);
  int w = 0, h = 0;
  EXPECT_FALSE(io::readPng(dir / "cow.png", &w, &h).empty());
}

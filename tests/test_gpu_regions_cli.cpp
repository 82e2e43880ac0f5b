// Regions drawn on screen, end to end through the command line (label gpu: pixel strokes are
// resolved through lavapipe's depth and triangle-ID readback): the committed example scenes
// cut a manifold bull with one border loop per pattern loop; bad strokes exit with 2 and a
// message naming the point; pick prints a paste-ready anchor, render the camera it used.
#include <gtest/gtest.h>

#include <array>
#include <cstdio>
#include <fstream>
#include <regex>
#include <sys/wait.h>

#include <nlohmann/json.hpp>

#include "io/mesh_io.h"
#include "mesh_checks.h"
#include "io/scene_json.h"
#include "surface/topology.h"
#include "test_support.h"
#include "cli_run.h"

using namespace jz;

namespace {

using test::CliRun;
using test::run;

const char* kCamera = R"("camera": {"eye": [0, 0, 2.4612], "target": [0, 0, 0], "up": [0, 1, 0],
  "fov_deg": 22, "width": 1280, "height": 720, "near": 1.01, "far": 3.91})";

std::filesystem::path writeScene(const std::filesystem::path& dir, const std::string& placement) {
  const auto path = dir / "s.scene.json";
  std::ofstream(path) << "{\"mesh\": \"" << test::examplePath("cgal_bull.obj").string() << "\", " << kCamera
                      << ", \"placements\": [" << placement << "]}";
  return path;
}

}  // namespace

TEST(CliRegions, ExampleScenesCutAManifoldBullWithOneLoopPerPatternLoop) {
  const auto dir = test::freshTempDir("regions_examples");
  for (const char* name : {"bull_back_crescents", "bull_flank_region", "bull_leg_free_line", "bull_strip_fig8",
                           "cow_flank_mirrored"}) {
    const auto out = dir / (std::string(name) + ".obj");
    const CliRun r = run("apply " + test::examplePath(std::string(name) + ".scene.json").string() + " -o " + out.string());
    ASSERT_EQ(r.code, 0) << name << ": " << r.output;
    // Every placement's line (a mirror partner has its own).
    std::size_t loops = 0, lines = 0;
    const std::regex re(R"((\d+) loops? cut)");
    for (auto it = std::sregex_iterator(r.output.begin(), r.output.end(), re); it != std::sregex_iterator(); ++it, ++lines)
      loops += std::stoul((*it)[1]);
    EXPECT_EQ(lines, std::string(name) == "cow_flank_mirrored" ? 2u : 1u) << r.output;
    EXPECT_GE(loops, 1u);
    const auto topo = surface::analyzeTopology(io::readMesh(out));
    EXPECT_TRUE(topo.isManifold()) << name;
    EXPECT_EQ(topo.boundaryLoops, loops) << name << " (the bull and the cow are closed)";
  }
}

TEST(CliRegions, BadStrokesExitWithTwoAndNameThePoint) {
  const auto dir = test::freshTempDir("regions_bad");
  struct Bad {
    std::string placement, message;
  };
  const std::vector<Bad> cases = {
      {R"({"pattern": "free-line", "region": {"mode": "strip", "width": 0.04,
           "curve": [[560, 268], [680, 266], [1200, 100]]}})",
       "leaves the model between points 1 and 2"},
      {R"({"pattern": "free-line", "params": {"w_f": 0.01}, "region": {"mode": "strip", "width": 0.04,
           "curve": [[455, 495], [455, 520], [455, 548]]}})",
       "jumps across a silhouette between points 1 and 2"},
      {R"({"pattern": "crescent-region", "region": {"mode": "boundary", "seed": {"pixel": [760, 350]},
           "boundary": [[660, 300], [860, 400], [860, 300], [660, 400]]}})",
       "crosses itself"},
      {R"({"pattern": "crescent-region", "region": {"mode": "boundary", "seed": {"pixel": [500, 300]},
           "boundary": [[660, 300], [760, 285], [870, 300], [900, 360], [830, 410], [720, 410]]}})",
       "outside"},
      {R"({"pattern": "crescent-bars", "region": {"mode": "strip", "curve": [[560, 268], [680, 266]]}})",
       "placements[0].region.width"},
  };
  for (const Bad& b : cases) {
    const auto scene = writeScene(dir, b.placement);
    const CliRun r = run("apply " + scene.string() + " -o " + (dir / "x.obj").string());
    EXPECT_EQ(r.code, 2) << r.output;
    EXPECT_NE(r.output.find(b.message), std::string::npos) << "expected '" << b.message << "' in: " << r.output;
    EXPECT_FALSE(std::filesystem::exists(dir / "x.obj"));
  }
}

TEST(CliRegions, PickPrintsAnAnchorAndRenderTheCamera) {
  const auto dir = test::freshTempDir("regions_pick");
  const std::string bull = test::examplePath("cgal_bull.obj").string();
  const std::string cam = "--eye 0,0,2.4612 --target 0,0,0 --fov 22 --size 1280x720";
  const CliRun p = run("pick " + bull + " --pixel 760,350 " + cam + " --json");
  ASSERT_EQ(p.code, 0) << p.output;
  const auto j = nlohmann::json::parse(p.output);
  EXPECT_EQ(j["anchor"]["face"], j["triangle"]);
  // The anchor pastes into a scene as a region seed and a curve point.
  const auto scene = writeScene(dir, R"({"pattern": "eye1", "scale": 0.05, "anchor": )" + j["anchor"].dump() + "}");
  EXPECT_EQ(run("apply " + scene.string() + " -o " + (dir / "eye.obj").string()).code, 0);
  const CliRun r = run("render " + bull + " " + cam + " -o " + (dir / "b.png").string());
  ASSERT_EQ(r.code, 0) << r.output;
  const auto at = r.output.find("camera ");
  ASSERT_NE(at, std::string::npos) << r.output;
  const auto c = nlohmann::json::parse(r.output.substr(at + 7));
  const std::string text = R"({"mesh": "m.obj", "camera": )" + c.dump() + "}";
  const scene::Scene s = io::sceneFromJson(nlohmann::json::parse(text), "printed");
  EXPECT_EQ(s.camera.width, 1280);
  EXPECT_NEAR(s.camera.fovYDeg, 22, 1e-12);
  EXPECT_NEAR(s.camera.eye.z, 2.4612, 1e-12);
}

// --compute cpu and gpu grow the same strips (the GPU path's curve distances come from
// compute/curve_distance.comp, the CPU path measures each face it reaches) and cut the same
// mesh, face for face.
TEST(CliRegions, BothComputePathsCutTheSameStrips) {
  const auto dir = test::freshTempDir("regions_compute");
  auto regionFaces = [](const std::string& output) {
    std::vector<std::size_t> out;
    const std::regex re(R"(region (\d+) faces)");
    for (auto it = std::sregex_iterator(output.begin(), output.end(), re); it != std::sregex_iterator(); ++it)
      out.push_back(std::stoul((*it)[1]));
    return out;
  };
  for (const char* name : {"bull_back_crescents", "bull_strip_fig8", "bull_leg_free_line"}) {
    SCOPED_TRACE(name);
    std::vector<std::size_t> faces[2];
    surface::Mesh meshes[2];
    for (int gpu = 0; gpu < 2; ++gpu) {
      const auto out = dir / (std::string(name) + (gpu ? "_gpu.obj" : "_cpu.obj"));
      const CliRun r = run("apply " + test::examplePath(std::string(name) + ".scene.json").string() +
                           " --compute " + (gpu ? "gpu" : "cpu") + " -o " + out.string());
      ASSERT_EQ(r.code, 0) << r.output;
      EXPECT_NE(r.output.find(std::string("region distances: ") + (gpu ? "gpu" : "cpu")), std::string::npos) << r.output;
      // The GPU path ran the curve kernel for the strip (and the CPU path did not).
      EXPECT_EQ(r.output.find("1 curve-distance kernel runs") != std::string::npos, gpu == 1) << r.output;
      faces[gpu] = regionFaces(r.output);
      meshes[gpu] = io::readMesh(out);
    }
    ASSERT_EQ(faces[0].size(), 1u);
    EXPECT_GT(faces[0][0], 100u);
    EXPECT_EQ(faces[0], faces[1]);
    EXPECT_EQ(test::faceKeys(meshes[0]), test::faceKeys(meshes[1]));
  }
}

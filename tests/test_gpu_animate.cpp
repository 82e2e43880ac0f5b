// `jianzhi animate` end to end (label gpu: frames render through lavapipe, with the
// validation layer on for every command): exactly N frames at the expected times; the cut mesh
// of frame k equals `jianzhi apply` of the document evaluated at t_k; the MP4 has N frames;
// a hole that opens and closes keeps the mesh manifold; bad tracks and failed cuts are
// reported with their key path or time; Ctrl+C leaves the frames written and no broken file.
#include <gtest/gtest.h>

#include <array>
#include <csignal>
#include <cstdio>
#include <fstream>
#include <sys/wait.h>
#include <thread>
#include <unistd.h>

#include "animate/evaluate.h"
#include "cli_run.h"
#include "gltf_validator.h"
#include "io/mesh_io.h"
#include "io/png.h"
#include "io/scene_json.h"
#include "mesh_checks.h"
#include "surface/primitives.h"
#include "surface/topology.h"
#include "test_support.h"

using namespace jz;
using nlohmann::json;
namespace fs = std::filesystem;

namespace {

using test::CliRun;

// stdout + stderr, the validation layer on; env: variables set for the command.
CliRun run(const std::string& args, const std::string& env = "") {
  return test::runShell(env + " JZ_VULKAN_VALIDATION=1 " + std::string(JZ_BINARY) + " " + args + " 2>&1");
}

std::string frame(int k, const char* ext) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "frame_%05d.%s", k, ext);
  return buf;
}

std::vector<std::string> listing(const fs::path& dir) {
  std::vector<std::string> names;
  if (!fs::exists(dir)) return names;
  for (const auto& e : fs::directory_iterator(dir)) names.push_back(e.path().filename().string());
  std::sort(names.begin(), names.end());
  return names;
}

// A 4 x 4 grid seen from the front, one flower at its centre whose petals grow over 1 s.
json flowerScene(const fs::path& dir) {
  io::writeMesh(dir / "grid.obj", surface::makeGrid(24, 4.0, 0.2));
  return json::parse(R"({
    "version": 1, "mesh": "grid.obj",
    "camera": {"eye": [0, 0, 6], "target": [0, 0, 0], "width": 160, "height": 120},
    "placements": [
      {"pattern": "flower", "params": {"l_p": 0.2, "w_p": 0.08}, "anchor": {"face": 600}}
    ],
    "animation": {"tracks": [
      {"target": "placements[0].params.l_p", "interpolation": "smooth",
       "keys": [{"t": 0, "value": 0.2}, {"t": 1, "value": 0.6}]},
      {"target": "placements[0].params.w_p", "keys": [{"t": 0, "value": 0.08}, {"t": 1, "value": 0.2}]},
      {"target": "camera.eye", "keys": [{"t": 0, "value": [0, 0, 6]}, {"t": 1, "value": [1, 1, 5]}]}
    ]}})");
}

void writeJson(const fs::path& p, const json& j) {
  std::ofstream(p) << j.dump(2);
}

}  // namespace

TEST(AnimateCli, WritesNFramesWhoseMeshesEqualApplyAtEachTime) {
  const fs::path dir = test::freshTempDir("animate");
  writeJson(dir / "bloom.scene.json", flowerScene(dir));
  const CliRun r = run("animate " + (dir / "bloom.scene.json").string() + " -o " + (dir / "frames").string() +
                       " --fps 6 --obj-dir " + (dir / "meshes").string());
  ASSERT_EQ(r.code, 0) << r.output;
  // 0, 1/6, ..., 1: seven frames, no other file.
  std::vector<std::string> expected, expectedObj;
  for (int k = 1; k <= 7; ++k) {
    expected.push_back(frame(k, "png"));
    expectedObj.push_back(frame(k, "obj"));
  }
  EXPECT_EQ(listing(dir / "frames"), expected);
  EXPECT_EQ(listing(dir / "meshes"), expectedObj);
  EXPECT_NE(r.output.find("frame 4/7 t = 0.5 s"), std::string::npos) << r.output;

  const scene::Scene doc = io::readScene(dir / "bloom.scene.json");
  const surface::Mesh base = io::readMesh(dir / "grid.obj");
  const animate::Animator animator(doc, &base);
  const auto times = animate::frameTimes(0, 1, 6);
  double previousArea = test::totalArea(base);
  for (int k = 0; k < 7; ++k) {
    // The still document at t_k, through `apply`.
    scene::Scene at = animator.evaluate(times[std::size_t(k)]);
    io::writeScene(dir / "at.scene.json", at);
    const CliRun a = run("apply " + (dir / "at.scene.json").string() + " -o " + (dir / "at.obj").string());
    ASSERT_EQ(a.code, 0) << a.output;
    const surface::Mesh frameMesh = io::readMesh(dir / "meshes" / frame(k + 1, "obj"));
    EXPECT_TRUE(test::faceKeys(frameMesh) == test::faceKeys(io::readMesh(dir / "at.obj"))) << "frame " << k + 1;
    // The petals grow at every frame: less paper each time.
    const double area = test::totalArea(frameMesh);
    EXPECT_LT(area, previousArea - 1e-3) << "frame " << k + 1;
    previousArea = area;
    int w = 0, h = 0;
    (void)io::readPng(dir / "frames" / frame(k + 1, "png"), &w, &h);
    EXPECT_EQ(w, 160);
    EXPECT_EQ(h, 120);
  }
  // The camera moved: first and last frames differ.
  int w = 0, h = 0;
  EXPECT_NE(io::readPng(dir / "frames" / frame(1, "png"), &w, &h), io::readPng(dir / "frames" / frame(7, "png"), &w, &h));
}

// A mirrored pair (scene/mirror.h) and a strip-region placement drawn as a pixel stroke
// (§4.2): both go through what apply does before the engine (strokes resolved, mirrors
// expanded), at every frame.
TEST(AnimateCli, MirroredPairAndStripPlacementAnimateLikeApply) {
  const fs::path dir = test::freshTempDir("animate-mirror-strip");
  io::writeMesh(dir / "grid.obj", surface::makeGrid(40, 4.0, 0.2));
  const json j = json::parse(R"({
    "version": 1, "mesh": "grid.obj",
    "camera": {"eye": [0, 0, 6], "target": [0, 0, 0], "width": 160, "height": 120},
    "placements": [
      {"pattern": "flower", "params": {"l_p": 0.2, "w_p": 0.08}, "anchor": {"pixel": [50, 40]},
       "mirror": {"plane": "given", "point": [0, 0, 0], "normal": [1, 0, 0]}},
      {"pattern": "crescent-bars",
       "params": {"count": 6, "d_s": 0.2, "l_s": 0.2, "theta_s": 70, "l_w": 0.05, "camber": 0.3},
       "region": {"mode": "strip", "width": 0.45, "curve": [[40, 95], [80, 100], [120, 95]]}}
    ],
    "animation": {"tracks": [
      {"target": "placements[0].params.l_p", "keys": [{"t": 0, "value": 0.2}, {"t": 1, "value": 0.35}]},
      {"target": "placements[1].params.l_s", "keys": [{"t": 0, "value": 0.15}, {"t": 1, "value": 0.3}]}
    ]}})");
  writeJson(dir / "ms.scene.json", j);
  const CliRun r = run("animate " + (dir / "ms.scene.json").string() + " -o " + (dir / "frames").string() +
                       " --fps 2 --obj-dir " + (dir / "meshes").string());
  ASSERT_EQ(r.code, 0) << r.output;
  ASSERT_EQ(listing(dir / "meshes").size(), 3u);

  const scene::Scene doc = io::readScene(dir / "ms.scene.json");
  const surface::Mesh base = io::readMesh(dir / "grid.obj");
  const animate::Animator animator(doc, &base);
  // Paper left per part of the sheet: the flower (upper left), its mirror image (upper
  // right), the strip (lower band).
  auto areas = [](const surface::Mesh& m) {
    std::array<double, 3> a{0, 0, 0};
    for (std::size_t f = 0; f < m.faceCount(); ++f) {
      if (m.isDeleted(surface::FaceId(f))) continue;
      const auto p = m.facePositions(surface::FaceId(f));
      const Vec3 c = (p[0] + p[1] + p[2]) / 3.0;
      const double area = 0.5 * glm::length(glm::cross(p[1] - p[0], p[2] - p[0]));
      if (c.y > -0.3) a[c.x < 0 ? 0 : 1] += area;
      else if (c.y < -0.6) a[2] += area;
    }
    return a;
  };
  const auto full = areas(base);
  std::array<double, 3> previous = full;
  for (int k = 0; k < 3; ++k) {
    const scene::Scene at = animator.evaluate(0.5 * k);
    io::writeScene(dir / "at.scene.json", at);
    const CliRun a = run("apply " + (dir / "at.scene.json").string() + " -o " + (dir / "at.obj").string());
    ASSERT_EQ(a.code, 0) << a.output;
    const surface::Mesh frameMesh = io::readMesh(dir / "meshes" / frame(k + 1, "obj"));
    EXPECT_TRUE(test::faceKeys(frameMesh) == test::faceKeys(io::readMesh(dir / "at.obj"))) << "frame " << k + 1;
    EXPECT_TRUE(surface::analyzeTopology(frameMesh).isManifold()) << "frame " << k + 1;
    const auto now = areas(frameMesh);
    // Both flowers of the pair are cut, the same amount of paper each (a reflected pattern on
    // a jittered grid: equal up to the grid's triangles the cut runs through), and they grow.
    EXPECT_LT(now[0], full[0] - 0.05) << "frame " << k + 1;
    EXPECT_LT(now[1], full[1] - 0.05) << "mirror partner missing at frame " << k + 1;
    EXPECT_NEAR(full[0] - now[0], full[1] - now[1], 0.02 * (full[0] - now[0])) << "frame " << k + 1;
    // The strip's bars are cut and lengthen.
    EXPECT_LT(now[2], full[2] - 0.02) << "strip not cut at frame " << k + 1;
    if (k > 0) {
      for (int part = 0; part < 3; ++part) EXPECT_LT(now[part], previous[part] - 1e-3) << "part " << part << ", frame " << k + 1;
    }
    previous = now;
  }
}

TEST(AnimateCli, FromToSizeAndMp4FrameCount) {
  const fs::path dir = test::freshTempDir("animate-mp4");
  writeJson(dir / "bloom.scene.json", flowerScene(dir));
  const CliRun r = run("animate " + (dir / "bloom.scene.json").string() + " -o " + (dir / "f").string() +
                       " --fps 10 --from 0.2 --to 0.7 --size 97x64 --mp4 " + (dir / "bloom.mp4").string());
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_EQ(listing(dir / "f").size(), 6u);  // 0.2, 0.3, ..., 0.7
  EXPECT_NE(r.output.find("t = 0.7 s"), std::string::npos) << r.output;
  int w = 0, h = 0;
  (void)io::readPng(dir / "f" / frame(6, "png"), &w, &h);
  EXPECT_EQ(w, 97);
  EXPECT_EQ(h, 64);
  ASSERT_TRUE(fs::exists(dir / "bloom.mp4")) << r.output;
  FILE* p = popen(("ffprobe -v error -count_frames -select_streams v:0 -show_entries stream=nb_read_frames "
                   "-of csv=p=0 " + (dir / "bloom.mp4").string()).c_str(), "r");
  ASSERT_NE(p, nullptr);
  char buf[64] = {};
  ASSERT_NE(std::fgets(buf, sizeof buf, p), nullptr) << "ffprobe (Debian package ffmpeg) is needed";
  pclose(p);
  EXPECT_EQ(std::atoi(buf), 6);
  for (const auto& name : listing(dir)) EXPECT_EQ(name.find(".tmp-"), std::string::npos) << name;
}

TEST(AnimateCli, MissingFfmpegIsAClearError) {
  const fs::path dir = test::freshTempDir("animate-noffmpeg");
  writeJson(dir / "bloom.scene.json", flowerScene(dir));
  const CliRun r = run("animate " + (dir / "bloom.scene.json").string() + " -o " + (dir / "f").string() +
                           " --mp4 " + (dir / "x.mp4").string(),
                       "PATH=/nonexistent");
  EXPECT_EQ(r.code, 3) << r.output;  // the environment, not the input
  EXPECT_NE(r.output.find("ffmpeg"), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(dir / "x.mp4"));
  EXPECT_FALSE(fs::exists(dir / "f"));  // found out before any frame is rendered
}

TEST(AnimateCli, HoleOpeningAndClosingKeepsTheMeshManifold) {
  const fs::path dir = test::freshTempDir("animate-vis");
  io::writeMesh(dir / "sphere.obj", surface::makeIcosphere(3));
  json j = json::parse(R"({
    "version": 1, "mesh": "sphere.obj",
    "camera": {"eye": [0, 0, 4], "target": [0, 0, 0], "width": 64, "height": 64},
    "placements": [
      {"pattern": "circular", "scale": 0.25, "anchor": {"face": 10}},
      {"pattern": "flower", "scale": 0.6, "anchor": {"face": 700}}
    ],
    "animation": {"tracks": [
      {"target": "placements[0].visible",
       "keys": [{"t": 0, "value": false}, {"t": 0.25, "value": true}, {"t": 0.75, "value": false}]},
      {"target": "placements[1].visible", "keys": [{"t": 0, "value": true}, {"t": 0.5, "value": false}]}
    ]}})");
  writeJson(dir / "vis.scene.json", j);
  const CliRun r = run("animate " + (dir / "vis.scene.json").string() + " -o " + (dir / "f").string() +
                       " --fps 8 --to 1 --obj-dir " + (dir / "m").string());
  ASSERT_EQ(r.code, 0) << r.output;
  ASSERT_EQ(listing(dir / "m").size(), 9u);
  const auto loopsOf = [&](int k) {
    const auto topo = surface::analyzeTopology(io::readMesh(dir / "m" / frame(k, "obj")));
    EXPECT_TRUE(topo.isManifold()) << "frame " << k;
    return topo.boundaryLoops;
  };
  std::vector<std::size_t> loops;
  for (int k = 1; k <= 9; ++k) loops.push_back(loopsOf(k));
  // t = 0, 0.125: flower only; 0.25, 0.375: both; 0.5, 0.625: circular only; from 0.75: none.
  EXPECT_GT(loops[0], 0u);
  EXPECT_EQ(loops[1], loops[0]);
  EXPECT_GT(loops[2], loops[0]);
  EXPECT_EQ(loops[3], loops[2]);
  EXPECT_EQ(loops[4], loops[2] - loops[0]);
  EXPECT_EQ(loops[5], loops[4]);
  for (int k = 6; k < 9; ++k) EXPECT_EQ(loops[std::size_t(k)], 0u) << "frame " << k + 1;
  EXPECT_TRUE(test::faceKeys(io::readMesh(dir / "m" / frame(9, "obj"))) ==
              test::faceKeys(io::readMesh(dir / "sphere.obj")));
}

TEST(AnimateCli, BadTracksNameTheKeyPathWithExitCode2) {
  const fs::path dir = test::freshTempDir("animate-bad");
  json j = flowerScene(dir);
  j["animation"]["tracks"][1]["keys"][1]["t"] = 0;
  writeJson(dir / "a.scene.json", j);
  CliRun r = run("animate " + (dir / "a.scene.json").string() + " -o " + (dir / "f").string());
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_NE(r.output.find("a.scene.json: animation.tracks[1].keys[1].t: key times must increase"), std::string::npos)
      << r.output;
  j = flowerScene(dir);
  j["animation"]["tracks"][0]["keys"][1]["value"] = 9;
  writeJson(dir / "b.scene.json", j);
  r = run("animate " + (dir / "b.scene.json").string() + " -o " + (dir / "f").string());
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_NE(r.output.find("b.scene.json: animation.tracks[0].keys[1].value: pattern 'flower': parameter 'l_p' = 9"),
            std::string::npos)
      << r.output;
  EXPECT_TRUE(listing(dir / "f").empty());
}

TEST(AnimateCli, FailedCutNamesTheFrameAndKeepGoingRendersItUncut) {
  const fs::path dir = test::freshTempDir("animate-fail");
  json j = flowerScene(dir);
  // Petals longer than the sheet from t = 1 on: that frame cannot be cut.
  j["animation"]["tracks"][0]["keys"] = json::parse(R"([{"t": 0, "value": 0.2}, {"t": 0.5, "value": 0.3}, {"t": 1, "value": 2.0}])");
  j["animation"]["tracks"][0]["interpolation"] = "step";
  writeJson(dir / "f.scene.json", j);
  CliRun r = run("animate " + (dir / "f.scene.json").string() + " -o " + (dir / "strict").string() + " --fps 2");
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_NE(r.output.find("frame 3 (t = 1 s): placement 0 (flower)"), std::string::npos) << r.output;
  EXPECT_EQ(listing(dir / "strict").size(), 2u);  // the frames before stay
  r = run("animate " + (dir / "f.scene.json").string() + " -o " + (dir / "kg").string() + " --fps 2 --keep-going --obj-dir " +
          (dir / "m").string());
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_EQ(listing(dir / "kg").size(), 3u);
  EXPECT_NE(r.output.find("frame 3 (t = 1 s): placement 0 (flower) not cut"), std::string::npos) << r.output;
  // Uncut: the base mesh itself.
  EXPECT_TRUE(test::faceKeys(io::readMesh(dir / "m" / frame(3, "obj"))) == test::faceKeys(io::readMesh(dir / "grid.obj")));
}

TEST(AnimateCli, InterruptLeavesTheFramesWrittenAndNoBrokenFile) {
  const fs::path dir = test::freshTempDir("animate-int");
  writeJson(dir / "bloom.scene.json", flowerScene(dir));
  const std::string bin = JZ_BINARY;
  const std::vector<std::string> args = {bin, "animate", (dir / "bloom.scene.json").string(), "-o",
                                         (dir / "f").string(), "--fps", "400", "--mp4",
                                         (dir / "x.mp4").string()};
  const pid_t pid = fork();
  ASSERT_GE(pid, 0);
  if (pid == 0) {
    std::vector<char*> argv;
    for (const auto& a : args) argv.push_back(const_cast<char*>(a.c_str()));
    argv.push_back(nullptr);
    std::freopen("/dev/null", "w", stdout);
    std::freopen("/dev/null", "w", stderr);
    execv(bin.c_str(), argv.data());
    _exit(127);
  }
  // Wait for the third frame, then Ctrl+C.
  for (int i = 0; i < 600 && !fs::exists(dir / "f" / frame(3, "png")); ++i)
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  kill(pid, SIGINT);
  int status = 0;
  ASSERT_EQ(waitpid(pid, &status, 0), pid);
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 130);
  const auto names = listing(dir / "f");
  ASSERT_GE(names.size(), 3u);
  ASSERT_LT(names.size(), 401u);
  for (std::size_t k = 0; k < names.size(); ++k) {
    EXPECT_EQ(names[k], frame(int(k + 1), "png"));  // contiguous, nothing half written
    int w = 0, h = 0;
    EXPECT_NO_THROW((void)io::readPng(dir / "f" / names[k], &w, &h)) << names[k];
  }
  EXPECT_FALSE(fs::exists(dir / "x.mp4"));
  for (const auto& name : listing(dir)) EXPECT_EQ(name.find(".tmp-"), std::string::npos) << name;
}

TEST(AnimateCli, GltfSequenceHasANodePerFrameAndPassesTheValidator) {
  const fs::path dir = test::freshTempDir("animate-gltf");
  writeJson(dir / "bloom.scene.json", flowerScene(dir));
  CliRun r = run("animate " + (dir / "bloom.scene.json").string() + " -o " + (dir / "f").string() +
                 " --fps 4 --gltf " + (dir / "bloom.gltf").string());
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_NE(r.output.find("(5 frames)"), std::string::npos) << r.output;
  std::ifstream in(dir / "bloom.gltf");
  const json g = json::parse(in);
  EXPECT_EQ(g["nodes"].size(), 6u);   // a root and one node per frame
  EXPECT_EQ(g["meshes"].size(), 5u);
  ASSERT_EQ(g["animations"].size(), 1u);
  r = run("animate " + (dir / "bloom.scene.json").string() + " -o " + (dir / "g").string() + " --gltf " +
          (dir / "bloom.fbx").string());
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_NE(r.output.find("--gltf"), std::string::npos) << r.output;
  EXPECT_TRUE(listing(dir / "g").empty());
  const test::ValidatorRun v = test::validateGltf({dir / "bloom.gltf"});
  if (!v.available) GTEST_SKIP() << "glTF validator unavailable: " << v.why;
  EXPECT_EQ(v.status, 0) << v.output;
  EXPECT_NE(v.output.find("bloom.gltf: 0 errors, 0 warnings"), std::string::npos) << v.output;
}

// Frames are drawn in the scene's look, by the same code as `render`: the first frame (where
// the view is the scene camera) equals `jianzhi render` of the document at t = 0, pixel for
// pixel, and differs from the shaded look; --look on the command line wins over the scene's.
TEST(AnimateCli, FramesAreDrawnInTheScenesLookLikeRender) {
  const fs::path dir = test::freshTempDir("animate-look");
  json j = flowerScene(dir);
  j["look"] = {{"style", "flat2d"}, {"outline", true}};
  writeJson(dir / "look.scene.json", j);
  CliRun r = run("animate " + (dir / "look.scene.json").string() + " -o " + (dir / "f").string() + " --fps 1");
  ASSERT_EQ(r.code, 0) << r.output;
  r = run("animate " + (dir / "look.scene.json").string() + " -o " + (dir / "s").string() + " --fps 1 --look shaded");
  ASSERT_EQ(r.code, 0) << r.output;

  const scene::Scene doc = io::readScene(dir / "look.scene.json");
  const surface::Mesh base = io::readMesh(dir / "grid.obj");
  scene::Scene at = animate::Animator(doc, &base).evaluate(0);
  EXPECT_EQ(at.look.style, LookStyle::Flat2d);  // the evaluated document keeps the look
  io::writeScene(dir / "at.scene.json", at);
  r = run("render " + (dir / "at.scene.json").string() + " -o " + (dir / "at.png").string());
  ASSERT_EQ(r.code, 0) << r.output;
  int w = 0, h = 0;
  const auto rendered = io::readPng(dir / "at.png", &w, &h);
  const auto animated = io::readPng(dir / "f" / frame(1, "png"), &w, &h);
  const auto shaded = io::readPng(dir / "s" / frame(1, "png"), &w, &h);
  EXPECT_TRUE(rendered == animated) << "frame 1 is not what render draws for the document at t = 0";
  EXPECT_FALSE(shaded == animated) << "--look shaded did not change the frame";
}

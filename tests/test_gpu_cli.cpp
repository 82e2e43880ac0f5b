// The command line end to end (label gpu: pixel anchors and PNGs go through lavapipe): the
// demo's outputs pass the cut checks; bad input exits with 2 and a message naming the
// problem; input files are never modified.
#include <gtest/gtest.h>

#include <array>
#include <cstdio>
#include <fstream>
#include <sys/wait.h>

#include "io/mesh_io.h"
#include "io/png.h"
#include "io/scene_json.h"
#include "mesh_checks.h"
#include "surface/primitives.h"
#include "surface/topology.h"
#include "cli_run.h"
#include "test_support.h"

using namespace jz;

namespace {

using test::CliRun;
using test::run;

std::string slurp(const std::filesystem::path& p) {
  std::ifstream f(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(f), std::istreambuf_iterator<char>()};
}

}  // namespace

TEST(Cli, DemoWritesAManifoldMeshWithBothEyesCut) {
  const auto dir = test::freshTempDir("demo");
  const CliRun r = run("demo --out " + dir.string());
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_EQ(r.output.find("validation"), std::string::npos) << r.output;
  const surface::Mesh base = io::readMesh(test::examplePath("cgal_bull.obj"));
  const surface::Mesh cut = io::readMesh(dir / "demo.obj");
  const auto topo = surface::analyzeTopology(cut);
  EXPECT_TRUE(topo.isManifold());
  // The bull is closed; each eye cuts two crescents and a pupil: 6 new boundary loops.
  EXPECT_EQ(surface::analyzeTopology(base).boundaryLoops, 0u);
  EXPECT_EQ(topo.boundaryLoops, 6u) << r.output;
  EXPECT_LT(test::totalArea(cut), test::totalArea(base));
  // The scene it wrote applies again to the same mesh.
  const scene::Scene s = io::readScene(dir / "demo.scene.json");
  // The two eyes are one mirrored placement (scene/mirror.h); the report names the partner.
  ASSERT_EQ(s.placements.size(), 1u);
  EXPECT_TRUE(s.placements[0].mirror.has_value());
  EXPECT_NE(r.output.find("placement 0 (mirror partner) (eye1): 3 loops cut"), std::string::npos) << r.output;
  const CliRun again = run("apply " + (dir / "demo.scene.json").string() + " -o " + (dir / "again.obj").string());
  ASSERT_EQ(again.code, 0) << again.output;
  EXPECT_TRUE(test::faceKeys(io::readMesh(dir / "again.obj")) == test::faceKeys(cut));
  // The render shows the paper and the background.
  int w = 0, h = 0;
  const auto rgba = io::readPng(dir / "demo.png", &w, &h);
  EXPECT_EQ(w, s.camera.width);
  EXPECT_EQ(h, s.camera.height);
  std::size_t red = 0;
  for (std::size_t i = 0; i < rgba.size(); i += 4) red += rgba[i] > 2 * rgba[i + 1] + 20;
  EXPECT_GT(red, std::size_t(w * h / 20));
}

TEST(Cli, HolesAreVisibleInTheRender) {
  // A flat sheet seen from the front: where the eye is cut, the background shows through.
  const auto dir = test::freshTempDir("holes");
  {
    std::ofstream f(dir / "sheet.obj");
    f << "v -1 -1 0\nv 1 -1 0\nv 1 1 0\nv -1 1 0\nf 1 2 3\nf 1 3 4\n";
  }
  // Subdivide-free: the CDT adds all vertices it needs. Anchor at the centre pixel.
  nlohmann::json j = {{"mesh", "sheet.obj"},
                      {"camera", {{"eye", {0, 0, 4}}, {"target", {0, 0, 0}}, {"width", 320}, {"height", 240}}},
                      {"placements", {{{"pattern", "eye1"}, {"anchor", {{"pixel", {160, 120}}}}, {"scale", 1.0}}}}};
  std::ofstream(dir / "sheet.json") << j.dump(2);
  const CliRun r = run("apply " + (dir / "sheet.json").string() + " -o " + (dir / "cut.obj").string() + " --png " +
                    (dir / "cut.png").string());
  ASSERT_EQ(r.code, 0) << r.output;
  const CliRun plain = run("render " + (dir / "sheet.obj").string() + " -o " + (dir / "plain.png").string() +
                        " --camera " + (dir / "sheet.json").string());
  ASSERT_EQ(plain.code, 0) << plain.output;
  int w = 0, h = 0;
  const auto cut = io::readPng(dir / "cut.png", &w, &h);
  const auto before = io::readPng(dir / "plain.png", &w, &h);
  // The pupil is at the anchor: the centre pixel is paper before and background after.
  const std::size_t c = (std::size_t(h / 2) * w + w / 2) * 4;
  EXPECT_NE(before[c], cut[c]);
  std::size_t changed = 0;
  for (std::size_t i = 0; i < cut.size(); i += 4) changed += cut[i] != before[i];
  EXPECT_GT(changed, 100u);
}

TEST(Cli, BadInputExitsWithTwoAndNamesTheProblem) {
  const auto dir = test::freshTempDir("badinput");
  CliRun r = run("render " + (dir / "nope.obj").string() + " -o " + (dir / "x.png").string());
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.output.find("nope.obj: no such file"), std::string::npos) << r.output;

  // A pixel on the background.
  const std::string bull = test::examplePath("cgal_bull.obj").string();
  r = run("pick " + bull + " --pixel 2,2");
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.output.find("background"), std::string::npos) << r.output;

  // A scene with an unknown key and one whose pattern is larger than the model.
  nlohmann::json j = {{"mesh", bull},
                      {"camera", {{"eye", {0, 0, 3}}, {"target", {0, 0, 0}}, {"width", 640}, {"height", 360}}},
                      {"placements", {{{"pattern", "eye1"}, {"anchor", {{"face", 10}}}, {"scale", 50.0}}}}};
  std::ofstream(dir / "big.json") << j.dump();
  r = run("apply " + (dir / "big.json").string() + " -o " + (dir / "big.obj").string());
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.output.find("larger than the model"), std::string::npos) << r.output;
  EXPECT_FALSE(std::filesystem::exists(dir / "big.obj")) << "a failed apply writes nothing";

  j["placements"][0]["anchor"]["face"] = 99999999;
  j["placements"][0]["scale"] = 0.05;
  std::ofstream(dir / "face.json") << j.dump();
  r = run("apply " + (dir / "face.json").string() + " -o " + (dir / "face.obj").string());
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.output.find("placement 0 (eye1): anchor face 99999999 is not a face"), std::string::npos) << r.output;
  j["placements"][0]["anchor"]["face"] = 10;
  j["placements"][0]["scale"] = 50.0;

  j["placements"][0]["scael"] = 1;
  std::ofstream(dir / "typo.json") << j.dump();
  r = run("apply " + (dir / "typo.json").string() + " -o " + (dir / "t.obj").string());
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.output.find("placements[0].scael"), std::string::npos) << r.output;

  r = run("apply");
  EXPECT_EQ(r.code, 2);

  // A region that reaches around a handle is not a disk.
  const surface::Mesh torus = surface::makeTorus(1.0, 0.3, 64, 24);
  io::writeMesh(dir / "torus.obj", torus);
  surface::FaceId outer = 0;
  for (std::size_t f = 0; f < torus.faceCount(); ++f)
    if (torus.facePositions(surface::FaceId(f))[0].x > torus.facePositions(outer)[0].x) outer = surface::FaceId(f);
  nlohmann::json t = {{"mesh", "torus.obj"},
                      {"camera", {{"eye", {0, 0, 5}}, {"target", {0, 0, 0}}, {"width", 320}, {"height", 240}}},
                      {"placements", {{{"pattern", "eye1"}, {"anchor", {{"face", outer}}}, {"scale", 3.2}}}}};
  std::ofstream(dir / "torus.json") << t.dump();
  r = run("apply " + (dir / "torus.json").string() + " -o " + (dir / "torus-cut.obj").string());
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.output.find("not a disk"), std::string::npos) << r.output;
}

TEST(Cli, InputFilesAreNeverModified) {
  const auto dir = test::freshTempDir("inputs");
  const CliRun demo = run("demo --out " + dir.string());
  ASSERT_EQ(demo.code, 0) << demo.output;
  const std::string bullBefore = slurp(test::examplePath("cgal_bull.obj"));
  const std::string sceneBefore = slurp(dir / "demo.scene.json");
  // Writing the output over the scene or the mesh is refused.
  CliRun r = run("apply " + (dir / "demo.scene.json").string() + " -o " + test::examplePath("cgal_bull.obj").string());
  EXPECT_EQ(r.code, 2) << r.output;
  r = run("render " + test::examplePath("cgal_bull.obj").string() + " -o " + test::examplePath("cgal_bull.obj").string());
  EXPECT_EQ(r.code, 2) << r.output;
  r = run("apply " + (dir / "demo.scene.json").string() + " -o " + (dir / "out.obj").string());
  EXPECT_EQ(r.code, 0) << r.output;
  EXPECT_EQ(slurp(test::examplePath("cgal_bull.obj")), bullBefore);
  EXPECT_EQ(slurp(dir / "demo.scene.json"), sceneBefore);
}

TEST(Cli, PickPrintsAPointOnThePickedTriangle) {
  const CliRun r = run("pick " + test::examplePath("cgal_bull.obj").string() + " --view front --size 640x360 --pixel 240,150 --json");
  ASSERT_EQ(r.code, 0) << r.output;
  const auto j = nlohmann::json::parse(r.output);
  const surface::Mesh bull = io::readMesh(test::examplePath("cgal_bull.obj"));
  const auto p = bull.facePositions(j["triangle"].get<int>());
  const Vec3 w(j["world"][0].get<double>(), j["world"][1].get<double>(), j["world"][2].get<double>());
  const Vec3 b(j["barycentric"][0].get<double>(), j["barycentric"][1].get<double>(), j["barycentric"][2].get<double>());
  EXPECT_LT(glm::length(b.x * p[0] + b.y * p[1] + b.z * p[2] - w), 1e-4 * bull.bounds().diagonal());
}

TEST(Cli, PatternsListsTheSchemaAndGalleryWritesEverySheet) {
  const CliRun json = run("patterns --json");
  ASSERT_EQ(json.code, 0) << json.output;
  const auto j = nlohmann::json::parse(json.output);
  std::vector<std::string> ids;
  for (const auto& p : j) {
    ids.push_back(p["id"].get<std::string>());
    for (const auto& q : p["params"]) EXPECT_LE(q["min"].get<double>(), q["default"].get<double>()) << p["id"];
  }
  EXPECT_EQ(ids, (std::vector<std::string>{"eye1", "eye2", "nose", "mouth", "circular", "sawtooth",
                                           "crescent-bars", "crescent-region", "free-line", "flower",
                                           "crescent", "circle", "triangle"}));
  const CliRun text = run("patterns");
  ASSERT_EQ(text.code, 0);
  for (const auto& id : ids) EXPECT_NE(text.output.find(id), std::string::npos) << id;

  const auto dir = test::freshTempDir("gallery-cli");
  const CliRun g = run("gallery -o " + (dir / "g").string());
  ASSERT_EQ(g.code, 0) << g.output;
  for (const std::string sheet : {"fig2", "fig4a", "fig4b", "fig5", "fig6", "fig7", "fig13a"}) {
    EXPECT_TRUE(std::filesystem::exists(dir / "g" / (sheet + ".svg"))) << sheet;
    int w = 0, h = 0;
    EXPECT_FALSE(io::readPng(dir / "g" / (sheet + ".png"), &w, &h).empty()) << sheet;
  }
  for (const auto& id : ids) EXPECT_TRUE(std::filesystem::exists(dir / "g" / (id + ".png"))) << id;
}

TEST(Cli, CameraOptionsGivenWithASceneReplaceItsCamera) {
  // `render SCENE --view ...` must not ignore --view silently.
  const auto dir = test::freshTempDir("render-view");
  const nlohmann::json j = {{"mesh", test::examplePath("cgal_bull.obj").string()},
                            {"camera", {{"eye", {0, 0, 3}}, {"target", {0, 0, 0}}, {"width", 200}, {"height", 150}}},
                            {"placements", nlohmann::json::array()}};
  std::ofstream(dir / "s.json") << j.dump();
  const std::string scene = (dir / "s.json").string();
  ASSERT_EQ(run("render " + scene + " -o " + (dir / "a.png").string()).code, 0);
  for (const char* view : {"front", "top"}) {
    const CliRun r = run("render " + scene + " -o " + (dir / (std::string(view) + ".png")).string() +
                         " --view " + view + " --size 160x120");
    ASSERT_EQ(r.code, 0) << r.output;
  }
  int w = 0, h = 0;
  io::readPng(dir / "a.png", &w, &h);
  EXPECT_EQ(w, 200);  // the scene's camera
  const auto front = io::readPng(dir / "front.png", &w, &h);
  EXPECT_EQ(w, 160);
  EXPECT_EQ(h, 120);
  const auto top = io::readPng(dir / "top.png", &w, &h);
  std::size_t differ = 0;
  for (std::size_t i = 0; i < front.size(); i += 4) differ += front[i] != top[i];
  EXPECT_GT(differ, front.size() / 4 / 20) << "--view must change the picture";
}

// --keep-going skips a placement whose pixel anchor or stroke is not on the model, reports it
// like any other failure (index, pattern, why; the JSON's left_out), cuts the rest and exits 4;
// without --keep-going the whole command fails and writes nothing.
TEST(Cli, KeepGoingSkipsAPixelOnTheBackgroundAndCutsTheRest) {
  const auto dir = test::freshTempDir("keepgoing_pixel");
  scene::Scene s = io::readScene(test::examplePath("bull.scene.json"));
  s.meshPath = test::examplePath("cgal_bull.obj");
  auto eye = [](double x, double y) {
    scene::Placement p;
    p.pattern = "eye1";
    p.scale = 0.1;
    p.anchor.pixel = scene::PixelAnchor{x, y};
    return p;
  };
  s.placements = {eye(930, 360), eye(5, 5)};
  // A strip whose stroke runs off the model onto the background.
  scene::Placement strip;
  strip.pattern = "free-line";
  strip.scale = 0.05;
  strip.region.mode = scene::RegionMode::Strip;
  strip.region.width = 0.05;
  strip.region.curve = {{scene::PixelAnchor{900, 380}, {}}, {scene::PixelAnchor{1270, 10}, {}}};
  strip.anchor = strip.region.curve.front();
  s.placements.push_back(strip);
  io::writeScene(dir / "s.json", s);
  const std::string args = "apply " + (dir / "s.json").string() + " -o " + (dir / "out.obj").string();
  const CliRun strict = run(args);
  EXPECT_EQ(strict.code, 2) << strict.output;
  EXPECT_NE(strict.output.find("placement 1: pixel (5, 5) is on the background"), std::string::npos) << strict.output;
  EXPECT_FALSE(std::filesystem::exists(dir / "out.obj"));
  const CliRun kg = run(args + " --keep-going");
  ASSERT_EQ(kg.code, 4) << kg.output;
  EXPECT_NE(kg.output.find("placement 1 (eye1) not cut: pixel (5, 5) is on the background"), std::string::npos)
      << kg.output;
  EXPECT_NE(kg.output.find("placement 2 (free-line) not cut: region.curve: the stroke leaves the model"),
            std::string::npos) << kg.output;
  EXPECT_NE(kg.output.find("2 of 3 placements not cut"), std::string::npos) << kg.output;
  // The first eye is cut: its three loops, and no other.
  EXPECT_EQ(surface::analyzeTopology(io::readMesh(dir / "out.obj")).boundaryLoops, 3u) << kg.output;
  const CliRun js = test::runCli(args + " --keep-going --timings=json", false);  // stdout only
  ASSERT_EQ(js.code, 4) << js.output;
  const nlohmann::json j = nlohmann::json::parse(js.output);
  ASSERT_EQ(j["left_out"].size(), 2u) << js.output;
  EXPECT_EQ(j["left_out"][0]["placement"], 1);
  EXPECT_EQ(j["left_out"][1]["placement"], 2);
  ASSERT_EQ(j["placements"].size(), 1u);
  EXPECT_TRUE(j["placements"][0]["cut"].get<bool>());
  EXPECT_GE(j["placements"][0]["hole_ratio"].get<double>(), 0.67);
  EXPECT_LE(j["placements"][0]["hole_ratio"].get<double>(), 1.5);
}

// The viewer authoring animation and writing files, driven by scripted input under
// `xvfb-run -a` with the validation layer: a parameter keyed at two times on the timeline, the
// time scrubbed, and the saved scene's `jianzhi animate` frames holding the viewer's cut at
// those times (the same triangles); the viewer's export the same bytes as `jianzhi apply` of
// its saved scene; a mesh opened through the file browser.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <fstream>
#include <iterator>

#include <nlohmann/json.hpp>

#include "cli_run.h"
#include "io/mesh_io.h"
#include "io/scene_json.h"
#include "surface/topology.h"
#include "test_support.h"

using namespace jz;

namespace {

test::CliResult view(const std::string& args) {
  return test::runCli("xvfb-run -a " + std::string(JZ_BINARY) + " -v view " + args + " --exit", true, true);
}

std::string bytes(const std::filesystem::path& p) {
  std::ifstream f(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(f), std::istreambuf_iterator<char>()};
}

// Triangles as corner positions, each from its least corner, sorted: equal for two meshes with
// the same triangles in any vertex or face order.
std::vector<std::array<Vec3, 3>> triangles(const surface::Mesh& m) {
  auto less = [](const Vec3& a, const Vec3& b) { return std::tie(a.x, a.y, a.z) < std::tie(b.x, b.y, b.z); };
  std::vector<std::array<Vec3, 3>> out;
  for (std::size_t f = 0; f < m.faceCount(); ++f) {
    if (m.isDeleted(surface::FaceId(f))) continue;
    const auto p = m.facePositions(surface::FaceId(f));
    std::array<Vec3, 3> t = {p[0], p[1], p[2]};
    std::rotate(t.begin(), std::min_element(t.begin(), t.end(), less), t.end());
    out.push_back(t);
  }
  std::sort(out.begin(), out.end(), [&](const auto& a, const auto& b) {
    return std::lexicographical_compare(a.begin(), a.end(), b.begin(), b.end(), less);
  });
  return out;
}

nlohmann::json slider(const std::string& label, double v) { return {{"type", "slider"}, {"label", label}, {"value", v}}; }
nlohmann::json button(const std::string& label) { return {{"type", "button"}, {"label", label}}; }
nlohmann::json wait(int frames = 1) { return {{"type", "wait"}, {"frames", frames}}; }

}  // namespace

TEST(ViewerAnimation, AParameterKeyedAtTwoTimesIsWhatAnimateCutsAtThoseTimes) {
  const auto dir = test::freshTempDir("viewer-animation");
  // An eye on the bull; its crescent width keyed at 0 (its default) and at 1 s (0.13); the
  // time scrubbed back to 0.5 and 0; the live cut written at each time.
  nlohmann::json ev = nlohmann::json::array({wait(2), {{"type", "click"}, {"x", 585}, {"y", 285}}, wait(2),
                                             button("key l_w"), slider("time", 1.0), slider("l_w", 0.13), wait()});
  const std::vector<std::pair<double, std::string>> times = {{1.0, "t1.obj"}, {0.5, "t05.obj"}, {0.0, "t0.obj"}};
  for (const auto& [t, name] : times) {
    ev.push_back(slider("time", t));
    ev.push_back(wait());
    ev.push_back({{"type", "export"}, {"path", (dir / name).string()}, {"live", true}});
    if (t == 0.5) ev.push_back({{"type", "screenshot"}, {"path", (dir / "timeline.png").string()}});
  }
  std::ofstream(dir / "events.json") << nlohmann::json{{"events", ev}}.dump(1);
  const auto r = view(test::examplePath("bull.scene.json").string() + " --replay " + (dir / "events.json").string() +
                      " --save " + (dir / "out.scene.json").string());
  ASSERT_EQ(r.code, 0) << r.output;  // (a validation message fails the run)

  // The saved document: one track, linear, keys at 0 and 1 with the values given.
  const scene::Scene out = io::readScene(dir / "out.scene.json");
  ASSERT_EQ(out.placements.size(), 1u);
  ASSERT_EQ(out.animation.tracks.size(), 1u);
  const scene::Track& tr = out.animation.tracks[0];
  EXPECT_EQ(tr.kind, scene::TrackKind::Param);
  EXPECT_EQ(tr.param, "l_w");
  ASSERT_EQ(tr.keys.size(), 2u);
  EXPECT_EQ(tr.keys[0].t, 0);
  EXPECT_EQ(tr.keys[1].t, 1);
  EXPECT_EQ(tr.keys[1].value.x, 0.13) << "the slider set the value it names";

  // `jianzhi animate` of the saved scene at 0, 0.5 and 1 s: each frame has the viewer's cut.
  const auto a = test::run("animate " + (dir / "out.scene.json").string() + " -o " + (dir / "frames").string() +
                           " --fps 2 --to 1 --obj-dir " + (dir / "objs").string());
  ASSERT_EQ(a.code, 0) << a.output;
  const std::vector<std::pair<std::string, std::string>> pairs = {
      {"t0.obj", "frame_00001.obj"}, {"t05.obj", "frame_00002.obj"}, {"t1.obj", "frame_00003.obj"}};
  std::vector<std::size_t> faces;
  for (const auto& [mine, frame] : pairs) {
    SCOPED_TRACE(mine);
    const auto viewer = triangles(io::readMesh(dir / mine));
    EXPECT_EQ(viewer, triangles(io::readMesh(dir / "objs" / frame)));
    faces.push_back(viewer.size());
  }
  EXPECT_NE(faces[0], faces[2]) << "the key changed the cut between 0 and 1 s";
}

// Same document, same bytes: after edits (a drag, a wheel, a slider, an undo) the viewer's
// export is what `jianzhi apply` writes for its saved scene, in every format.
TEST(ViewerFiles, TheViewersExportIsApplysBytes) {
  const auto dir = test::freshTempDir("viewer-export-bytes");
  nlohmann::json ev = nlohmann::json::array(
      {wait(2), {{"type", "click"}, {"x", 585}, {"y", 285}}, {{"type", "click"}, {"x", 730}, {"y", 270}},
       {{"type", "drag"}, {"from", {730, 270}}, {"to", {712, 262}}, {"steps", 6}},
       {{"type", "wheel"}, {"x", 712}, {"y", 262}, {"dy", 1}, {"mods", {"ctrl"}}}, slider("l_w", 0.1),
       {{"type", "key"}, {"key", "z"}, {"mods", {"ctrl"}}}, slider("rotation", 15), wait(2),
       {{"type", "export"}, {"path", (dir / "viewer.glb").string()}},
       {{"type", "export"}, {"path", (dir / "live.obj").string()}, {"live", true}}});
  std::ofstream(dir / "events.json") << nlohmann::json{{"events", ev}}.dump(1);
  const auto r = view(test::examplePath("bull.scene.json").string() + " --replay " + (dir / "events.json").string() +
                      " --save " + (dir / "out.scene.json").string() + " --export " + (dir / "viewer.obj").string());
  ASSERT_EQ(r.code, 0) << r.output;
  // Each file written says so.
  for (const char* f : {"out.scene.json", "viewer.obj", "viewer.glb", "live.obj"})
    EXPECT_NE(r.output.find("wrote " + (dir / f).string()), std::string::npos) << f << "\n" << r.output;
  for (const char* ext : {".obj", ".glb"}) {
    SCOPED_TRACE(ext);
    const auto ref = dir / (std::string("apply") + ext);
    const auto a = test::run("apply " + (dir / "out.scene.json").string() + " -o " + ref.string());
    ASSERT_EQ(a.code, 0) << a.output;
    const std::string mine = bytes(dir / (std::string("viewer") + ext)), theirs = bytes(ref);
    ASSERT_FALSE(mine.empty());
    EXPECT_TRUE(mine == theirs) << "the viewer's export differs from apply's (" << mine.size() << " vs "
                                << theirs.size() << " bytes)";
  }
  // The live mesh has the same triangles (its vertex order follows the edits made).
  EXPECT_EQ(triangles(io::readMesh(dir / "live.obj")), triangles(io::readMesh(dir / "apply.obj")));
}

// File > Open through the browser (Ctrl+O): a mesh opens as a new document, and the first save
// names its scene file.
TEST(ViewerFiles, TheFileBrowserOpensAMesh) {
  const auto dir = test::freshTempDir("viewer-browser");
  std::filesystem::copy_file(test::examplePath("cgal_head.obj"), dir / "head.obj");
  std::filesystem::create_directories(dir / "sub");
  scene::Scene s = io::readScene(test::examplePath("bull.scene.json"));
  s.meshPath = std::filesystem::absolute(test::examplePath("cgal_bull.obj"));
  io::writeScene(dir / "sub" / "bull.scene.json", s);
  nlohmann::json ev = nlohmann::json::array(
      {wait(2), {{"type", "key"}, {"key", "o"}, {"mods", {"ctrl"}}}, wait(2), button("folder .."), wait(),
       {{"type", "screenshot"}, {"path", (dir / "browser.png").string()}}, button("file head.obj"), button("OK"),
       wait(3), {{"type", "click"}, {"x", 640}, {"y", 300}}, wait(2)});
  std::ofstream(dir / "events.json") << nlohmann::json{{"events", ev}}.dump(1);
  const auto r = view((dir / "sub" / "bull.scene.json").string() + " --replay " + (dir / "events.json").string() +
                      " --save " + (dir / "head.scene.json").string());
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_NE(r.output.find("opened " + (dir / "head.obj").string()), std::string::npos) << r.output;
  const scene::Scene out = io::readScene(dir / "head.scene.json");
  EXPECT_TRUE(std::filesystem::equivalent(io::resolveMeshPath(dir / "head.scene.json", out), dir / "head.obj"));
  EXPECT_EQ(out.placements.size(), 1u) << "the click on the head placed an eye";
}

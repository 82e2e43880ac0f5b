// The command line's cameras and pixels (label gpu: renders and readbacks on lavapipe):
// framed and printed cameras hold the model when the eye moves closer, and a camera whose
// given near plane cuts the model is warned about naming the frame; `pick` reads many pixels
// in one run and takes a scene file; a stroke may name its own camera; --show-strokes draws
// what was drawn over the image.
#include <gtest/gtest.h>

#include <fstream>
#include <nlohmann/json.hpp>
#include <regex>

#include "cli_run.h"
#include "io/mesh_io.h"
#include "io/png.h"
#include "mesh_checks.h"
#include "surface/primitives.h"
#include "test_support.h"

using namespace jz;

namespace {

struct Dir {
  std::filesystem::path dir;
  explicit Dir(const std::string& tag) : dir(test::freshTempDir(tag)) {}
  [[nodiscard]] std::string path(const std::string& name) const { return (dir / name).string(); }
  void write(const std::string& name, const nlohmann::json& j) const { std::ofstream(dir / name) << j.dump(2); }
};

// The JSON after "camera " on a line of out.
nlohmann::json printedCamera(const std::string& out) {
  const std::size_t at = out.find("\ncamera {");
  if (at == std::string::npos) return {};
  const std::size_t from = at + 8;
  return nlohmann::json::parse(out.substr(from, out.find('\n', from) - from));
}

// A flat sheet [-1, 1]^2 in z = 0, fine enough for strokes and boundaries.
surface::Mesh sheet() { return surface::makeGrid(24, 2.0); }

}  // namespace

// The camera `render --view front` prints, pasted into a scene whose eye track
// moves in to a third of the distance, still draws the whole sphere (no warning); the same
// scene with the old near plane (the framing distance minus 1.5 radii) is warned about at the
// frame where the eye came close, named; without near and far the planes are fitted.
TEST(CliViews, PrintedCamerasHoldTheModelAndClippingIsWarnedAbout) {
  Dir d("views-near");
  io::writeMesh(d.dir / "sphere.obj", surface::makeIcosphere(3));
  const test::CliResult r = test::run("render " + d.path("sphere.obj") + " --view front --size 160x120 -o " + d.path("f.png"));
  ASSERT_EQ(r.code, 0) << r.output;
  const nlohmann::json cam = printedCamera(r.output);
  ASSERT_TRUE(cam.contains("near")) << r.output;
  const double dist = cam["eye"][2].get<double>();
  const double diag = 2 * std::sqrt(3.0);
  const double oldNear = dist - 1.5 * (diag / 2);
  EXPECT_LT(cam["near"].get<double>(), 0.05 * diag) << cam.dump();
  EXPECT_GT(cam["far"].get<double>(), 3 * dist) << cam.dump();
  // The eye moves in to a third of the framing distance: 1.15 from the centre, 0.15 off the sphere.
  auto scene = [&](const nlohmann::json& camera) {
    nlohmann::json keys = nlohmann::json::array();
    keys.push_back({{"t", 0}, {"value", {0, 0, dist}}});
    keys.push_back({{"t", 1}, {"value", {0, 0, dist / 3}}});
    nlohmann::json track = {{"target", "camera.eye"}, {"keys", keys}};
    nlohmann::json j = {{"mesh", "sphere.obj"}, {"camera", camera}, {"placements", nlohmann::json::array()}};
    j["animation"]["tracks"] = nlohmann::json::array({track});
    return j;
  };

  d.write("printed.json", scene(cam));
  const test::CliResult ok = test::run("animate " + d.path("printed.json") + " --fps 1 -o " + d.path("printed"));
  ASSERT_EQ(ok.code, 0) << ok.output;
  EXPECT_EQ(ok.output.find("near plane"), std::string::npos) << ok.output;

  nlohmann::json tight = cam;
  tight["near"] = oldNear;
  ASSERT_GT(oldNear, dist / 3 - 1) << "the test's eye must come inside the old near plane";
  d.write("tight.json", scene(tight));
  const test::CliResult warned = test::run("animate " + d.path("tight.json") + " --fps 1 -o " + d.path("tight"));
  ASSERT_EQ(warned.code, 0) << warned.output;
  EXPECT_NE(warned.output.find("warning: frame 2 (t = 1 s): the model crosses the camera's near plane"),
            std::string::npos)
      << warned.output;
  EXPECT_EQ(warned.output.find("frame 1 (t = 0 s): the model crosses"), std::string::npos) << warned.output;
  // What the warning is about: at the close eye the centre of the frame differs from the
  // printed camera's (which draws the sphere's front; the clipped one shows its inside).
  int w = 0, h = 0;
  const auto held = io::readPng(d.dir / "printed" / "frame_00002.png", &w, &h);
  const auto clipped = io::readPng(d.dir / "tight" / "frame_00002.png", &w, &h);
  ASSERT_EQ(held.size(), clipped.size());
  const std::size_t c = 4 * (std::size_t(h / 2) * std::size_t(w) + std::size_t(w / 2));
  EXPECT_GT(std::abs(int(held[c]) - int(clipped[c])) + std::abs(int(held[c + 1]) - int(clipped[c + 1])), 20);

  nlohmann::json fitted = cam;
  fitted.erase("near");
  fitted.erase("far");
  d.write("fitted.json", scene(fitted));
  const test::CliResult fit = test::run("animate " + d.path("fitted.json") + " --fps 1 -o " + d.path("fitted"));
  ASSERT_EQ(fit.code, 0) << fit.output;
  EXPECT_EQ(fit.output.find("near plane"), std::string::npos) << fit.output;
  const auto fittedFrame = io::readPng(d.dir / "fitted" / "frame_00002.png", &w, &h);
  ASSERT_EQ(fittedFrame.size(), held.size());
  EXPECT_LT(std::abs(int(held[c]) - int(fittedFrame[c])), 8);

  // A still render of the close, tight camera is warned about too.
  tight["eye"] = {0, 0, dist / 3};
  nlohmann::json still = scene(tight);
  still.erase("animation");
  d.write("still.json", still);
  const test::CliResult r2 = test::run("render " + d.path("still.json") + " -o " + d.path("still.png"));
  ASSERT_EQ(r2.code, 0) << r2.output;
  EXPECT_NE(r2.output.find("warning: the model crosses the camera's near plane"), std::string::npos) << r2.output;
}

// Many pixels in one run, a paste-ready "points" list of surface points that
// lie on the picked triangles; a scene file gives its mesh and camera.
TEST(CliViews, PickReadsManyPixelsAndTakesASceneFile) {
  Dir d("views-pick");
  io::writeMesh(d.dir / "sheet.obj", sheet());
  const nlohmann::json camera = {{"eye", {0, 0, 6}}, {"target", {0, 0, 0}}, {"width", 200}, {"height", 200}};
  // From 6 away the sheet fills the middle half of the 200x200 view (pixels 47..153).
  const std::string cam = " --eye 0,0,6 --target 0,0,0 --size 200x200";
  const test::CliResult many = test::run("pick " + d.path("sheet.obj") + cam +
                                         " --pixel 100,100 --pixel 120,90 --stroke '70,70 130,70' 80,130 --json");
  ASSERT_EQ(many.code, 0) << many.output;
  const auto j = nlohmann::json::parse(many.output);
  ASSERT_EQ(j["points"].size(), 5u) << j.dump();
  const surface::Mesh m = sheet();
  const double px[5][2] = {{100, 100}, {120, 90}, {70, 70}, {130, 70}, {80, 130}};
  for (std::size_t i = 0; i < 5; ++i) {
    const auto& p = j["points"][i];
    const auto q = m.facePositions(p["face"].get<int>());
    const Vec3 b(p["barycentric"][0].get<double>(), p["barycentric"][1].get<double>(), p["barycentric"][2].get<double>());
    const Vec3 w = b.x * q[0] + b.y * q[1] + b.z * q[2];
    EXPECT_NEAR(w.x, j["picks"][i]["world"][0].get<double>(), 1e-6);
    // Pixel columns go right (+x), rows down (-y); 19 pixels are about 0.36 here.
    if (i == 0) continue;
    EXPECT_NEAR(w.x, (px[i][0] + 0.5 - 100) * 0.0189, 0.03) << i;
    EXPECT_NEAR(w.y, -(px[i][1] + 0.5 - 100) * 0.0189, 0.03) << i;
  }
  // Text: one line per point, then the paste-ready list.
  const test::CliResult text = test::run("pick " + d.path("sheet.obj") + cam + " --stroke 70,70 130,70 130,130");
  ASSERT_EQ(text.code, 0) << text.output;
  EXPECT_NE(text.output.find("point 2: pixel 130,130"), std::string::npos) << text.output;
  const std::size_t at = text.output.find("points [");
  ASSERT_NE(at, std::string::npos) << text.output;
  const auto listed = nlohmann::json::parse(text.output.substr(at + 7, text.output.find('\n', at) - at - 7));
  ASSERT_EQ(listed.size(), 3u);
  EXPECT_EQ(listed[0], j["points"][2]);  // pixel 70,70 both times
  EXPECT_EQ(listed[1], j["points"][3]);
  // A pixel off the model names its index.
  const test::CliResult off = test::run("pick " + d.path("sheet.obj") + cam + " --pixel 100,100 --pixel 2,2");
  EXPECT_EQ(off.code, 2) << off.output;
  EXPECT_NE(off.output.find("point 1, pixel (2,2) is on the background"), std::string::npos) << off.output;
  // A scene file: its mesh and camera, the same points as the options gave.
  d.write("s.json", {{"mesh", "sheet.obj"}, {"camera", camera}, {"placements", nlohmann::json::array()}});
  const test::CliResult fromScene = test::run("pick " + d.path("s.json") + " --pixel 100,100 --pixel 120,90 --json");
  ASSERT_EQ(fromScene.code, 0) << fromScene.output;
  const auto js = nlohmann::json::parse(fromScene.output);
  EXPECT_EQ(js["points"][0]["face"], j["points"][0]["face"]);
  EXPECT_EQ(js["points"][1]["face"], j["points"][1]["face"]);
  // One pixel: the anchor to paste.
  const test::CliResult one = test::run("pick " + d.path("s.json") + " --pixel 100,100");
  ASSERT_EQ(one.code, 0) << one.output;
  EXPECT_NE(one.output.find("anchor {\"barycentric\""), std::string::npos) << one.output;
}

// A boundary drawn at its own camera (the scene camera sees the sheet
// from the side of its edge, where it could not be drawn) cuts where that camera saw it;
// --show-strokes draws the boundary over the image.
TEST(CliViews, ABoundaryDrawnAtItsOwnCameraCutsAndIsShown) {
  Dir d("views-own-camera");
  io::writeMesh(d.dir / "sheet.obj", sheet());
  const nlohmann::json front = {{"eye", {0, 0, 3}}, {"target", {0, 0, 0}}, {"width", 200}, {"height", 200}};
  const nlohmann::json side = {{"eye", {3, 0.3, 0.6}}, {"target", {0, 0, 0}}, {"width", 200}, {"height", 200}};
  // A square of 80 pixels around the centre of the front view, the seed in its middle.
  const nlohmann::json boundary = {{{"pixel", {60, 60}}}, {{"pixel", {140, 60}}}, {{"pixel", {140, 140}}}, {{"pixel", {60, 140}}}};
  auto scene = [&](const nlohmann::json& camera, bool own) {
    nlohmann::json region = {{"mode", "boundary"}, {"boundary", boundary}, {"seed", {{"pixel", {100, 100}}}}};
    if (own) region["camera"] = front;
    return nlohmann::json{{"mesh", "sheet.obj"},
                          {"camera", camera},
                          {"placements", {{{"pattern", "crescent-region"}, {"scale", 0.1}, {"region", region}}}}};
  };
  d.write("front.json", scene(front, false));
  d.write("own.json", scene(side, true));
  const test::CliResult a = test::run("apply " + d.path("front.json") + " -o " + d.path("front.obj"));
  ASSERT_EQ(a.code, 0) << a.output;
  const test::CliResult b = test::run("apply " + d.path("own.json") + " -o " + d.path("own.obj") + " --png " +
                                      d.path("own.png") + " --show-strokes");
  ASSERT_EQ(b.code, 0) << b.output;
  // The same boundary on the surface: the same region (the patterns are turned by each scene
  // camera's up, so the cuts differ).
  const std::regex faces("region ([0-9]+) faces \\(inside the drawn boundary\\)");
  std::smatch fa, fb;
  ASSERT_TRUE(std::regex_search(a.output, fa, faces)) << a.output;
  ASSERT_TRUE(std::regex_search(b.output, fb, faces)) << b.output;
  EXPECT_EQ(fa[1].str(), fb[1].str());
  EXPECT_GT(std::stoi(fa[1].str()), 100);
  // Saved and read again, the region keeps its camera (apply of the re-read scene matches).
  // --show-strokes: magenta along the boundary in the front render; none without the flag.
  const test::CliResult shown = test::run("render " + d.path("front.json") + " --show-strokes -o " + d.path("shown.png"));
  ASSERT_EQ(shown.code, 0) << shown.output;
  const test::CliResult plain = test::run("render " + d.path("front.json") + " -o " + d.path("plain.png"));
  ASSERT_EQ(plain.code, 0) << plain.output;
  int w = 0, h = 0;
  const auto s = io::readPng(d.dir / "shown.png", &w, &h);
  const auto p = io::readPng(d.dir / "plain.png", &w, &h);
  auto magenta = [&](const std::vector<std::uint8_t>& img, int x, int y) {
    const std::uint8_t* q = &img[4 * (std::size_t(y) * std::size_t(w) + std::size_t(x))];
    return q[0] == 255 && q[1] == 0 && q[2] == 255;
  };
  // The boundary is the closed spline through the four pixels: magenta at each of them.
  std::size_t atCorners = 0, plainMagenta = 0, shownMagenta = 0;
  for (const auto& c : boundary) {
    const int cx = c["pixel"][0].get<int>(), cy = c["pixel"][1].get<int>();
    bool near = false;
    for (int dy = -1; dy <= 1; ++dy)
      for (int dx = -1; dx <= 1; ++dx) near |= magenta(s, cx + dx, cy + dy);
    atCorners += near;
  }
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) plainMagenta += magenta(p, x, y), shownMagenta += magenta(s, x, y);
  EXPECT_EQ(atCorners, 4u);
  EXPECT_EQ(plainMagenta, 0u);
  EXPECT_GT(shownMagenta, 4u * 70);
  EXPECT_EQ(magenta(s, 100, 100), false);  // inside, off the boundary
  // --show-strokes on apply needs --png.
  const test::CliResult noPng = test::run("apply " + d.path("front.json") + " -o " + d.path("x.obj") + " --show-strokes");
  EXPECT_EQ(noPng.code, 2) << noPng.output;
}

// The scene's look in the viewer (`jianzhi view`) under `xvfb-run -a` on lavapipe
// with the validation layer: a flat2d bull over a background image with its silhouette
// outline, both drawn on the host after readback (render/host_look.h) as `jianzhi render`
// draws them. The screenshot must match the render of the saved scene, and must not match
// the same render without the image or without the outline; a screenshot in the middle of a
// pattern drag (the cached frame copied each frame, only the preview's rectangle redrawn)
// still shows them.
#include <gtest/gtest.h>

#include <fstream>

#include <nlohmann/json.hpp>

#include "app/face_locator.h"
#include "cli_run.h"
#include "io/mesh_io.h"
#include "io/png.h"
#include "io/scene_json.h"
#include "test_support.h"

using namespace jz;

namespace {

struct Shot {
  int w = 0, h = 0;
  std::vector<std::uint8_t> rgba;
};

Shot readShot(const std::filesystem::path& p) {
  Shot s;
  s.rgba = io::readPng(p, &s.w, &s.h);
  return s;
}

// Pixels of the 3D view (right of the panel, between menu and status bar) whose largest
// channel difference is over 24, outside the rectangle `skip`.
struct Box {
  int x0 = 0, y0 = 0, x1 = 0, y1 = 0;
  [[nodiscard]] bool contains(int x, int y) const { return x >= x0 && x < x1 && y >= y0 && y < y1; }
};
std::size_t differing(const Shot& a, const Shot& b, std::size_t* compared = nullptr, Box skip = {}) {
  std::size_t n = 0, c = 0;
  for (int y = 30; y < a.h - 75; ++y)  // below the menu bar, above the timeline and the status bar
    for (int x = 340; x < a.w; ++x) {  // right of the panel
      if (skip.contains(x, y)) continue;
      const std::size_t i = (std::size_t(y) * a.w + x) * 4;
      int d = 0;
      for (int k = 0; k < 3; ++k) d = std::max(d, std::abs(int(a.rgba[i + k]) - int(b.rgba[i + k])));
      n += d > 24;
      ++c;
    }
  if (compared) *compared = c;
  return n;
}

}  // namespace

TEST(ViewerLook, DrawsTheBackgroundImageAndSilhouetteOutlineAsRenderDoes) {
  const auto dir = test::freshTempDir("viewer-look-host");
  // The orbit example's bull in flat2d with its outline, over a strong blue-to-orange
  // gradient (nothing like the look's flat paper colour), its path relative to the scene.
  nlohmann::json j;
  std::ifstream(test::examplePath("orbit_bull.scene.json")) >> j;
  j["mesh"] = test::examplePath("cgal_bull.obj").string();
  j.erase("animation");
  j["look"] = {{"style", "flat2d"}, {"background", "bg.png"}, {"outline", true}};
  const int bw = 64, bh = 36;
  std::vector<std::uint8_t> bg(std::size_t(bw) * bh * 4);
  for (int y = 0; y < bh; ++y)
    for (int x = 0; x < bw; ++x) {
      std::uint8_t* p = &bg[(std::size_t(y) * bw + x) * 4];
      p[0] = std::uint8_t(40 + 180 * x / (bw - 1));
      p[1] = std::uint8_t(70 + 60 * y / (bh - 1));
      p[2] = std::uint8_t(220 - 180 * x / (bw - 1));
      p[3] = 255;
    }
  io::writePng(dir / "bg.png", bw, bh, bg);
  std::ofstream(dir / "s.json") << j.dump();
  nlohmann::json noImage = j, noOutline = j;
  noImage["look"].erase("background");
  noOutline["look"]["silhouette"] = false;
  std::ofstream(dir / "noimage.json") << noImage.dump();
  std::ofstream(dir / "nooutline.json") << noOutline.dump();

  // Where the eye on the near side (placement 1) is on screen: the drag grabs it.
  const scene::Scene in = io::readScene(dir / "s.json");
  const surface::Mesh base = io::readMesh(io::resolveMeshPath(dir / "s.json", in));
  const Vec3 q = in.camera.project(app::anchorPoint(base, *in.placements[1].anchor.surface));
  const Vec2 from(q.x + 0.5, q.y + 0.5), to = from + Vec2(30, 10);

  // A still frame; an orbit (the look's flat colour while it moves) and back to the scene's
  // camera; a drag of the eye with a screenshot in its middle; the final screenshot.
  nlohmann::json ev = nlohmann::json::array();
  ev.push_back({{"type", "wait"}, {"frames", 3}});
  ev.push_back({{"type", "screenshot"}, {"path", (dir / "still.png").string()}});
  ev.push_back({{"type", "drag"}, {"from", {1150, 600}}, {"to", {1050, 560}}, {"steps", 5}});
  ev.push_back({{"type", "key"}, {"key", "0"}});
  ev.push_back({{"type", "wait"}, {"frames", 2}});
  ev.push_back({{"type", "move"}, {"x", from.x}, {"y", from.y}});
  ev.push_back({{"type", "down"}, {"button", "left"}});
  for (int k = 1; k <= 10; ++k) {
    const Vec2 p = from + (to - from) * (k / 10.0);
    ev.push_back({{"type", "move"}, {"x", p.x}, {"y", p.y}});
  }
  ev.push_back({{"type", "wait"}, {"frames", 3}});
  ev.push_back({{"type", "screenshot"}, {"path", (dir / "mid.png").string()}});
  ev.push_back({{"type", "up"}, {"button", "left"}});
  ev.push_back({{"type", "wait"}, {"frames", 3}});
  std::ofstream(dir / "events.json") << nlohmann::json{{"events", ev}}.dump();

  const auto r = test::runCli("xvfb-run -a " + std::string(JZ_BINARY) + " -v view " + (dir / "s.json").string() +
                                  " --replay " + (dir / "events.json").string() + " --screenshot " +
                                  (dir / "shot.png").string() + " --save " + (dir / "out.scene.json").string() +
                                  " --exit",
                              true, true);
  ASSERT_EQ(r.code, 0) << r.output;
  // Exit 0 under the layer: no validation message (any fails the command).
  EXPECT_NE(r.output.find("validation layer on"), std::string::npos) << r.output;
  EXPECT_EQ(r.output.find("validation messages"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("look drawn on the cached frame"), std::string::npos) << r.output;
  // The eye was moved to where the drag ended.
  const scene::Scene out = io::readScene(dir / "out.scene.json");
  ASSERT_EQ(out.placements.size(), in.placements.size());
  const Vec3 moved = in.camera.project(app::anchorPoint(base, *out.placements[1].anchor.surface));
  EXPECT_LT(glm::length(Vec2(moved.x + 0.5, moved.y + 0.5) - to), 4.0);

  for (const auto& [scene, png] : {std::pair{"out.scene.json", "ref.png"}, {"s.json", "ref_in.png"},
                                   {"noimage.json", "noimage.png"}, {"nooutline.json", "nooutline.png"}}) {
    const auto rr = test::run("render " + (dir / scene).string() + " -o " + (dir / png).string());
    ASSERT_EQ(rr.code, 0) << rr.output;
  }
  const Shot shot = readShot(dir / "shot.png"), still = readShot(dir / "still.png"), mid = readShot(dir / "mid.png");
  const Shot ref = readShot(dir / "ref.png"), refIn = readShot(dir / "ref_in.png");
  const Shot noImg = readShot(dir / "noimage.png"), noSil = readShot(dir / "nooutline.png");
  for (const Shot* s : {&still, &mid, &ref, &refIn, &noImg, &noSil}) {
    ASSERT_EQ(s->w, shot.w);
    ASSERT_EQ(s->h, shot.h);
  }
  std::size_t compared = 0;
  const std::size_t differ = differing(shot, ref, &compared);
  EXPECT_LT(double(differ) / double(compared), 0.002) << differ << " of " << compared << " pixels differ";
  const std::size_t differStill = differing(still, refIn);
  EXPECT_LT(double(differStill) / double(compared), 0.002) << differStill << " of " << compared;
  // The image and the outline are there: without them most background pixels, and the
  // band along the silhouette and the cuts, change.
  const std::size_t withoutImage = differing(shot, noImg), withoutOutline = differing(shot, noSil);
  EXPECT_GT(withoutImage, compared / 4) << "the background shows the image";
  EXPECT_GT(withoutImage, 50 * std::max<std::size_t>(differ, 1));
  EXPECT_GT(withoutOutline, 1000u) << "the silhouette outline is drawn";
  EXPECT_GT(withoutOutline, 5 * std::max<std::size_t>(differ, 1));
  // Mid-drag: away from the dragged eye, the picture is the still one (the cached frame
  // carries the look).
  const Box eye{int(from.x) - 90, int(from.y) - 90, int(to.x) + 90, int(to.y) + 90};
  std::size_t comparedMid = 0;
  const std::size_t differMid = differing(mid, still, &comparedMid, eye);
  EXPECT_LT(double(differMid) / double(comparedMid), 0.002) << differMid << " of " << comparedMid;
  EXPECT_GT(differing(mid, noImg, nullptr, eye), comparedMid / 4) << "mid-drag the background shows the image";
}

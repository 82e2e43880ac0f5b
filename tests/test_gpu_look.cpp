// The looks (render/look_settings.h) on lavapipe, checked against the triangle-ID image: on a sheet
// with a round hole the rim outline is a closed ring on the hole's boundary made of the rim
// faces' IDs and the hole shows the background; flat2d draws the paper red without shading
// over a background image that shows through the holes, while the paper look shows the
// inside there; smooth shading has no facet steps; the command line renders every look and
// exports glTF, the shell and cut files. Zero validation messages throughout.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <set>
#include <sys/wait.h>

#include <nlohmann/json.hpp>

#include "annulus.h"
#include "gltf_validator.h"
#include "gpu_fixture.h"
#include "io/mesh_io.h"
#include "io/png.h"
#include "render/look_settings.h"
#include "render/mesh_renderer.h"
#include "render/reverse_projection.h"
#include "scene/place_pattern.h"
#include "soup_meshes.h"
#include "surface/boundary_edges.h"
#include "surface/primitives.h"
#include "surface/topology.h"
#include "test_support.h"
#include "cli_run.h"

namespace jz {
namespace {

using render::Frame;
using render::kBackgroundId;

class GpuLook : public test::GpuTest {};

std::array<int, 3> rgbAt(const Frame& f, std::size_t i) {
  return {f.rgba[4 * i], f.rgba[4 * i + 1], f.rgba[4 * i + 2]};
}

std::array<int, 3> rgb8(const glm::vec3& c) {
  return {int(std::lround(c.x * 255)), int(std::lround(c.y * 255)), int(std::lround(c.z * 255))};
}

bool near(const std::array<int, 3>& a, const std::array<int, 3>& b, int tol = 1) {
  for (int k = 0; k < 3; ++k)
    if (std::abs(a[k] - b[k]) > tol) return false;
  return true;
}

void savePng(const Frame& f, const std::string& name) {
  const auto path = std::filesystem::temp_directory_path() / name;
  io::writePng(path, f.width, f.height, f.rgba);
  std::printf("wrote %s\n", path.c_str());
}

TEST_F(GpuLook, RimOutlineIsAClosedRingOnTheHoleBoundaryAndTheHoleShowsTheBackground) {
  const double inner = 0.3;
  const TriangleSoup sheet = test::annulus(inner, 1.0, 96, 6);
  const Camera cam = [] {
    Camera c;
    c.eye = {0, 0, 4};
    c.width = c.height = 480;
    return c;
  }();
  Look look;
  look.style = LookStyle::Paper;
  render::MeshRenderer renderer(ctx());
  renderer.upload(sheet, render::uploadOptionsFor(look));
  const render::RenderOptions opt = render::renderOptionsFor(look, cam.height);
  ASSERT_TRUE(opt.shading.outline);
  const Frame f = renderer.render(cam, opt);
  savePng(f, "jz-look-annulus-paper.png");

  // The hole's centre and radius in pixels (the sheet faces the camera).
  const Vec3 c = cam.project({0, 0, 0});
  const double rpx = glm::length(Vec2(cam.project({inner, 0, 0})) - Vec2(c));
  const double outerPx = glm::length(Vec2(cam.project({1.0, 0, 0})) - Vec2(c));
  ASSERT_GT(rpx, 40);
  ASSERT_LT(outerPx, 235);  // the whole sheet is in the frame
  std::set<std::uint32_t> innerRimFaces;
  for (const auto& e : surface::boundaryEdges(sheet))
    if (glm::length(sheet.positions[e.a]) < 0.5) innerRimFaces.insert(e.face);
  ASSERT_EQ(innerRimFaces.size(), 96u);

  const auto outline = rgb8(opt.shading.outlineColour), background = rgb8(opt.background);
  const double halfWidth = 0.5 * opt.shading.outlineWidthPx;
  constexpr int kBins = 90;
  std::vector<int> rimInBin(kBins, 0);
  std::vector<char> isRim(f.triangleId.size(), 0);
  int rim = 0, holeChecked = 0, paperChecked = 0;
  for (int row = 0; row < f.height; ++row)
    for (int col = 0; col < f.width; ++col) {
      const std::size_t i = f.index(col, row);
      const double d = glm::length(Vec2(col, row) - Vec2(c));
      const bool rimColour = near(rgbAt(f, i), outline, 2);
      if (d < rpx - halfWidth - 1.5) {  // inside the hole: nothing there
        ++holeChecked;
        EXPECT_EQ(f.triangleId[i], kBackgroundId) << col << "," << row;
        EXPECT_TRUE(near(rgbAt(f, i), background)) << col << "," << row;
      } else if (d > rpx + halfWidth + 1.5 && d < outerPx - halfWidth - 1.5) {  // paper
        ++paperChecked;
        EXPECT_NE(f.triangleId[i], kBackgroundId);
        EXPECT_FALSE(rimColour) << "outline away from any rim at " << col << "," << row;
      } else if (d < 0.5 * (rpx + outerPx) && rimColour) {  // the inner rim
        ++rim;
        isRim[i] = 1;
        EXPECT_LE(std::abs(d - rpx), halfWidth + 1.0) << col << "," << row;
        EXPECT_TRUE(innerRimFaces.count(f.triangleId[i])) << "rim pixel names face " << f.triangleId[i];
        const double a = std::atan2(row - c.y, col - c.x) + std::numbers::pi;
        ++rimInBin[std::min(kBins - 1, int(a / (2 * std::numbers::pi) * kBins))];
      }
    }
  EXPECT_GT(holeChecked, 3000);
  EXPECT_GT(paperChecked, 50000);
  EXPECT_GT(rim, int(2 * std::numbers::pi * rpx));  // at least one pixel per pixel of perimeter
  for (int b = 0; b < kBins; ++b) EXPECT_GT(rimInBin[b], 0) << "gap in the rim at bin " << b;
  // One 8-connected ring.
  std::vector<std::size_t> stack;
  std::size_t reached = 0;
  for (std::size_t i = 0; i < isRim.size() && stack.empty(); ++i)
    if (isRim[i]) stack.push_back(i), isRim[i] = 2;
  while (!stack.empty()) {
    const std::size_t i = stack.back();
    stack.pop_back();
    ++reached;
    const int col = int(i % std::size_t(f.width)), row = int(i / std::size_t(f.width));
    for (int dr = -1; dr <= 1; ++dr)
      for (int dc = -1; dc <= 1; ++dc)
        if (f.contains(col + dc, row + dr) && isRim[f.index(col + dc, row + dr)] == 1) {
          isRim[f.index(col + dc, row + dr)] = 2;
          stack.push_back(f.index(col + dc, row + dr));
        }
  }
  EXPECT_EQ(int(reached), rim) << "the rim is not one connected ring";

  // Without the outline the same frame has no rim colour at all, and the IDs agree wherever
  // the outline was not drawn.
  Look shaded;
  renderer.upload(sheet, render::uploadOptionsFor(shaded));
  const Frame g = renderer.render(cam, render::renderOptionsFor(shaded, cam.height));
  int changed = 0;
  for (std::size_t i = 0; i < g.triangleId.size(); ++i) {
    EXPECT_FALSE(near(rgbAt(g, i), outline, 2));
    if (g.triangleId[i] != f.triangleId[i]) {
      ++changed;
      const int col = int(i % 480), row = int(i / 480);
      const double d = glm::length(Vec2(col, row) - Vec2(c));
      EXPECT_TRUE(std::abs(d - rpx) <= halfWidth + 1.0 || std::abs(d - outerPx) <= halfWidth + 1.0);
    }
  }
  EXPECT_GT(changed, 0);
}

// flat2d with its outline: the silhouette (where the picture meets the background) is drawn
// too, not only the rims of holes: on the annulus both the outer edge and the hole's edge
// are closed rings of the outline colour, exactly where the triangle-ID image changes between
// model and background, and nowhere else.
TEST_F(GpuLook, Flat2dOutlineFollowsTheSilhouetteAndTheHolesInTheTriangleIdImage) {
  const double inner = 0.3;
  const TriangleSoup sheet = test::annulus(inner, 1.0, 96, 6);
  Camera cam;
  cam.eye = {0.2, -0.3, 4};  // slightly oblique: the silhouette is an ellipse, not the mesh's rim
  cam.width = 480;
  cam.height = 360;
  Look look;
  look.style = LookStyle::Flat2d;
  look.outline = true;
  render::MeshRenderer renderer(ctx());
  renderer.upload(sheet, render::uploadOptionsFor(look));
  const render::RenderOptions opt = render::renderOptionsFor(look, cam.height);
  ASSERT_TRUE(opt.silhouetteOutline);
  ASSERT_FALSE(opt.shading.outline);  // the silhouette draws the cuts: no rim lines on top
  const Frame f = renderer.render(cam, opt);
  savePng(f, "jz-look-annulus-flat2d-outline.png");
  Look plain = look;
  plain.outline = false;
  const render::RenderOptions plainOpt = render::renderOptionsFor(plain, cam.height);
  ASSERT_FALSE(plainOpt.silhouetteOutline);
  renderer.upload(sheet, render::uploadOptionsFor(plain));
  const Frame g = renderer.render(cam, plainOpt);
  // The outline is drawn over the picture: the triangle IDs are the same with and without.
  ASSERT_EQ(f.triangleId, g.triangleId);

  const auto outline = rgb8(opt.shading.outlineColour), red = rgb8(opt.shading.front);
  const double reach = 0.5 * opt.shading.outlineWidthPx + 0.5;
  const int r = int(std::ceil(reach)) + 1;
  auto model = [&](int col, int row) { return f.triangleId[f.index(col, row)] != kBackgroundId; };
  const Vec3 c = cam.project({0, 0, 0});
  constexpr int kBins = 72;
  std::vector<int> innerBins(kBins, 0), outerBins(kBins, 0);
  int outlined = 0;
  for (int row = 0; row < f.height; ++row)
    for (int col = 0; col < f.width; ++col) {
      const std::size_t i = f.index(col, row);
      // Distance to the nearest pixel of the other kind, straight from the ID image.
      double nearest = 1e9;
      for (int dr = -r; dr <= r; ++dr)
        for (int dc = -r; dc <= r; ++dc)
          if (f.contains(col + dc, row + dr) && model(col + dc, row + dr) != model(col, row))
            nearest = std::min(nearest, std::sqrt(double(dr * dr + dc * dc)));
      const bool isOutline = near(rgbAt(f, i), outline, 0);
      EXPECT_EQ(isOutline, nearest < reach) << col << "," << row << " (nearest " << nearest << ")";
      EXPECT_FALSE(near(rgbAt(g, i), outline, 2)) << "outline without --outline at " << col << "," << row;
      if (!isOutline) {
        EXPECT_TRUE(near(rgbAt(f, i), rgbAt(g, i), 0)) << "changed away from the outline at " << col << "," << row;
        continue;
      }
      ++outlined;
      if (model(col, row)) {
        EXPECT_TRUE(near(rgbAt(g, i), red)) << col << "," << row;
      }
      // Which ring: the hole's (the paper around it) or the sheet's outer edge.
      const Ray ray = cam.rayThroughPixel(col, row);
      const double t = -ray.origin.z / ray.direction.z;
      const double rad = glm::length(Vec2(ray.origin + t * ray.direction));
      const double a = std::atan2(row - c.y, col - c.x) + std::numbers::pi;
      const int bin = std::min(kBins - 1, int(a / (2 * std::numbers::pi) * kBins));
      if (rad < 0.5 * (inner + 1.0)) ++innerBins[std::size_t(bin)];
      else ++outerBins[std::size_t(bin)];
      EXPECT_TRUE(std::abs(rad - inner) < 0.03 || std::abs(rad - 1.0) < 0.05) << col << "," << row << " at radius " << rad;
    }
  EXPECT_GT(outlined, 500);
  for (int b = 0; b < kBins; ++b) {
    EXPECT_GT(innerBins[std::size_t(b)], 0) << "gap in the hole's outline at bin " << b;
    EXPECT_GT(outerBins[std::size_t(b)], 0) << "gap in the silhouette at bin " << b;
  }
  // "silhouette": false keeps the flat2d picture without any line (its rims then come back as
  // rim lines, since outline is still asked for).
  Look rimsOnly = look;
  rimsOnly.silhouette = false;
  EXPECT_FALSE(render::renderOptionsFor(rimsOnly, cam.height).silhouetteOutline);
  EXPECT_TRUE(render::renderOptionsFor(rimsOnly, cam.height).shading.outline);
}

surface::Mesh sphereWithEye() {
  const surface::Mesh sphere = surface::makeIcosphere(4);
  scene::Placement p;
  p.pattern = "eye1";
  p.scale = 0.7;
  // Face 0 of the icosphere lies towards -x, +y: the camera below looks at it.
  return scene::placePattern(sphere, p, {0, Vec3(1.0 / 3)}, {}).cut.mesh;
}

TEST_F(GpuLook, Flat2dShowsTheBackgroundImageThroughHolesAndPaperLookShowsTheInside) {
  const surface::Mesh cut = sphereWithEye();
  const TriangleSoup soup = cut.toSoup();
  const auto p0 = cut.facePositions(0);
  const Vec3 towards = glm::normalize(p0[0] + p0[1] + p0[2]);
  const Camera cam = Camera::framing(cut.bounds(), towards, 400, 300);
  // A background of two colours, left and right, 8x6 texels: bilinear only near the seam.
  auto bg = std::make_shared<render::BackgroundImage>();
  bg->width = 8;
  bg->height = 6;
  for (int r = 0; r < 6; ++r)
    for (int c = 0; c < 8; ++c)
      for (int v : c < 4 ? std::array<int, 4>{30, 60, 200, 255} : std::array<int, 4>{20, 180, 40, 255})
        bg->rgba.push_back(std::uint8_t(v));

  render::MeshRenderer renderer(ctx());
  Look flat;
  flat.style = LookStyle::Flat2d;
  renderer.upload(soup, render::uploadOptionsFor(flat));
  render::RenderOptions fo = render::renderOptionsFor(flat, cam.height);
  fo.backgroundImage = bg;
  const Frame f = renderer.render(cam, fo);
  savePng(f, "jz-look-sphere-flat2d.png");
  Look paper;
  paper.style = LookStyle::Paper;
  renderer.upload(soup, render::uploadOptionsFor(paper));
  const render::RenderOptions po = render::renderOptionsFor(paper, cam.height);
  const Frame p = renderer.render(cam, po);
  savePng(p, "jz-look-sphere-paper.png");

  const auto red = rgb8(fo.shading.front);
  const double radius = 0.98;  // inside the icosphere's faces everywhere
  int model = 0, throughHole = 0, insideShown = 0;
  for (int row = 0; row < f.height; ++row)
    for (int col = 0; col < f.width; ++col) {
      const std::size_t i = f.index(col, row);
      const Ray ray = cam.rayThroughPixel(col, row);
      // Does the ray meet the sphere well inside its silhouette?
      const double b = glm::dot(ray.direction, ray.origin);
      const double disc = b * b - (glm::dot(ray.origin, ray.origin) - radius * radius);
      if (f.triangleId[i] != kBackgroundId) {
        ++model;
        EXPECT_TRUE(near(rgbAt(f, i), red)) << "flat2d is unshaded paper red at " << col << "," << row;
        continue;
      }
      // Background pixel: the image's colour (away from the seam at the centre column).
      if (std::abs(col - 200) > 30) {
        const std::array<int, 3> expect = col < 200 ? std::array<int, 3>{30, 60, 200}
                                                    : std::array<int, 3>{20, 180, 40};
        EXPECT_TRUE(near(rgbAt(f, i), expect)) << col << "," << row;
      }
      if (disc > 0.05) {
        ++throughHole;
        // The paper look shows the inside there: a back face, darker than paper red.
        EXPECT_NE(p.triangleId[i], kBackgroundId);
        const auto q = rgbAt(p, i);
        if (q[0] <= rgb8(po.shading.back)[0] + 1 || near(q, rgb8(po.shading.outlineColour), 2)) ++insideShown;
      }
    }
  std::printf("flat2d: %d model pixels, %d background pixels inside the sphere's outline\n", model,
              throughHole);
  EXPECT_GT(model, 400 * 300 / 10);
  EXPECT_GT(throughHole, 400);  // the eye's cuts show the background through the sphere
  EXPECT_EQ(insideShown, throughHole);
}

TEST_F(GpuLook, SmoothShadingHasNoFacetStepsOnASphere) {
  const TriangleSoup sphere = test::icosphere(6);
  const Camera cam = Camera::framing(test::bounds(sphere), {0.3, 0.2, 1}, 320, 320);
  render::MeshRenderer renderer(ctx());
  auto maxStep = [&](bool smooth) {
    Look look;
    render::UploadOptions u = render::uploadOptionsFor(look);
    u.normals = smooth;
    renderer.upload(sphere, u);
    render::RenderOptions o = render::renderOptionsFor(look, cam.height);
    const Frame f = renderer.render(cam, o);
    savePng(f, smooth ? "jz-look-sphere-smooth.png" : "jz-look-sphere-flat.png");
    // Largest red difference between horizontal neighbours on different triangles, where
    // the sphere faces the camera (towards the silhouette even smooth colour changes fast).
    auto facing = [&](std::uint32_t t) {
      const auto& tri = sphere.triangles[t];
      const Vec3 n = glm::normalize(Vec3(sphere.positions[tri[0]] + sphere.positions[tri[1]] +
                                         sphere.positions[tri[2]]));
      return glm::dot(n, -cam.forward()) > 0.7;
    };
    int worst = 0;
    for (int row = 0; row < f.height; ++row)
      for (int col = 1; col < f.width; ++col) {
        const std::uint32_t a = f.triangleId[f.index(col, row)], b = f.triangleId[f.index(col - 1, row)];
        if (a == kBackgroundId || b == kBackgroundId || a == b || !facing(a) || !facing(b)) continue;
        worst = std::max(worst, std::abs(int(f.rgba[4 * f.index(col, row)]) - f.rgba[4 * f.index(col - 1, row)]));
      }
    return worst;
  };
  const int flat = maxStep(false), smooth = maxStep(true);
  std::printf("largest step across a triangle edge: flat %d, smooth %d\n", flat, smooth);
  EXPECT_GE(flat, 8);
  EXPECT_LE(smooth, 4);
}

// ---- command line -------------------------------------------------------------------------

using test::CliRun;
using test::run;

TEST(LookCli, ApplyPngTakesTheLookOptionsThatRenderTakes) {
  // `apply --png` takes --look as `render` does (docs/looks.md); its PNG in a look given on
  // the command line is the one `render` draws of the same scene in that look.
  const auto dir = test::freshTempDir("look-apply");
  std::filesystem::copy_file(test::examplePath("cgal_bull.obj"), dir / "bull.obj");
  const nlohmann::json j = {{"mesh", "bull.obj"},
                            {"camera", {{"eye", {0, 0, 2.4}}, {"target", {0, 0, 0}}, {"width", 160}, {"height", 96}}},
                            {"placements", {{{"pattern", "flower"}, {"scale", 0.25}, {"anchor", {{"face", 6951}}}}}}};
  std::ofstream(dir / "s.json") << j.dump();
  const std::string scene = (dir / "s.json").string();
  auto png = [&](const char* name) {
    int w = 0, h = 0;
    return io::readPng(dir / name, &w, &h);
  };
  const CliRun plain = run("apply " + scene + " -o " + (dir / "a.obj").string() + " --png " + (dir / "plain.png").string());
  ASSERT_EQ(plain.code, 0) << plain.output;
  const CliRun paper = run("apply " + scene + " -o " + (dir / "b.obj").string() + " --png " +
                           (dir / "paper.png").string() + " --look paper");
  ASSERT_EQ(paper.code, 0) << paper.output;
  const CliRun rendered = run("render " + scene + " --look paper -o " + (dir / "render-paper.png").string());
  ASSERT_EQ(rendered.code, 0) << rendered.output;
  EXPECT_FALSE(png("paper.png").empty());
  EXPECT_TRUE(png("paper.png") == png("render-paper.png"));
  EXPECT_FALSE(png("paper.png") == png("plain.png"));  // the scene has no look: shaded
  // A negative thickness or crease is refused naming the option (render ignored it silently).
  for (const std::string& bad : {"render " + scene + " --thickness=-1 -o " + (dir / "x.png").string(),
                                "apply " + scene + " --thickness=-1 -o " + (dir / "x.obj").string(),
                                "apply " + scene + " --thickness inf -o " + (dir / "x.obj").string()}) {
    const CliRun r = run(bad);
    EXPECT_EQ(r.code, 2) << r.output;
    EXPECT_NE(r.output.find("--thickness: must be a finite number >= 0"), std::string::npos) << bad << "\n" << r.output;
  }
  const CliRun crease = run("apply " + scene + " -o " + (dir / "x.obj").string() + " --crease=-5");
  EXPECT_EQ(crease.code, 2) << crease.output;
  EXPECT_NE(crease.output.find("--crease: must be in [0, 180]"), std::string::npos) << crease.output;
  // An option that only changes the render, without --png, is refused rather than ignored.
  const CliRun noPng = run("apply " + scene + " -o " + (dir / "x.obj").string() + " --look paper");
  EXPECT_EQ(noPng.code, 2) << noPng.output;
  EXPECT_NE(noPng.output.find("--look: only changes the --png render"), std::string::npos) << noPng.output;
  // A background that cannot be read is named by the option it came from.
  const CliRun bg = run("apply " + scene + " -o " + (dir / "x.obj").string() + " --png " + (dir / "x.png").string() +
                        " --background " + (dir / "none.png").string());
  EXPECT_EQ(bg.code, 2) << bg.output;
  EXPECT_NE(bg.output.find("--background: " + (dir / "none.png").string()), std::string::npos) << bg.output;
  EXPECT_FALSE(std::filesystem::exists(dir / "x.png"));
  EXPECT_FALSE(std::filesystem::exists(dir / "x.obj"));
}

TEST(LookCli, CowRendersInEveryLookAndExports) {
  const auto dir = test::freshTempDir("look-cli");
  const std::string scene = test::examplePath("cow_paper.scene.json").string();
  for (const char* look : {"paper", "flat2d", "shaded"}) {
    const auto png = dir / (std::string("cow-") + look + ".png");
    const CliRun r = run("render " + scene + " --look " + look + " -o " + png.string());
    ASSERT_EQ(r.code, 0) << r.output;
    int w = 0, h = 0;
    const auto rgba = io::readPng(png, &w, &h);
    EXPECT_EQ(w, 1280);
    std::printf("wrote %s\n", png.c_str());
  }
  // The scene's own look (flat2d over its background, read with the scene) is what
  // --look flat2d draws, and not the paper look.
  ASSERT_EQ(run("render " + scene + " -o " + (dir / "cow-scene.png").string()).code, 0);
  {
    int w = 0, h = 0;
    const auto own = io::readPng(dir / "cow-scene.png", &w, &h);
    EXPECT_TRUE(own == io::readPng(dir / "cow-flat2d.png", &w, &h));
    EXPECT_FALSE(own == io::readPng(dir / "cow-paper.png", &w, &h));
  }
  const CliRun thick = run("render " + scene + " --look paper --thickness 0.01 -o " +
                           (dir / "cow-thick.png").string());
  ASSERT_EQ(thick.code, 0) << thick.output;

  const CliRun a = run("apply " + scene + " -o " + (dir / "cow.glb").string() + " --svg " +
                       (dir / "svg").string() + " --svg-scale 100");
  ASSERT_EQ(a.code, 0) << a.output;
  const CliRun b = run("apply " + scene + " -o " + (dir / "cow-shell.gltf").string() +
                       " --thickness 0.005");
  ASSERT_EQ(b.code, 0) << b.output;
  // The scene look's thickness is what apply writes unless --thickness says otherwise: a
  // closed shell (every hole walled) instead of the open cut surface.
  {
    const auto sdir = dir / "shell";
    std::filesystem::create_directories(sdir);
    std::filesystem::copy_file(test::examplePath("cgal_bull.obj"), sdir / "bull.obj");
    nlohmann::json j = {{"mesh", "bull.obj"},
                        {"camera", {{"eye", {0, 0, 2.4}}, {"target", {0, 0, 0}}, {"width", 320}, {"height", 180}}},
                        {"placements", {{{"pattern", "flower"}, {"scale", 0.25}, {"anchor", {{"face", 6951}}}}}},
                        {"look", {{"style", "paper"}, {"thickness", 0.004}}}};
    std::ofstream(sdir / "s.json") << j.dump();
    const CliRun shell = run("apply " + (sdir / "s.json").string() + " -o " + (sdir / "shell.obj").string());
    ASSERT_EQ(shell.code, 0) << shell.output;
    const CliRun surface = run("apply " + (sdir / "s.json").string() + " -o " + (sdir / "surface.obj").string() +
                               " --thickness 0");
    ASSERT_EQ(surface.code, 0) << surface.output;
    const auto topoShell = surface::analyzeTopology(io::readMesh(sdir / "shell.obj"));
    const auto topoSurface = surface::analyzeTopology(io::readMesh(sdir / "surface.obj"));
    EXPECT_GT(topoSurface.boundaryLoops, 0u);  // the flower's holes
    EXPECT_EQ(topoShell.boundaryLoops, 0u);    // walled
    EXPECT_GT(io::readMesh(sdir / "shell.obj").faceCount(), 2 * io::readMesh(sdir / "surface.obj").faceCount());
  }
  std::size_t svgs = 0;
  for (const auto& e : std::filesystem::directory_iterator(dir / "svg")) svgs += e.path().extension() == ".svg";
  EXPECT_EQ(svgs, 3u);  // one per placement: the eye, the mouth, the flank rosette

  const CliRun bad = run("render " + scene + " --look watercolour -o " + (dir / "x.png").string());
  EXPECT_EQ(bad.code, 2);
  EXPECT_NE(bad.output.find("--look"), std::string::npos) << bad.output;
  const CliRun badExt = run("apply " + scene + " -o " + (dir / "x.fbx").string());
  EXPECT_EQ(badExt.code, 2);

  const test::ValidatorRun v = test::validateGltf({dir / "cow.glb", dir / "cow-shell.gltf"});
  if (!v.available) GTEST_SKIP() << "glTF validator unavailable: " << v.why;
  EXPECT_EQ(v.status, 0) << v.output;
  std::printf("%s", v.output.c_str());
}

}  // namespace
}  // namespace jz

// Offscreen mesh pass on lavapipe: the depth and triangle-ID buffers unproject onto the
// surface, the image has the right orientation and two-sided shading, zero validation messages.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>

#include "gpu_fixture.h"
#include "io/png.h"
#include "render/mesh_renderer.h"
#include "render/reverse_projection.h"
#include "soup_meshes.h"
#include "surface/triangle_geometry.h"
#include "test_support.h"

namespace jz {
namespace {

using render::Frame;
using render::kBackgroundId;

class GpuRender : public test::GpuTest {};

Vec3 corner(const TriangleSoup& s, std::uint32_t f, int k) {
  return Vec3(s.positions[s.triangles[f][k]]);
}

double distanceToFace(const TriangleSoup& s, std::uint32_t f, const Vec3& p) {
  return surface::pointTriangleDistance(p, corner(s, f, 0), corner(s, f, 1), corner(s, f, 2));
}

std::array<int, 3> rgbAt(const Frame& f, int col, int row) {
  const std::size_t i = f.index(col, row) * 4;
  return {f.rgba[i], f.rgba[i + 1], f.rgba[i + 2]};
}

// For looking at the renders: tests compare renders with a tolerance, and people look at them.
void savePng(const Frame& f, const std::string& name) {
  const auto path = std::filesystem::temp_directory_path() / name;
  io::writePng(path, f.width, f.height, f.rgba);
  std::printf("wrote %s\n", path.c_str());
}

void saveIdPng(const Frame& f, const std::string& name) {
  std::vector<std::uint8_t> rgba(f.triangleId.size() * 4, 255);
  for (std::size_t i = 0; i < f.triangleId.size(); ++i) {
    const std::uint32_t id = f.triangleId[i];
    const std::uint32_t h = id == kBackgroundId ? 0xFFFFFFu : (id + 1) * 2654435761u;
    rgba[4 * i] = std::uint8_t(h), rgba[4 * i + 1] = std::uint8_t(h >> 8);
    rgba[4 * i + 2] = std::uint8_t(h >> 16);
  }
  io::writePng(std::filesystem::temp_directory_path() / name, f.width, f.height, rgba);
}

TEST_F(GpuRender, DepthAndIdUnprojectOntoTheirTriangle) {
  for (const char* name : {"npm_bunny.obj", "icosphere"}) {
    SCOPED_TRACE(name);
    const TriangleSoup soup = std::string(name) == "icosphere"
                                  ? test::icosphere(12)
                                  : test::loadObjSoup(test::dataPath(name));
    const Box3 box = test::bounds(soup);
    const Camera cam = Camera::framing(box, {0.4, 0.3, 1.0}, 400, 300);
    render::MeshRenderer renderer(ctx());
    renderer.upload(soup);
    const Frame frame = renderer.render(cam);
    ASSERT_EQ(frame.width, 400);
    ASSERT_EQ(frame.height, 300);
    ASSERT_EQ(frame.depth.size(), 400u * 300u);

    int covered = 0;
    double worst = 0;
    for (int row = 0; row < frame.height; ++row)
      for (int col = 0; col < frame.width; ++col) {
        const auto pick = render::pickPixel(frame, cam, col, row);
        const std::size_t i = frame.index(col, row);
        if (!pick) {
          EXPECT_EQ(frame.triangleId[i], kBackgroundId);
          continue;
        }
        ASSERT_LT(pick->triangle, soup.faceCount());
        EXPECT_LT(pick->depth, 1.0);
        ++covered;
        worst = std::max(worst, distanceToFace(soup, pick->triangle, pick->world));
      }
    std::printf("%s: %d covered pixels, worst distance to own triangle %.3g (diag %.3g)\n",
                name, covered, worst, box.diagonal());
    EXPECT_GT(covered, 400 * 300 / 10);  // the framed mesh fills a good part of the frame
    EXPECT_LT(covered, 400 * 300);
    EXPECT_LT(worst, 1e-4 * box.diagonal());
    savePng(frame, std::string("jz-gpu-") + name + ".png");
    saveIdPng(frame, std::string("jz-gpu-") + name + "-id.png");
  }
}

TEST_F(GpuRender, BackgroundIsNulloptAndPaperIsRed) {
  const TriangleSoup soup = test::loadObjSoup(test::dataPath("npm_bunny.obj"));
  const Camera cam = Camera::framing(test::bounds(soup), {0, 0, 1}, 320, 240);
  render::MeshRenderer renderer(ctx());
  renderer.upload(soup);
  render::RenderOptions options;
  const Frame frame = renderer.render(cam, options);

  // The framing leaves the corners empty.
  for (auto [c, r] : {std::pair{0, 0}, {319, 0}, {0, 239}, {319, 239}}) {
    EXPECT_FALSE(render::pickPixel(frame, cam, c, r).has_value());
    const auto rgb = rgbAt(frame, c, r);
    for (int k = 0; k < 3; ++k) EXPECT_NEAR(rgb[k], std::lround(options.background[k] * 255), 1);
    EXPECT_EQ(frame.depth[frame.index(c, r)], 1.0f);
  }
  EXPECT_FALSE(render::pickPixel(frame, cam, -1, 5).has_value());
  EXPECT_FALSE(render::pickPixel(frame, cam, 320, 5).has_value());

  int red = 0, background = 0;
  for (int r = 0; r < frame.height; ++r)
    for (int c = 0; c < frame.width; ++c) {
      const auto rgb = rgbAt(frame, c, r);
      const bool onMesh = frame.triangleId[frame.index(c, r)] != kBackgroundId;
      if (onMesh && rgb[0] > rgb[1] + 40 && rgb[0] > rgb[2] + 20) ++red;
      if (!onMesh) ++background;
    }
  EXPECT_GT(red, 2000);
  EXPECT_GT(background, 2000);
  // Without the depth and ID buffers there is nothing to pick against.
  render::RenderOptions colorOnly;
  colorOnly.parts = {true, false, false};
  const Frame c = renderer.render(cam, colorOnly);
  EXPECT_EQ(c.rgba, frame.rgba);
  EXPECT_THROW(render::pickPixel(c, cam, 10, 10), Error);
}

// One counter-clockwise triangle (seen from +z) in the upper left of the world's xy plane.
TriangleSoup upperLeftTriangle() {
  TriangleSoup s;
  s.positions = {{-0.9f, 0.1f, 0.0f}, {-0.1f, 0.1f, 0.0f}, {-0.5f, 0.9f, 0.0f}};
  s.triangles = {{0, 1, 2}};
  return s;
}

Camera lookAtOrigin(const Vec3& eye) {
  Camera cam;
  cam.eye = eye;
  cam.target = {0, 0, 0};
  cam.up = {0, 1, 0};
  cam.width = 200;
  cam.height = 200;
  cam.fovYDeg = 60;
  cam.nearPlane = 0.1;
  cam.farPlane = 10;
  return cam;
}

// Bounding box of the covered pixels: {minCol, minRow, maxCol, maxRow}.
std::array<int, 4> coveredBox(const Frame& f) {
  std::array<int, 4> b{f.width, f.height, -1, -1};
  for (int r = 0; r < f.height; ++r)
    for (int c = 0; c < f.width; ++c)
      if (f.triangleId[f.index(c, r)] != kBackgroundId)
        b = {std::min(b[0], c), std::min(b[1], r), std::max(b[2], c), std::max(b[3], r)};
  return b;
}

TEST_F(GpuRender, ImageUpIsModelUpAndNotMirrored) {
  render::MeshRenderer renderer(ctx());
  renderer.upload(upperLeftTriangle());
  // From +z, world x is to the right: the triangle is in the upper-left quadrant...
  const Camera front = lookAtOrigin({0, 0, 2});
  const auto a = coveredBox(renderer.render(front));
  ASSERT_GE(a[2], 0) << "nothing rendered";
  EXPECT_LT(a[2], 100);  // max col left of centre
  EXPECT_LT(a[3], 100);  // max row above centre
  // ...its apex (y = 0.9) is the topmost row, where it projects.
  const Vec3 apex = front.project({-0.5, 0.9, 0.0});
  EXPECT_NEAR(a[1], apex.y, 1.0);
  EXPECT_NEAR(0.5 * (a[0] + a[2]), apex.x, 1.0);
  // ...from -z, world x points left on screen: upper-right quadrant.
  const auto b = coveredBox(renderer.render(lookAtOrigin({0, 0, -2})));
  ASSERT_GE(b[2], 0);
  EXPECT_GT(b[0], 100);
  EXPECT_LT(b[3], 100);
}

TEST_F(GpuRender, FrontAndBackFacesAreShadedDifferently) {
  render::MeshRenderer renderer(ctx());
  renderer.upload(upperLeftTriangle());
  // The light follows the camera, so both views see the same lighting; only the side differs.
  Camera f = lookAtOrigin({-0.5, 0.4, 2}), b = lookAtOrigin({-0.5, 0.4, -2});
  f.target = b.target = {-0.5, 0.4, 0};  // the centre pixel is inside the triangle
  const Frame ff = renderer.render(f), fb = renderer.render(b);
  savePng(ff, "jz-gpu-triangle-front.png");
  savePng(fb, "jz-gpu-triangle-back.png");
  ASSERT_EQ(ff.triangleId[ff.index(100, 100)], 0u);
  ASSERT_EQ(fb.triangleId[fb.index(100, 100)], 0u);
  const auto cf = rgbAt(ff, 100, 100), cb = rgbAt(fb, 100, 100);
  std::printf("front %d %d %d, back %d %d %d\n", cf[0], cf[1], cf[2], cb[0], cb[1], cb[2]);
  for (const auto& c : {cf, cb}) {
    EXPECT_GT(c[0], c[1] + 30);  // both are red paper
    EXPECT_GT(c[0], c[2] + 20);
  }
  EXPECT_GT(cf[0], cb[0] + 30);  // the front is the brighter red
}

TEST_F(GpuRender, HolesShowTheInsideInTheBackColour) {
  // A mesh with cut holes: through them one sees back faces (the inside of the paper).
  const TriangleSoup soup = test::loadObjSoup(test::dataPath("cgal_elephant-with-holes.obj"));
  render::MeshRenderer renderer(ctx());
  renderer.upload(soup);
  const Camera cam = Camera::framing(test::bounds(soup), {1.0, 0.3, 0.6}, 480, 360);
  render::RenderOptions options;
  const Frame frame = renderer.render(cam, options);
  savePng(frame, "jz-gpu-elephant-with-holes.png");
  // Which side each pixel shows, from the geometry alone (counter-clockwise = front).
  const int backMaxRed = int(std::lround(options.shading.back.x * 255));
  int front = 0, back = 0, brightFront = 0, backTooBright = 0;
  for (int r = 0; r < frame.height; ++r)
    for (int c = 0; c < frame.width; ++c) {
      const auto pick = render::pickPixel(frame, cam, c, r);
      if (!pick) continue;
      const Vec3 n = glm::cross(corner(soup, pick->triangle, 1) - corner(soup, pick->triangle, 0),
                                corner(soup, pick->triangle, 2) - corner(soup, pick->triangle, 0));
      const int red = rgbAt(frame, c, r)[0];
      if (glm::dot(n, cam.eye - pick->world) < 0) {
        ++back;
        if (red > backMaxRed + 1) ++backTooBright;  // lighting only darkens the base colour
      } else {
        ++front;
        if (red > backMaxRed + 10) ++brightFront;
      }
    }
  std::printf("front pixels %d (%d brighter than any back pixel can be), back pixels %d\n",
              front, brightFront, back);
  EXPECT_GT(front, 480 * 360 / 20);
  EXPECT_GT(back, 100);
  EXPECT_EQ(backTooBright, 0);
  EXPECT_GT(brightFront, front / 4);
}

TEST_F(GpuRender, ResizingAndEmptyMeshes) {
  render::MeshRenderer renderer(ctx());
  Camera cam = lookAtOrigin({0, 0, 2});
  const Frame empty = renderer.render(cam);  // nothing uploaded: background only
  EXPECT_TRUE(std::all_of(empty.triangleId.begin(), empty.triangleId.end(),
                          [](std::uint32_t id) { return id == kBackgroundId; }));
  renderer.upload(upperLeftTriangle());
  cam.width = 64;
  cam.height = 48;
  const Frame small = renderer.render(cam);
  EXPECT_EQ(small.width, 64);
  EXPECT_EQ(small.rgba.size(), 64u * 48u * 4u);
  cam.width = 0;
  EXPECT_THROW(renderer.render(cam), Error);
}

}  // namespace
}  // namespace jz

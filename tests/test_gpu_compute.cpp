// Compute kernels against their CPU twins on lavapipe: picking (and the render's ID buffer)
// and point-to-face distances; zero validation messages.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <random>

#include "gpu/buffer.h"
#include "gpu/compute_policy.h"
#include "gpu/gpu_face_distance.h"
#include "gpu/gpu_picker.h"
#include "gpu_fixture.h"
#include "render/mesh_renderer.h"
#include "soup_meshes.h"
#include "surface/face_distance.h"
#include "surface/ray_pick.h"
#include "test_support.h"

namespace jz {
namespace {

class GpuCompute : public test::GpuTest {
 protected:
  struct Case {
    std::string name;
    TriangleSoup soup;
  };
  static std::vector<Case> cases() {
    return {{"npm_bunny", test::loadObjSoup(test::dataPath("npm_bunny.obj"))},
            {"elephant-with-holes",
             test::loadObjSoup(test::dataPath("cgal_elephant-with-holes.obj"))},
            {"icosphere", test::icosphere(16)}};
  }
};

bool shareVertex(const TriangleSoup& s, std::uint32_t a, std::uint32_t b) {
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      if (s.triangles[a][i] == s.triangles[b][j]) return true;
  return false;
}

TEST_F(GpuCompute, PickingMatchesTheCpuTwin) {
  for (const auto& [name, soup] : cases()) {
    SCOPED_TRACE(name);
    const Box3 box = test::bounds(soup);
    gpu::GpuPicker picker(ctx(), soup);
    int hits = 0, misses = 0, ties = 0, total = 0;
    // Rays through a 24 x 16 grid over the middle of a framing view (where the mesh is, with
    // gaps around and between its parts) and from a second side.
    for (const Vec3 dir : {Vec3(0.3, 0.2, 1.0), Vec3(-1.0, 0.5, -0.2)}) {
      const Camera cam = Camera::framing(box, dir, 640, 480);
      for (int gy = 0; gy < 16; ++gy)
        for (int gx = 0; gx < 24; ++gx) {
          const Ray ray = cam.rayThroughPixel(150 + gx * 14.3, 100 + gy * 18.7);
          const auto cpu = surface::pickRay(soup, ray);
          const auto gpu = picker.pick(ray);
          ++total;
          ASSERT_EQ(cpu.has_value(), gpu.has_value()) << "ray " << total;
          if (!cpu) {
            ++misses;
            continue;
          }
          ++hits;
          EXPECT_NEAR(gpu->t, cpu->t, 1e-4 * cpu->t);
          EXPECT_LT(glm::length(gpu->point - cpu->point), 1e-4 * box.diagonal());
          if (gpu->triangle != cpu->triangle) {
            // Only a ray through a shared edge or vertex may go either way in float.
            EXPECT_TRUE(shareVertex(soup, gpu->triangle, cpu->triangle));
            ++ties;
          }
        }
    }
    std::printf("%s: %d rays, %d hits, %d misses, %d edge ties\n", name.c_str(), total, hits,
                misses, ties);
    EXPECT_GT(hits, 100);
    EXPECT_GT(misses, 20);
    EXPECT_LE(ties, hits / 100);
  }
}

TEST_F(GpuCompute, PickingAgreesWithTheTriangleIdBuffer) {
  const TriangleSoup soup = test::loadObjSoup(test::dataPath("npm_bunny.obj"));
  const Camera cam = Camera::framing(test::bounds(soup), {0.5, 0.2, 1.0}, 320, 240);
  render::MeshRenderer renderer(ctx());
  renderer.upload(soup);
  const render::Frame frame = renderer.render(cam);
  gpu::GpuPicker picker(ctx(), soup);
  auto idAt = [&](int c, int r) { return frame.triangleId[frame.index(c, r)]; };
  int tested = 0, agree = 0;
  for (int r = 1; r + 1 < frame.height; r += 3)
    for (int c = 1; c + 1 < frame.width; c += 3) {
      bool silhouette = false;  // a 3x3 neighbourhood touching the background
      for (int dr = -1; dr <= 1; ++dr)
        for (int dc = -1; dc <= 1; ++dc)
          silhouette |= idAt(c + dc, r + dr) == render::kBackgroundId;
      if (silhouette) continue;
      const auto hit = picker.pick(cam.rayThroughPixel(c, r));
      ++tested;
      if (hit && hit->triangle == idAt(c, r)) ++agree;
    }
  std::printf("%d pixels off the silhouette, %d agree\n", tested, agree);
  EXPECT_GT(tested, 1000);
  EXPECT_GT(agree, 0.99 * tested);
}

TEST_F(GpuCompute, FaceDistancesMatchTheCpuTwin) {
  std::mt19937 rng(7);
  for (const auto& [name, soup] : cases()) {
    SCOPED_TRACE(name);
    const Box3 box = test::bounds(soup);
    const double diag = box.diagonal();
    gpu::GpuFaceDistance kernel(ctx(), soup);
    const Vec3 v0(soup.positions[0]);
    std::vector<Vec3> points = {
        box.center(),                                       // inside
        v0 + 0.01 * diag * glm::normalize(v0 - box.center()),  // just off the surface
        box.center() + Vec3(9.0, -4.0, 3.0) * diag,         // far
        box.hi + Vec3(0.1 * diag)};                         // outside a corner
    std::uniform_real_distribution<double> u(-0.6, 0.6);
    for (int k = 0; k < 4; ++k)
      points.push_back(box.center() + (box.hi - box.lo) * Vec3(u(rng), u(rng), u(rng)) * 2.0);
    for (const Vec3& p : points) {
      const std::vector<float> cpu = surface::faceDistances(soup, p);
      const std::vector<float> gpu = kernel.distances(p);
      ASSERT_EQ(cpu.size(), soup.faceCount());
      ASSERT_EQ(gpu.size(), cpu.size());
      double worst = 0;
      for (std::size_t f = 0; f < cpu.size(); ++f)
        worst = std::max(worst, std::abs(double(gpu[f]) - double(cpu[f])));
      EXPECT_LT(worst, 1e-5 * diag) << "point " << p.x << " " << p.y << " " << p.z;
      // The nearest face is a real answer, not all zeros.
      EXPECT_GT(*std::max_element(cpu.begin(), cpu.end()), 0.0f);
    }
  }
}

TEST_F(GpuCompute, EmptyMeshesAndPolicy) {
  const TriangleSoup empty;
  gpu::GpuPicker picker(ctx(), empty);
  EXPECT_FALSE(picker.pick({{0, 0, 5}, {0, 0, -1}}).has_value());
  gpu::GpuFaceDistance distances(ctx(), empty);
  EXPECT_TRUE(distances.distances({0, 0, 0}).empty());
  EXPECT_EQ(gpu::chooseComputePath(nullptr), gpu::ComputePath::Cpu);
  EXPECT_EQ(gpu::chooseComputePath(&ctx()),
            ctx().isCpuDevice() ? gpu::ComputePath::Cpu : gpu::ComputePath::Gpu);
}

TEST_F(GpuCompute, StagedUploadsArriveIntact) {
  // The path a discrete GPU takes for device-local buffers (lavapipe maps them directly).
  std::vector<std::uint32_t> data(5000);
  for (std::size_t i = 0; i < data.size(); ++i) data[i] = std::uint32_t(i * 2654435761u);
  gpu::Buffer buffer(ctx(), data.size() * 4, VK_BUFFER_USAGE_STORAGE_BUFFER_BIT,
                     gpu::MemoryUse::DeviceLocal);
  buffer.writeStaged(data.data(), data.size() * 4);
  buffer.writeStaged(data.data(), 400, 4000);  // a range at an offset
  std::copy(data.begin(), data.begin() + 100, data.begin() + 1000);
  if (!buffer.hostVisible()) GTEST_SKIP() << "device-local memory is not mappable here";
  std::vector<std::uint32_t> back(data.size());
  buffer.read(back.data(), back.size() * 4);
  EXPECT_EQ(back, data);
  gpu::Buffer readback(ctx(), 16, VK_BUFFER_USAGE_STORAGE_BUFFER_BIT, gpu::MemoryUse::Readback);
  EXPECT_THROW(readback.writeStaged(data.data(), 16), Error);  // no TRANSFER_DST usage
}

}  // namespace
}  // namespace jz

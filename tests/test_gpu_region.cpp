// Region growth fed by the GPU distance kernel (compute/face_distance.comp) gives the same
// regions and the same cut as the CPU twin; zero validation messages.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "gpu/context.h"
#include "gpu/gpu_face_distance.h"
#include "io/mesh_io.h"
#include "mesh_checks.h"
#include "scene/recompute.h"
#include "surface/primitives.h"
#include "surface/region.h"
#include "surface/triangle_geometry.h"
#include "test_support.h"

using namespace jz;

namespace {

gpu::Context& context() {
  static gpu::Context ctx(gpu::ContextOptions{.validation = true});
  return ctx;
}

}  // namespace

TEST(GpuRegion, GpuDistancesGrowTheSameRegions) {
  for (const char* file : {"npm_bunny.obj", "cgal_cow.obj"}) {
    const surface::Mesh m = io::readMesh(test::dataPath(file));
    gpu::GpuFaceDistance kernel(context(), m.toSoup());
    const double diag = m.bounds().diagonal();
    for (surface::FaceId seed : {7, 1234, 3000}) {
      const auto p = m.facePositions(seed);
      const Vec3 c = (p[0] + p[1] + p[2]) / 3.0;
      const std::vector<float> d = kernel.distances(c);
      ASSERT_EQ(d.size(), m.faceCount());
      for (double T : {0.03 * diag, 0.1 * diag}) {
        const surface::Region cpu = surface::growCircularRegion(m, seed, c, T);
        const surface::Region gpu = surface::growCircularRegion(
            m, seed, c, T, [&](surface::FaceId f) { return double(d[f]); });
        auto a = cpu.faces, b = gpu.faces;
        std::sort(a.begin(), a.end());
        std::sort(b.begin(), b.end());
        // Float distances may only disagree for faces within float precision of T.
        std::vector<surface::FaceId> diff;
        std::set_symmetric_difference(a.begin(), a.end(), b.begin(), b.end(), std::back_inserter(diff));
        for (surface::FaceId f : diff) {
          const auto q = m.facePositions(f);
          EXPECT_NEAR(surface::pointTriangleDistance(c, q[0], q[1], q[2]), T, 1e-5 * diag) << file;
        }
        EXPECT_GT(a.size(), 1u);
      }
    }
  }
  EXPECT_EQ(context().validationMessageCount(), 0u);
}

TEST(GpuRegion, RecomputeWithGpuDistancesCutsTheSameMesh) {
  const surface::Mesh m = io::readMesh(test::dataPath("npm_bunny.obj"));
  scene::Scene s;
  s.camera = Camera::framing(m.bounds(), {0, 0, 1}, 640, 480);
  scene::Placement p;
  p.pattern = "eye1";
  p.scale = 0.1 * m.bounds().diagonal();
  s.placements = {p};
  const std::vector<scene::SurfaceAnchor> anchors{{1500, Vec3(0.2, 0.5, 0.3)}};
  const scene::RecomputeResult cpu = scene::recompute(m, s, anchors);
  scene::RecomputeOptions opt;
  opt.distanceField = [](const surface::Mesh& mesh, const Vec3& c) -> surface::FaceDistanceFn {
    auto kernel = std::make_shared<gpu::GpuFaceDistance>(context(), mesh.toSoup());
    auto d = std::make_shared<std::vector<float>>(kernel->distances(c));
    return [d](surface::FaceId f) { return double((*d)[f]); };
  };
  const scene::RecomputeResult gpu = scene::recompute(m, s, anchors, opt);
  EXPECT_EQ(gpu.reports[0].regionFaces, cpu.reports[0].regionFaces);
  EXPECT_TRUE(test::faceKeys(gpu.mesh) == test::faceKeys(cpu.mesh));
  EXPECT_EQ(context().validationMessageCount(), 0u);
}

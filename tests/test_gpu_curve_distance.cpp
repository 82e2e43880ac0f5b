// The curve distance kernel (compute/curve_distance.comp) against its CPU twin
// (surface/curve_distance.h) on lavapipe: same distances to float precision, for a curve on
// the surface (a strip's central line), one through the air, and a single point; zero
// validation messages.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <set>

#include "gpu/compute_policy.h"
#include "gpu/gpu_curve_distance.h"
#include "gpu_fixture.h"
#include "surface/curve_distance.h"
#include "surface/face_distance.h"
#include "surface/primitives.h"
#include "surface/strip_region.h"
#include "surface/surface_curve.h"

using namespace jz;

class GpuCurveDistanceTest : public test::GpuTest {};

TEST_F(GpuCurveDistanceTest, MatchesTheCpuTwin) {
  const surface::Mesh sphere = surface::makeIcosphere(5);
  const TriangleSoup soup = sphere.toSoup();
  const double diag = sphere.bounds().diagonal();
  gpu::GpuCurveDistance kernel(ctx(), soup);
  // A curve on the surface, as a resolved stroke: control points on three faces.
  std::vector<surface::SurfacePoint> ctrl;
  for (surface::FaceId f : {10, 200, 450}) ctrl.push_back({f, Vec3(0.2, 0.3, 0.5), Vec3(0)});
  const std::vector<Vec3> onSurface = surface::curvePositions(surface::sampleSurfaceCurve(sphere, ctrl, false));
  const std::vector<Vec3> throughAir = {{-2, 0.1, 0.2}, {0.3, -0.2, 0.1}, {1.5, 1.5, -0.4}};
  const std::vector<Vec3> point = {{0.2, 0.9, 0.1}};
  for (const auto* curve : {&onSurface, &throughAir, &point}) {
    const std::vector<float> cpu = surface::faceCurveDistances(soup, *curve);
    const std::vector<float> gpu = kernel.distances(*curve);
    ASSERT_EQ(gpu.size(), cpu.size());
    double worst = 0;
    std::size_t zeros = 0;
    for (std::size_t f = 0; f < cpu.size(); ++f) {
      worst = std::max(worst, std::abs(double(gpu[f]) - double(cpu[f])));
      zeros += cpu[f] == 0.0f;
    }
    EXPECT_LT(worst, 1e-5 * diag) << curve->size() << " points";
    EXPECT_GT(*std::max_element(cpu.begin(), cpu.end()), 0.5f);  // a real field, not zeros
    if (curve == &throughAir) {
      EXPECT_GT(zeros, 0u) << "segments through the sphere pierce faces";
    }
  }
  // One point: the point distance kernel's twin.
  const std::vector<float> single = surface::faceCurveDistances(soup, point);
  const std::vector<float> ref = surface::faceDistances(soup, point[0]);
  for (std::size_t f = 0; f < ref.size(); ++f) EXPECT_FLOAT_EQ(single[f], ref[f]);
  // The kernel's field grows the same strip as the CPU's piecewise distances (faces whose
  // float distance is within rounding of w/2 are measured again in double).
  const surface::SurfaceCurve line = surface::sampleSurfaceCurve(sphere, ctrl, false);
  const std::vector<float> field = kernel.distances(surface::curvePositions(line));
  const double w = 0.2;
  const auto viaGpu = surface::growStripRegion(sphere, line, w, surface::RegionDistance::Euclidean, nullptr,
                                               [&](surface::FaceId f) { return double(field[std::size_t(f)]); });
  const auto viaCpu = surface::growStripRegion(sphere, line, w);
  std::set<surface::FaceId> a(viaGpu.region.faces.begin(), viaGpu.region.faces.end());
  std::set<surface::FaceId> b(viaCpu.region.faces.begin(), viaCpu.region.faces.end());
  std::size_t differ = 0;
  for (surface::FaceId f : a) differ += !b.count(f);
  for (surface::FaceId f : b) differ += !a.count(f);
  EXPECT_EQ(differ, 0u);
  EXPECT_GT(b.size(), 100u);
  EXPECT_EQ(gpu::chooseComputePath(&ctx()),
            ctx().isCpuDevice() ? gpu::ComputePath::Cpu : gpu::ComputePath::Gpu);
}

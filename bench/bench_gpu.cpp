// GPU module benchmarks on whatever Vulkan device is found (lavapipe here): the mesh pass at
// 1280x720 with colour + depth + triangle ID and readback, and each compute kernel against its
// CPU twin, on icospheres of about 10k, 100k and 1M faces (and a shared mesh when present).
// Timing is the CPU clock around the whole call (record, submit, fence, readback): compute
// timestamp queries report nonsense on lavapipe. Every GPU object is built and used once before
// timing, because lavapipe compiles shaders at the first draw/dispatch.
#include <benchmark/benchmark.h>

#include <cmath>
#include <map>
#include <memory>

#include "bench_meshes.h"
#include "gpu/context.h"
#include "gpu/gpu_curve_distance.h"
#include "gpu/gpu_face_distance.h"
#include "gpu/gpu_picker.h"
#include "render/mesh_renderer.h"
#include "surface/curve_distance.h"
#include "surface/face_distance.h"
#include "surface/ray_pick.h"

namespace {

using namespace jz;

gpu::Context& context() {
  static gpu::Context ctx;
  return ctx;
}

// A mesh with its camera and warmed-up GPU objects, built once per size (benchmark calls each
// function several times while it settles the iteration count).
struct Scene {
  TriangleSoup soup;
  Camera camera;
  Ray ray;       // through the centre pixel: a hit
  Vec3 query;    // a point beside the surface
  std::unique_ptr<render::MeshRenderer> renderer;
  std::unique_ptr<gpu::GpuPicker> picker;
  std::unique_ptr<gpu::GpuFaceDistance> distance;
  std::vector<Vec3> curve;  // a strip's central line: 200 points along an arc on the sphere
  std::unique_ptr<gpu::GpuCurveDistance> curveDistance;
};

Scene& scene(std::size_t faces) {
  static std::map<std::size_t, std::unique_ptr<Scene>> cache;
  auto& s = cache[faces];
  if (!s) {
    s = std::make_unique<Scene>();
    s->soup = bench::icosphere(faces);
    Box3 box;
    for (const auto& p : s->soup.positions) box.extend(Vec3(p));
    s->camera = Camera::framing(box, {0.3, 0.4, 1.0}, 1280, 720);
    s->ray = s->camera.rayThroughPixel(640, 360);
    s->query = box.center() + Vec3(0.3, 0.8, 0.6);
    auto& ctx = context();
    s->renderer = std::make_unique<render::MeshRenderer>(ctx);
    s->renderer->upload(s->soup);
    s->renderer->render(s->camera);
    s->picker = std::make_unique<gpu::GpuPicker>(ctx, s->soup);
    s->picker->pick(s->ray);
    s->distance = std::make_unique<gpu::GpuFaceDistance>(ctx, s->soup);
    s->distance->distances(s->query);
    const double r = 0.5 * (box.hi.x - box.lo.x);
    for (int i = 0; i < 200; ++i) {
      const double t = 0.5 * i / 199.0;
      s->curve.push_back(box.center() + Vec3(r * std::cos(t), r * std::sin(t), 0.0));
    }
    s->curveDistance = std::make_unique<gpu::GpuCurveDistance>(ctx, s->soup);
    s->curveDistance->distances(s->curve);
  }
  return *s;
}

void label(benchmark::State& state, const Scene& s) {
  state.counters["faces"] = double(s.soup.faceCount());
  state.SetLabel(context().deviceName());
}

// Into one reused Frame, as an interactive caller would: a fresh Frame per call adds the page
// faults of 11 MB of new memory (BM_Render1280x720FreshFrame).
void BM_Render1280x720(benchmark::State& state) {
  Scene& s = scene(std::size_t(state.range(0)));
  render::Frame frame;
  for (auto _ : state) {
    s.renderer->renderInto(s.camera, {}, frame);
    benchmark::DoNotOptimize(frame.rgba.data());
  }
  label(state, s);
}

void BM_Render1280x720FreshFrame(benchmark::State& state) {
  Scene& s = scene(std::size_t(state.range(0)));
  for (auto _ : state) benchmark::DoNotOptimize(s.renderer->render(s.camera));
  label(state, s);
}

// One query per iteration on the scene of state.range(0) faces: a kernel, or its CPU twin
// (the baseline, in the same run).
template <typename Query>
void runQuery(benchmark::State& state, Query query) {
  Scene& s = scene(std::size_t(state.range(0)));
  for (auto _ : state) benchmark::DoNotOptimize(query(s));
  label(state, s);
}

void BM_PickGpu(benchmark::State& state) {
  runQuery(state, [](Scene& s) { return s.picker->pick(s.ray); });
}

void BM_PickCpu(benchmark::State& state) {
  runQuery(state, [](Scene& s) { return surface::pickRay(s.soup, s.ray); });
}

void BM_FaceDistanceGpu(benchmark::State& state) {
  runQuery(state, [](Scene& s) { return s.distance->distances(s.query); });
}

void BM_FaceDistanceCpu(benchmark::State& state) {
  runQuery(state, [](Scene& s) { return surface::faceDistances(s.soup, s.query); });
}

// A strip's field (distance of every face to a 200-point polyline): the kernel against its
// CPU twin. The strip's CPU growth (bench_regions) measures only the faces it reaches instead.
void BM_CurveDistanceGpu(benchmark::State& state) {
  runQuery(state, [](Scene& s) { return s.curveDistance->distances(s.curve); });
}

void BM_CurveDistanceCpu(benchmark::State& state) {
  runQuery(state, [](Scene& s) { return surface::faceCurveDistances(s.soup, s.curve); });
}

void BM_RenderSharedMesh(benchmark::State& state) {
  static const auto path = bench::sharedMesh("cgal_refined_elephant.obj");
  if (!path) {
    state.SkipWithError("../shared/meshes/cgal_refined_elephant.obj not found");
    return;
  }
  static const TriangleSoup soup = bench::loadObj(*path);
  static render::MeshRenderer renderer(context());
  static const Camera camera = [] {
    Box3 box;
    for (const auto& p : soup.positions) box.extend(Vec3(p));
    renderer.upload(soup);
    const Camera c = Camera::framing(box, {1.0, 0.3, 0.6}, 1280, 720);
    renderer.render(c);  // warm-up
    return c;
  }();
  render::Frame frame;
  for (auto _ : state) {
    renderer.renderInto(camera, {}, frame);
    benchmark::DoNotOptimize(frame.rgba.data());
  }
  state.counters["faces"] = double(soup.faceCount());
}

// Sizes: about 10k, 100k and 1M faces (icospheres of 9680, 100820 and 1003520 faces).
#define JZ_BENCH(fn, minTime) \
  BENCHMARK(fn)->Unit(benchmark::kMillisecond)->UseRealTime()->MinTime(minTime)
JZ_BENCH(BM_Render1280x720, 0.3)->Arg(10000)->Arg(100000)->Arg(1000000);
JZ_BENCH(BM_Render1280x720FreshFrame, 0.3)->Arg(10000);
JZ_BENCH(BM_PickGpu, 0.2)->Arg(10000)->Arg(100000)->Arg(1000000);
JZ_BENCH(BM_PickCpu, 0.2)->Arg(10000)->Arg(100000)->Arg(1000000);
JZ_BENCH(BM_FaceDistanceGpu, 0.2)->Arg(10000)->Arg(100000)->Arg(1000000);
JZ_BENCH(BM_FaceDistanceCpu, 0.2)->Arg(10000)->Arg(100000)->Arg(1000000);
JZ_BENCH(BM_CurveDistanceGpu, 0.2)->Arg(10000)->Arg(100000)->Arg(1000000);
JZ_BENCH(BM_CurveDistanceCpu, 0.2)->Arg(10000)->Arg(100000)->Arg(1000000);
JZ_BENCH(BM_RenderSharedMesh, 0.3);

}  // namespace

BENCHMARK_MAIN();

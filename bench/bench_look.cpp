// The looks' costs: uploading a mesh with crease-split normals and rim edges against the plain
// upload (positions and indices only: the shaded look needs no more) in the same
// run, rendering each look at 1280x720 against the shaded one, the CPU parts alone (crease
// normals, paper shell). Icospheres of about 10k, 100k and 1M faces with a band of faces
// removed, so there are rims to outline.
#include <benchmark/benchmark.h>

#include <map>
#include <memory>

#include "bench_meshes.h"
#include "gpu/context.h"
#include "render/look_settings.h"
#include "render/mesh_renderer.h"
#include "render/silhouette_outline.h"
#include "surface/crease_normals.h"
#include "surface/mesh.h"
#include "surface/paper_shell.h"

namespace {

using namespace jz;

gpu::Context& context() {
  static gpu::Context ctx;
  return ctx;
}

// An icosphere without the faces whose centroid lies in a band |y - 0.3| < 0.05: two rims.
const TriangleSoup& holedSphere(std::size_t faces) {
  static std::map<std::size_t, TriangleSoup> cache;
  auto& s = cache[faces];
  if (s.triangles.empty()) {
    const TriangleSoup full = bench::icosphere(faces);
    s.positions = full.positions;
    for (const auto& t : full.triangles) {
      const float y = (full.positions[t.x].y + full.positions[t.y].y + full.positions[t.z].y) / 3;
      if (std::abs(y - 0.3f) >= 0.05f) s.triangles.push_back(t);
    }
  }
  return s;
}

render::MeshRenderer& renderer() {
  static render::MeshRenderer r(context());
  return r;
}

void BM_UploadPlain(benchmark::State& state) {
  const TriangleSoup& soup = holedSphere(std::size_t(state.range(0)));
  render::UploadOptions u;
  u.normals = false;
  u.rimEdges = false;
  renderer().upload(soup, u);  // warm-up: the Vulkan context and pipelines are made once
  for (auto _ : state) renderer().upload(soup, u);
  state.counters["faces"] = double(soup.faceCount());
}

void BM_UploadLook(benchmark::State& state) {
  const TriangleSoup& soup = holedSphere(std::size_t(state.range(0)));
  Look paper;
  paper.style = LookStyle::Paper;
  for (auto _ : state) renderer().upload(soup, render::uploadOptionsFor(paper));
  state.counters["faces"] = double(soup.faceCount());
}

void BM_CreaseNormals(benchmark::State& state) {
  const TriangleSoup& soup = holedSphere(std::size_t(state.range(0)));
  for (auto _ : state) benchmark::DoNotOptimize(surface::creaseNormals(soup, 40.0).normals.data());
}

void BM_PaperShell(benchmark::State& state) {
  const TriangleSoup& soup = holedSphere(std::size_t(state.range(0)));
  std::vector<Vec3> p(soup.positions.begin(), soup.positions.end());
  std::vector<std::array<int, 3>> t;
  for (const auto& tri : soup.triangles) t.push_back({int(tri.x), int(tri.y), int(tri.z)});
  const surface::Mesh mesh = surface::Mesh::fromTriangles(p, t);
  for (auto _ : state) benchmark::DoNotOptimize(surface::paperShell(mesh, {0.01}).faceCount());
}

// Render one look (arg 1: 0 shaded, 1 paper, 2 flat2d, 3 flat2d outlined: the silhouette
// outline drawn on the host, render/silhouette_outline.h) of the 100k-face sphere.
void BM_RenderLook(benchmark::State& state) {
  const TriangleSoup& soup = holedSphere(std::size_t(state.range(0)));
  Look look;
  look.style = state.range(1) == 0 ? LookStyle::Shaded : state.range(1) == 1 ? LookStyle::Paper
                                                                             : LookStyle::Flat2d;
  if (state.range(1) == 3) look.outline = true;
  Box3 box;
  for (const auto& q : soup.positions) box.extend(Vec3(q));
  const Camera cam = Camera::framing(box, {0.3, 0.4, 1.0}, 1280, 720);
  renderer().upload(soup, render::uploadOptionsFor(look));
  render::RenderOptions o = render::renderOptionsFor(look, cam.height);
  if (look.style == LookStyle::Flat2d) {
    auto bg = std::make_shared<render::BackgroundImage>();
    bg->width = 480;
    bg->height = 270;
    bg->rgba.assign(std::size_t(480 * 270 * 4), 200);
    o.backgroundImage = bg;
  }
  o.parts.depth = o.parts.triangleId = false;
  render::Frame frame;
  renderer().renderInto(cam, o, frame);  // warm-up (shader compilation)
  for (auto _ : state) {
    renderer().renderInto(cam, o, frame);
    benchmark::DoNotOptimize(frame.rgba.data());
  }
  state.SetLabel(std::string(toString(look.style)) + (o.silhouetteOutline ? " + silhouette" : ""));
}

// The host parts of a look alone (what the viewer adds to a redraw of its cached frame,
// render/host_look.h) on the 100k-face sphere's flat2d frame at 1280x720: arg 0 the frame's
// colour copied only (the baseline of the same run), 1 the background image (480x270, scaled
// to cover), 2 the silhouette outline, 3 both.
void BM_HostLookParts(benchmark::State& state) {
  const TriangleSoup& soup = holedSphere(100000);
  Look look;
  look.style = LookStyle::Flat2d;
  look.outline = true;
  Box3 box;
  for (const auto& q : soup.positions) box.extend(Vec3(q));
  const Camera cam = Camera::framing(box, {0.3, 0.4, 1.0}, 1280, 720);
  renderer().upload(soup, render::uploadOptionsFor(look));
  const render::RenderOptions o = render::renderOptionsFor(look, cam.height);
  render::RenderOptions plain = o;
  plain.silhouetteOutline = false;
  const render::Frame drawn = renderer().render(cam, plain);
  render::BackgroundImage bg;
  bg.width = 480;
  bg.height = 270;
  bg.rgba.resize(std::size_t(480 * 270 * 4));
  for (std::size_t i = 0; i < bg.rgba.size(); ++i) bg.rgba[i] = std::uint8_t(i * 7 % 251);
  render::Frame frame = drawn;
  const int what = int(state.range(0));
  for (auto _ : state) {
    frame.rgba = drawn.rgba;
    if (what & 1) render::compositeBackground(frame, bg);
    if (what & 2) render::drawSilhouetteOutline(frame, o.shading.outlineWidthPx, o.shading.outlineColour);
    benchmark::DoNotOptimize(frame.rgba.data());
  }
  static const char* labels[] = {"copy only", "background image", "silhouette outline", "both"};
  state.SetLabel(labels[what]);
}

#define JZ_BENCH(fn, minTime) \
  BENCHMARK(fn)->Unit(benchmark::kMillisecond)->UseRealTime()->MinTime(minTime)
JZ_BENCH(BM_UploadPlain, 0.2)->Arg(10000)->Arg(100000)->Arg(1000000);
JZ_BENCH(BM_UploadLook, 0.2)->Arg(10000)->Arg(100000)->Arg(1000000);
JZ_BENCH(BM_CreaseNormals, 0.2)->Arg(10000)->Arg(100000)->Arg(1000000);
JZ_BENCH(BM_PaperShell, 0.2)->Arg(10000)->Arg(100000);
JZ_BENCH(BM_RenderLook, 0.3)->Args({100000, 0})->Args({100000, 1})->Args({100000, 2})->Args({100000, 3});
JZ_BENCH(BM_HostLookParts, 0.3)->Arg(0)->Arg(1)->Arg(2)->Arg(3);

}  // namespace

BENCHMARK_MAIN();

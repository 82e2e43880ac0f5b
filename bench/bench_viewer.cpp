// The viewer's interactive loop, measured from scripted input:
//   drag      frames per second while a circular pattern is dragged across a ~100k-face
//             icosphere at 1280x720 (the stencil preview recomputed off the frame), drawing
//             only the preview's rectangle or every frame whole (--full-redraw, the baseline
//             of the same run); or the camera orbits at full and at half resolution; with
//             where a frame's time goes (input, UI, upload, acquire, GPU, present, the
//             process's CPU time) and the load average then (the machine is shared);
//   upload    the GPU copy of the cut mesh after an edit: uploaded whole vs patched;
//   idle      CPU seconds the viewer spends per second of wall time while nothing happens;
//   offscreen the offscreen renderer drawing the same sphere (the same mesh pass), same run;
//   cut       the cut on release for a circular pattern on the 75k-face bunny
//             (JZ_SHARED_MESHES/cgal_bunny00.obj when present), against scene::recompute of
//             the same document in the same run; and the release of a placement that cannot
//             be cut (bench_failures' first): how long until the status line says why.
// The viewer runs as `xvfb-run -a jianzhi view ... --replay ... --frame-times ...` on lavapipe;
// while a pattern is dragged the model is drawn once into a cached frame, each frame copies it
// and draws the stencil preview over it (computed on a worker thread; previews_per_frame says
// how many frames got a new one); while the camera orbits the view is drawn at --moving-scale
// (50% by default, against 100% in the same run) and scaled up.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <array>
#include <cstdlib>
#include <cstdio>
#include <fstream>
#include <map>
#include <sys/wait.h>

#include <nlohmann/json.hpp>

#include "app/edit_session.h"
#include "app/face_locator.h"
#include "bench_meshes.h"
#include "bench_scenes.h"
#include "io/mesh_io.h"
#include "io/png.h"
#include "io/scene_json.h"
#include "render/gpu_mesh.h"
#include "render/live_gpu_mesh.h"
#include "render/mesh_renderer.h"
#include "scene/engine.h"
#include "scene/recompute.h"

namespace {

using namespace jz;

std::filesystem::path tempDir() {
  auto d = std::filesystem::temp_directory_path() / ("jz-bench-viewer-" + std::to_string(::getpid()));
  std::filesystem::create_directories(d);
  return d;
}

surface::Mesh toMesh(const TriangleSoup& soup) {
  std::vector<Vec3> p(soup.positions.begin(), soup.positions.end());
  std::vector<std::array<surface::VertexId, 3>> t;
  for (const auto& tri : soup.triangles) t.push_back({int(tri.x), int(tri.y), int(tri.z)});
  return surface::Mesh::fromTriangles(p, t);
}

struct ViewerTimes {
  std::vector<double> gesture, still;
  std::map<std::string, std::vector<double>> parts;  // of the gesture frames, by field
  double idleWall = 0, idleCpu = 0;
  double previews = 0;  // previews shown (the worker's, as they finished)
  std::vector<double> look;  // look_ms of the frames that drew the look's host parts
};

ViewerTimes runViewer(const std::filesystem::path& scene, const nlohmann::json& events,
                      const std::string& extra = "") {
  const auto dir = scene.parent_path();
  std::ofstream(dir / "events.json") << events.dump();
  const std::string cmd = "xvfb-run -a " + std::string(JZ_BINARY) + " view " + scene.string() + " --replay " +
                          (dir / "events.json").string() + " --frame-times " + (dir / "times.json").string() +
                          " --exit " + extra + " 2>&1";
  FILE* pipe = popen(cmd.c_str(), "r");
  std::string out;
  std::array<char, 4096> buf{};
  while (pipe && std::fgets(buf.data(), int(buf.size()), pipe)) out += buf.data();
  const int status = pipe ? pclose(pipe) : -1;
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) throw std::runtime_error("viewer failed: " + out);
  const auto j = nlohmann::json::parse(std::ifstream(dir / "times.json"));
  ViewerTimes t;
  for (const auto& f : j["frames"]) {
    const bool g = f["gesture"].get<bool>();
    if (f["look_ms"].get<double>() > 0) t.look.push_back(f["look_ms"].get<double>());
    (g ? t.gesture : t.still).push_back(f["ms"].get<double>());
    if (!g) continue;
    for (const auto& [k, v] : f.items())
      if (v.is_number()) t.parts[k].push_back(v.get<double>());
  }
  t.idleWall = j["idle"]["wall_s"].get<double>();
  t.previews = j["previews"].get<double>();
  t.idleCpu = j["idle"]["cpu_s"].get<double>();
  return t;
}

double mean(const std::vector<double>& v, std::size_t skip) {
  double s = 0;
  std::size_t n = 0;
  for (std::size_t i = skip; i < v.size(); ++i) s += v[i], ++n;
  return n ? s / double(n) : 0;
}

// The machine is shared: the 1-minute load average when the case ran, beside its figures.
double loadAverage() {
  double l = 0;
  std::ifstream("/proc/loadavg") >> l;
  return l;
}

double median(std::vector<double> v, std::size_t skip) {
  if (v.size() <= skip) return 0;
  v.erase(v.begin(), v.begin() + std::ptrdiff_t(skip));
  std::nth_element(v.begin(), v.begin() + std::ptrdiff_t(v.size() / 2), v.end());
  return v[v.size() / 2];
}

// One circular pattern on the front of a ~100k-face sphere, dragged 240 px to the right.
void BM_ViewerDragSphere100k(benchmark::State& state) {
  const auto dir = tempDir();
  const surface::Mesh sphere = toMesh(bench::icosphere(100000));
  io::writeMesh(dir / "sphere.obj", sphere);
  scene::Scene s;
  s.meshPath = "sphere.obj";
  s.camera = Camera::framing(sphere.bounds(), {0, 0, 1}, 1280, 720);
  // Args 3 and 4: the flat2d look over a background image, with its silhouette outline
  // (drawn on the host on the cached frame: render/host_look.h).
  const bool withLook = state.range(1) >= 3;
  if (withLook) {
    std::vector<std::uint8_t> bg(64 * 36 * 4);
    for (std::size_t i = 0; i < bg.size(); i += 4)
      bg[i] = std::uint8_t(i % 256), bg[i + 1] = 120, bg[i + 2] = std::uint8_t(255 - i % 256), bg[i + 3] = 255;
    io::writePng(dir / "bg.png", 64, 36, bg);
    s.look.style = LookStyle::Flat2d;
    s.look.background = "bg.png";
    s.look.outline = true;
  }
  const app::FaceLocator locator(sphere);
  const Vec3 start = glm::normalize(Vec3(-0.25, 0, 1));
  scene::Placement p;
  p.pattern = "circular";
  p.scale = 0.15;
  p.anchor.surface = locator.locate(start);
  s.placements.push_back(p);
  io::writeScene(dir / "sphere.scene.json", s);
  const Vec3 px = s.camera.project(start);
  // Arg 0: drag the pattern 240 px to the right. Arg 1: orbit the camera by the same drag
  // started beside the model.
  const bool orbit = state.range(1) == 1 || state.range(1) == 3;
  const bool fullRedraw = state.range(1) == 2;
  const Vec2 from = orbit ? Vec2(1200, 80) : Vec2(px.x, px.y);
  nlohmann::json events = {{"events", {
      {{"type", "wait"}, {"frames", 20}},
      {{"type", "drag"}, {"from", {from.x, from.y}}, {"to", {from.x - (orbit ? 240 : -240), from.y}}, {"steps", 60}},
      {{"type", "idle"}, {"seconds", 2}}}}};
  ViewerTimes t;
  for (auto _ : state) {
    t = runViewer(dir / "sphere.scene.json", events,
                  "--moving-scale " + std::to_string(state.range(0) / 100.0) + (fullRedraw ? " --full-redraw" : ""));
    state.SetIterationTime(mean(t.parts["interval_ms"], 1) / 1e3);
  }
  // fps from the frame intervals (start of a frame to the start of the next, as a user sees
  // them), the first gesture frame (which takes the placement out of the cut mesh) left out;
  // the last one's interval ends after the release.
  std::vector<double> interval = t.parts["interval_ms"];
  if (!interval.empty()) interval.pop_back();
  const double drag = mean(interval, 1), still = mean(t.still, 3);
  state.counters["faces"] = double(sphere.faceCount());
  state.counters["drag_fps"] = drag > 0 ? 1e3 / drag : 0;
  state.counters["drag_frame_ms"] = drag;
  state.counters["drag_frame_median_ms"] = median(interval, 1);
  // Where a drag frame goes: input (pick, gesture update), UI (panels), uploads, acquire,
  // recording, GPU (submit to fence), present.
  for (const char* k : {"cpu", "input", "window", "ui", "upload", "acquire", "record", "gpu", "present"})
    state.counters[std::string("drag_") + k + "_ms"] = mean(t.parts[std::string(k) + "_ms"], 1);
  // The stencil preview is computed off the frame: how many of the drag frames got a new one.
  state.counters["previews_per_frame"] = t.gesture.empty() ? 0 : t.previews / double(t.gesture.size());
  // Drag frames that drew the UI whole (the rest redrew the preview's rectangle only).
  state.counters["ui_whole_per_frame"] = mean(t.parts["ui_redrawn"], 0);
  state.counters["load_avg"] = loadAverage();
  state.counters["redraw_frame_ms"] = still;   // baseline: same viewer, nothing moving
  state.counters["drag_vs_redraw"] = still > 0 ? drag / still : 0;
  state.counters["idle_cpu_per_s"] = t.idleWall > 0 ? t.idleCpu / t.idleWall : 0;
  if (withLook) {
    // What drawing the look's image and outline on the cached frame costs when it is drawn
    // (the first, with the pipeline's warm-up, left out): after the camera stops, when a drag
    // takes the placement out of the cut mesh, after the cut on release.
    state.counters["look_frames"] = double(t.look.size());
    state.counters["look_ms"] = mean(t.look, 1);
    state.counters["look_gesture_ms"] = mean(t.parts["look_ms"], 1);  // on the drag frames
  }
  if (!std::getenv("JZ_BENCH_KEEP")) std::filesystem::remove_all(dir);
}
// Args: the resolution while the camera moves in percent of the window (--moving-scale; 100 is
// the full-resolution baseline of the same run), and 0 = drag a pattern, 1 = orbit, 2 = drag
// a pattern with every frame drawn whole (--full-redraw: the baseline of the same run for the
// partial redraw of the preview's rectangle), 3 = orbit and 4 = drag a pattern with the flat2d
// look over a background image (against 1 and 0 of the same run). A pattern drag draws at full
// size whatever the first argument.
BENCHMARK(BM_ViewerDragSphere100k)
    ->Args({50, 2})
    ->Args({50, 0})
    ->Args({100, 1})
    ->Args({50, 1})
    ->Args({50, 3})
    ->Args({50, 4})
    ->UseManualTime()
    ->Iterations(1)
    ->Unit(benchmark::kMillisecond);

// Baseline for the frame times above, same run: the offscreen renderer (the same mesh pass)
// drawing the same sphere at 1280x720 and reading back colour.
void BM_OffscreenRenderSphere100k(benchmark::State& state) {
  gpu::Context ctx;
  render::MeshRenderer renderer(ctx);
  const surface::Mesh sphere = toMesh(bench::icosphere(100000));
  renderer.upload(sphere.toSoup());
  const Camera cam = Camera::framing(sphere.bounds(), {0, 0, 1}, 1280, 720);
  render::RenderOptions opt;
  opt.parts.depth = opt.parts.triangleId = false;
  render::Frame frame;
  renderer.renderInto(cam, opt, frame);  // warm-up: shader compilation
  for (auto _ : state) renderer.renderInto(cam, opt, frame);
  state.counters["fps"] = benchmark::Counter(double(state.iterations()), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_OffscreenRenderSphere100k)->Unit(benchmark::kMillisecond)->MinTime(1.0)->UseRealTime();

// Upload after an edit (cut or uncut one circular pattern on the ~100k-face sphere): Arg 0 the
// whole live mesh uploaded again (what the viewer did before: toSoup + uploadMesh with crease
// normals and rims), Arg 1 the patch of render/live_gpu_mesh.h from the engine's changed faces.
void BM_UploadAfterEdit(benchmark::State& state) {
  gpu::Context ctx;
  const surface::Mesh sphere = toMesh(bench::icosphere(100000));
  scene::Engine engine(sphere);
  const app::FaceLocator locator(sphere);
  scene::Scene with;
  scene::Placement p;
  p.pattern = "circular";
  p.scale = 0.15;
  with.placements.push_back(p);
  const std::vector<scene::SurfaceAnchor> anchors = {*locator.locate(glm::normalize(Vec3(-0.25, 0, 1)))};
  const scene::Scene without;
  render::LiveGpuMesh live(ctx);
  live.rebuild(engine.live());
  std::uint64_t rev = engine.revision();
  bool cut = false;
  std::size_t slots = 0, bytes = 0;
  for (auto _ : state) {
    state.PauseTiming();
    cut = !cut;
    if (cut) engine.update(with, anchors); else engine.update(without, {});
    state.ResumeTiming();
    if (state.range(0) == 0) {
      const render::GpuMesh m = render::uploadMesh(ctx, engine.live().toSoup());
      benchmark::DoNotOptimize(m.faceCount);
    } else {
      live.patch(engine.live(), *engine.facesChangedSince(rev));
      rev = engine.revision();
      slots += live.lastStats().slotsWritten;
      bytes += live.lastStats().bytesWritten;
    }
  }
  state.counters["faces"] = double(sphere.faceCount());
  if (state.range(0) == 1) {
    state.counters["slots_per_edit"] = double(slots) / double(state.iterations());
    state.counters["bytes_per_edit"] = double(bytes) / double(state.iterations());
  }
}
BENCHMARK(BM_UploadAfterEdit)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond)->MinTime(1.0);

struct BunnyCase {
  std::unique_ptr<app::EditSession> session;
  scene::Scene withPattern;
  std::vector<scene::SurfaceAnchor> anchors;
};

BunnyCase* bunny() {
  static std::unique_ptr<BunnyCase> c;
  if (c) return c.get();
  // JZ_SHARED_MESHES in the environment points at the meshes from a checkout elsewhere.
  std::optional<std::filesystem::path> path = bench::sharedMesh("cgal_bunny00.obj");
  if (const char* env = std::getenv("JZ_SHARED_MESHES"); !path && env &&
      std::filesystem::exists(std::filesystem::path(env) / "cgal_bunny00.obj"))
    path = std::filesystem::path(env) / "cgal_bunny00.obj";
  if (!path) return nullptr;
  c = std::make_unique<BunnyCase>();
  surface::Mesh base = io::readMesh(*path);
  scene::Scene doc;
  doc.meshPath = *path;
  doc.camera = Camera::framing(base.bounds(), {0, 0, 1}, 1280, 720);
  // The anchor: the surface under the image centre, seen from the front.
  const Box3 b = base.bounds();
  const app::FaceLocator locator(base);
  std::optional<scene::SurfaceAnchor> a;
  for (double z = b.hi.z; z > b.lo.z && !a; z -= 1e-3 * b.diagonal()) a = locator.locate(Vec3(b.center().x, b.center().y, z));
  scene::Placement p;
  p.pattern = "circular";
  p.scale = 0.03 * b.diagonal();
  p.anchor.surface = a;
  c->withPattern = doc;
  c->withPattern.placements.push_back(p);
  c->anchors = {*a};
  c->session = std::make_unique<app::EditSession>(doc, std::move(base), nullptr);
  return c.get();
}

// Release = one document edit through the EditSession (engine update), as the viewer does it.
void BM_ViewerCutOnReleaseBunny(benchmark::State& state) {
  BunnyCase* c = bunny();
  if (!c) return state.SkipWithError("cgal_bunny00.obj not found under ../shared/meshes");
  for (auto _ : state) {
    c->session->commit(c->withPattern, "bench");
    state.PauseTiming();
    if (!c->session->states()[0].cut) state.SkipWithError(c->session->states()[0].message.c_str());
    c->session->undo();
    state.ResumeTiming();
  }
  state.counters["faces"] = double(c->session->base().faceCount());
}
BENCHMARK(BM_ViewerCutOnReleaseBunny)->Unit(benchmark::kMillisecond)->MinTime(2.0);

// Release of a placement that cannot be cut (bench_failures' first, the same seed): the edit
// the viewer's frame waits on before its status line names why.
void BM_ViewerRefusalOnReleaseBunny(benchmark::State& state) {
  BunnyCase* c = bunny();
  if (!c) return state.SkipWithError("cgal_bunny00.obj not found under ../shared/meshes");
  static const scene::Scene failing = [&] {
    scene::Scene s;
    std::vector<scene::SurfaceAnchor> anchors;
    std::mt19937 rng(13);
    bench::failingPlacements(c->session->base(), 1, rng, s, anchors);
    s.placements[0].anchor.surface = anchors[0];
    scene::Scene doc = c->withPattern;
    doc.placements = s.placements;
    return doc;
  }();
  for (auto _ : state) {
    c->session->commit(failing, "bench");
    state.PauseTiming();
    if (c->session->states()[0].cut) state.SkipWithError("the failing placement was cut");
    if (c->session->message().find("does not fit") == std::string::npos)
      state.SkipWithError(("the status line does not say why: " + c->session->message()).c_str());
    c->session->undo();
    state.ResumeTiming();
  }
}
BENCHMARK(BM_ViewerRefusalOnReleaseBunny)->Unit(benchmark::kMillisecond)->MinTime(2.0);

// Baseline: the from-scratch recompute of the same document.
void BM_RecomputeBunny(benchmark::State& state) {
  BunnyCase* c = bunny();
  if (!c) return state.SkipWithError("cgal_bunny00.obj not found under ../shared/meshes");
  for (auto _ : state) benchmark::DoNotOptimize(scene::recompute(c->session->base(), c->withPattern, c->anchors));
}
BENCHMARK(BM_RecomputeBunny)->Unit(benchmark::kMillisecond)->MinTime(2.0);

}  // namespace

BENCHMARK_MAIN();

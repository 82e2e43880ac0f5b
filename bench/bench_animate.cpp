// The blooming example (paper §6, Fig. 13) as `jianzhi animate` runs it: 120 frames at
// 1280x720, each evaluated from the tracks, brought to scene::Engine (re-cut), rendered with
// render::MeshRenderer::renderInto and written as PNG. Reports the per-frame split as
// counters (cut_ms, render_ms, png_ms, total_s). Baselines in the same run: the frames written
// by stb's PNG encoder (io::writePng without a level, what `render` uses) against the zlib
// writer at level 1 that `animate` uses; and scene::recompute from the base mesh per frame
// against scene::Engine. BM_AnimateCommand runs the real command, `jianzhi animate` on
// examples/blooming.scene.json (120 frames, 1280x720, its paper look or --look shaded), and reports
// the split the command prints: what a user gets, strokes, mirrors and looks included (the
// in-process loop above draws the plain shaded look).
#include <benchmark/benchmark.h>

#include <array>
#include <cstdio>
#include <regex>
#include <string>

#include <chrono>
#include <filesystem>
#include <unistd.h>

#include "animate/evaluate.h"
#include "gpu/context.h"
#include "io/mesh_io.h"
#include "io/png.h"
#include "io/scene_json.h"
#include "render/anchor_resolver.h"
#include "render/mesh_renderer.h"
#include "scene/engine.h"
#include "scene/recompute.h"

namespace {

using namespace jz;
namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

double ms(Clock::time_point t0) { return std::chrono::duration<double, std::milli>(Clock::now() - t0).count(); }

gpu::Context& context() {
  static gpu::Context ctx;
  return ctx;
}

struct Blooming {
  scene::Scene doc;
  surface::Mesh base;
  std::unique_ptr<render::MeshRenderer> renderer;
};

Blooming& blooming() {
  static std::unique_ptr<Blooming> b;
  if (!b) {
    b = std::make_unique<Blooming>();
    const fs::path scene = fs::path(JZ_TEST_DATA).parent_path().parent_path() / "examples" / "blooming.scene.json";
    b->doc = io::readScene(scene);
    b->base = io::readMesh(io::resolveMeshPath(scene, b->doc));
    b->renderer = std::make_unique<render::MeshRenderer>(context());
    b->renderer->upload(b->base.toSoup());
    const auto anchors = render::resolveAnchors(*b->renderer, b->base, b->doc);
    for (std::size_t i = 0; i < anchors.size(); ++i) {
      b->doc.placements[i].anchor.pixel.reset();
      b->doc.placements[i].anchor.surface = anchors[i];
    }
  }
  return *b;
}

// state.range(0): 0 = stb's PNG encoder, 1 = zlib level 1; state.range(1): 1 = scene::Engine,
// 0 = scene::recompute.
void BM_Blooming120Frames(benchmark::State& state) {
  Blooming& b = blooming();
  const bool zlibPng = state.range(0) == 1;
  const bool engineMode = state.range(1) == 1;
  const fs::path dir = fs::temp_directory_path() / ("jz-bench-animate-" + std::to_string(::getpid()));
  fs::create_directories(dir);
  const animate::Animator animator(b.doc, &b.base);
  const auto times = animate::frameTimes(0, 119.0 / 24.0, 24);  // 120 frames at 24 fps
  render::RenderOptions ro;
  ro.parts.depth = false;
  ro.parts.triangleId = false;
  render::Frame frame;
  b.renderer->renderInto(b.doc.camera, ro, frame);  // warm up: shaders compile at first draw
  double cut = 0, render = 0, png = 0, total = 0;
  for (auto _ : state) {
    scene::Engine engine(b.base);
    const auto start = Clock::now();
    for (std::size_t k = 0; k < times.size(); ++k) {
      auto t0 = Clock::now();
      const animate::FrameState st = animator.at(times[k]);
      std::vector<scene::SurfaceAnchor> anchors;
      for (const auto& p : st.doc.placements) anchors.push_back(*p.anchor.surface);
      scene::RecomputeResult r;
      if (engineMode) engine.update(st.doc, anchors);
      else r = scene::recompute(b.base, st.doc, anchors);
      cut += ms(t0);
      t0 = Clock::now();
      b.renderer->upload(engineMode ? engine.live().toSoup() : r.mesh.toSoup());
      b.renderer->renderInto(st.view, ro, frame);
      render += ms(t0);
      t0 = Clock::now();
      if (zlibPng) io::writePng(dir / "frame.png", frame.width, frame.height, frame.rgba, 1);
      else io::writePng(dir / "frame.png", frame.width, frame.height, frame.rgba);
      png += ms(t0);
    }
    total += std::chrono::duration<double>(Clock::now() - start).count();
  }
  fs::remove_all(dir);
  const double frames = double(state.iterations() * times.size());
  state.counters["cut_ms"] = cut / frames;
  state.counters["render_ms"] = render / frames;
  state.counters["png_ms"] = png / frames;
  state.counters["total_s"] = total / double(state.iterations());
}
BENCHMARK(BM_Blooming120Frames)
    ->ArgNames({"zlib_png", "engine"})
    ->Args({0, 1})
    ->Args({1, 1})
    ->Args({1, 0})
    ->Iterations(1)
    ->Unit(benchmark::kSecond);

// state.range(0): 1 = the scene's own look (paper: rim outlines, rim edges uploaded), 0 = --look
// shaded (no outline) as the baseline.
void BM_AnimateCommand(benchmark::State& state) {
  const fs::path scene = fs::path(JZ_TEST_DATA).parent_path().parent_path() / "examples" / "blooming.scene.json";
  const fs::path dir = fs::temp_directory_path() / ("jz-bench-animate-cmd-" + std::to_string(::getpid()));
  // 120 frames at 24 fps: 0 .. 119/24 s (written to the last digit: frame times round within 1e-9).
  char to[32];
  std::snprintf(to, sizeof to, "%.17g", 119.0 / 24.0);
  const std::string cmd = std::string(JZ_BINARY) + " animate " + scene.string() + " -o " + dir.string() +
                          " --fps 24 --to " + to + (state.range(0) == 0 ? " --look shaded" : "") + " 2>&1";
  // "wrote 120 frames to DIR (15.2 s, 127 ms/frame: cut 60.1, render 40.2, png 25.3)"
  static const std::regex re(R"(wrote (\d+) frames to .* \(([0-9.]+) s, [0-9.]+ ms/frame: cut ([0-9.]+), render ([0-9.]+), png ([0-9.]+))");
  double frames = 0, total = 0, cut = 0, render = 0, png = 0;
  for (auto _ : state) {
    fs::remove_all(dir);
    std::string out;
    FILE* pipe = popen(cmd.c_str(), "r");
    if (!pipe) {
      state.SkipWithError("cannot run jianzhi");
      return;
    }
    std::array<char, 4096> buf{};
    while (std::fgets(buf.data(), int(buf.size()), pipe)) out += buf.data();
    if (pclose(pipe) != 0) {
      state.SkipWithError(("jianzhi animate failed: " + out).c_str());
      return;
    }
    std::smatch m;
    if (!std::regex_search(out, m, re)) {
      state.SkipWithError(("no timing line in: " + out).c_str());
      return;
    }
    frames = std::stod(m[1].str());
    total += std::stod(m[2].str());
    cut += std::stod(m[3].str());
    render += std::stod(m[4].str());
    png += std::stod(m[5].str());
  }
  fs::remove_all(dir);
  const double n = double(state.iterations());
  state.counters["frames"] = frames;
  state.counters["cut_ms"] = cut / n;
  state.counters["render_ms"] = render / n;
  state.counters["png_ms"] = png / n;
  state.counters["total_s"] = total / n;
}
BENCHMARK(BM_AnimateCommand)->ArgNames({"scene_look"})->Arg(0)->Arg(1)->Iterations(1)->Unit(benchmark::kSecond);

}  // namespace

BENCHMARK_MAIN();

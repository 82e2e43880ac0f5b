// What a placement that cannot be cut costs: the engine must know quickly (the viewer waits on
// it after a click). On the 75k-face bunny (JZ_SHARED_MESHES), same scenes as bench_engine's:
//   failures/alone      each of 3 placements that cannot be cut, tried alone on the uncut mesh:
//                       time until it is refused (per placement)
//   failures/scene      the first update of the 20-placement scene with the 3 in front of it,
//                       against the 20 alone in the same run: the cost per failing placement is
//                       the difference over 3, and the ratio says how much longer the click waits
// Both in CPU time of the process (the working thread and the one beside it that computes a
// fold-free chart, scene/chart_policy.cpp) and wall clock: with a core free, the wall clock
// is what the click waits.
#include <benchmark/benchmark.h>

#include <chrono>
#include <cstdio>
#include <functional>
#include <map>
#include <random>

#include "bench_main.h"
#include "bench_scenes.h"
#include "core/timing.h"
#include "scene/engine.h"

namespace {

using namespace jz;

std::map<std::string, double> g_ms;

double msOf(const std::function<void()>& f) {
  const auto t0 = Clock::now();
  f();
  return msSince(t0);
}

struct Scenes {
  scene::Scene cutting, failing;  // 20 placements that cut; 3 that cannot be cut
  std::vector<scene::SurfaceAnchor> cuttingAnchors, failingAnchors;
};

const Scenes& scenes(const surface::Mesh& m) {
  static const Scenes s = [&] {
    Scenes out;
    std::mt19937 rng(7), frng(13);  // bench_engine's seeds
    bench::randomScene(m, 20, rng, out.cutting, out.cuttingAnchors);
    bench::failingPlacements(m, 3, frng, out.failing, out.failingAnchors);
    return out;
  }();
  return s;
}

void BM_FailingAlone(benchmark::State& state) {
  const surface::Mesh* m = bench::bunnyMesh();
  if (!m) return state.SkipWithError("cgal_bunny00.obj not available (../shared/meshes missing)");
  const Scenes& s = scenes(*m);
  scene::EngineOptions o;
  o.keepGoing = true;
  double total = 0, worst = 0, cpu = 0, worstCpu = 0;
  for (auto _ : state) {
    for (std::size_t i = 0; i < s.failing.placements.size(); ++i) {
      scene::Scene one;
      one.placements = {s.failing.placements[i]};
      scene::Engine engine(*m, o);
      const double c0 = bench::cpuMs();
      const double ms = msOf([&] { engine.update(one, {s.failingAnchors[i]}); });
      const double c = bench::cpuMs() - c0;
      if (engine.status()[0].cut) state.SkipWithError("a failing placement was cut");
      total += ms, worst = std::max(worst, ms);
      cpu += c, worstCpu = std::max(worstCpu, c);
    }
  }
  const double n = double(state.iterations() * s.failing.placements.size());
  const double per = total / n;
  state.counters["per_failure_ms"] = per;
  state.counters["worst_ms"] = worst;
  state.counters["per_failure_cpu_ms"] = cpu / n;
  g_ms["alone"] = per;
  g_ms["alone_worst"] = worst;
  g_ms["alone_cpu"] = cpu / n;
  g_ms["alone_worst_cpu"] = worstCpu;
}

void BM_FailingInScene(benchmark::State& state) {
  const surface::Mesh* m = bench::bunnyMesh();
  if (!m) return state.SkipWithError("cgal_bunny00.obj not available (../shared/meshes missing)");
  const Scenes& s = scenes(*m);
  scene::Scene both = s.failing;
  both.placements.insert(both.placements.end(), s.cutting.placements.begin(), s.cutting.placements.end());
  std::vector<scene::SurfaceAnchor> bothAnchors = s.failingAnchors;
  bothAnchors.insert(bothAnchors.end(), s.cuttingAnchors.begin(), s.cuttingAnchors.end());
  scene::EngineOptions o;
  o.keepGoing = true;
  double plain = 0, with = 0, plainCpu = 0, withCpu = 0;
  for (auto _ : state) {
    scene::Engine a(*m, o), b(*m, o);
    double c0 = bench::cpuMs();
    plain += a.update(s.cutting, s.cuttingAnchors).ms;
    plainCpu += bench::cpuMs() - c0;
    c0 = bench::cpuMs();
    with += b.update(both, bothAnchors).ms;
    withCpu += bench::cpuMs() - c0;
  }
  const double n = double(state.iterations());
  state.counters["without_ms"] = plain / n;
  state.counters["with_3_failing_ms"] = with / n;
  state.counters["per_failure_ms"] = (with - plain) / n / 3;
  state.counters["per_failure_cpu_ms"] = (withCpu - plainCpu) / n / 3;
  g_ms["plain"] = plain / n;
  g_ms["with"] = with / n;
  g_ms["plain_cpu"] = plainCpu / n;
  g_ms["with_cpu"] = withCpu / n;
}

const int kRegistered = [] {
  benchmark::RegisterBenchmark("failures/alone", BM_FailingAlone)->Unit(benchmark::kMillisecond)->Iterations(1);
  benchmark::RegisterBenchmark("failures/scene", BM_FailingInScene)->Unit(benchmark::kMillisecond)->Iterations(3);
  return 0;
}();

// The figures of this run side by side: CPU of the process beside the wall clock (on a
// shared machine the wall clock counts others' work).
void printSummary() {
  if (g_ms.count("alone"))
    std::printf("\n== a placement that cannot be cut (bunny, 75k faces)\n"
                "alone: refused after %.1f ms CPU on average, %.1f at worst (wall %.1f, %.1f)\n",
                g_ms["alone_cpu"], g_ms["alone_worst_cpu"], g_ms["alone"], g_ms["alone_worst"]);
  if (g_ms.count("plain"))
    std::printf("first update, 20 placements: %.1f ms CPU; with 3 that cannot be cut in front: %.1f ms CPU "
                "(%.2fx, %.1f ms CPU per failing placement; wall %.1f / %.1f ms)\n",
                g_ms["plain_cpu"], g_ms["with_cpu"], g_ms["with_cpu"] / g_ms["plain_cpu"],
                (g_ms["with_cpu"] - g_ms["plain_cpu"]) / 3, g_ms["plain"], g_ms["with"]);
}

}  // namespace

int main(int argc, char** argv) { return jz::bench::runBenchmarks(argc, argv, printSummary); }

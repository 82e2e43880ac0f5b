// Pattern evaluation: every named pattern at its defaults (build + CGAL union + feature check),
// and crescent-region filling a large region with about 1000 crescents.
#include <benchmark/benchmark.h>

#include <cmath>

#include "geom2/polygon.h"
#include "pattern/pattern_registry.h"

using namespace jz;

static void BM_PatternDefaults(benchmark::State& state, std::string id) {
  pattern::PatternInput in;
  std::size_t loops = 0;
  for (auto _ : state) {
    const geom2::PolygonSet set = pattern::buildPattern(id, in);
    loops = geom2::loopCount(set);
    benchmark::DoNotOptimize(loops);
  }
  state.counters["loops"] = double(loops);
}

static void BM_CrescentRegion1000(benchmark::State& state) {
  pattern::PatternInput in;
  for (int i = 0; i < 128; ++i) {
    const double a = 2 * kPi * i / 128;
    in.region.push_back({2.3 * std::cos(a), 1.7 * std::sin(a)});
  }
  in.values = {{"l_cs", 0.16}, {"d_s", 0.07}};
  std::size_t n = 0;
  for (auto _ : state) {
    const geom2::PolygonSet set = pattern::buildPattern("crescent-region", in);
    n = set.size();
    benchmark::DoNotOptimize(n);
  }
  state.counters["crescents"] = double(n);
}

static const int registered = [] {
  for (const auto& info : pattern::allPatterns())
    benchmark::RegisterBenchmark(("BM_PatternDefaults/" + info.id).c_str(), BM_PatternDefaults,
                                 info.id)
        ->Unit(benchmark::kMicrosecond);
  return 0;
}();
BENCHMARK(BM_CrescentRegion1000)->Unit(benchmark::kMillisecond);

BENCHMARK_MAIN();

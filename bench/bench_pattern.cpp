// Pattern evaluation: every named pattern at its defaults (build + CGAL union + feature check),
// crescent-region filling a large region with about 1000 crescents, the dense crescent-region
// fuzz_pattern found slow, and geom2::isSimple's sweep against the test of every pair of edges
// (the baseline in the same run), and geom2::evenOddRegion's pairwise
// symmetric differences against folding the loops in one at a time (the baseline, with
// CGAL directly, in the same run).
#include <benchmark/benchmark.h>

#include <CGAL/Boolean_set_operations_2.h>
#include <CGAL/Exact_predicates_exact_constructions_kernel.h>
#include <CGAL/Polygon_set_2.h>

#include <cmath>

#include "core/deep_stack.h"
#include "core/error.h"
#include "geom2/boolean.h"
#include "geom2/polygon.h"
#include "pattern/pattern_registry.h"
#include "../tests/support/simple_by_every_pair.h"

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
  in.params = pattern::resolveParams("crescent-region", {{"l_cs", 0.16}, {"d_s", 0.07}});
  std::size_t n = 0;
  for (auto _ : state) {
    const geom2::PolygonSet set = pattern::buildPattern("crescent-region", in);
    n = set.size();
    benchmark::DoNotOptimize(n);
  }
  state.counters["crescents"] = double(n);
}

// fuzz/corpus/pattern/crescent_region_dense: bars 0.0257 apart, ~500 overlapping crescents,
// composed and then refused for a sliver (the work is the union and the feature check).
static void BM_CrescentRegionDense(benchmark::State& state) {
  pattern::PatternInput in;
  in.params = pattern::resolveParams("crescent-region", {{"d_s", 0.025669877861573723}, {"l_w", 0.009812341912140218}});
  in.scale = 2.29049;
  in.tolerance = 1e-3 / in.scale;  // as fuzz_pattern found it (tests/test_fuzz_regressions.cpp)
  in.minFeature = 0.01 / in.scale;
  int refused = 0;
  for (auto _ : state) {
    try {
      benchmark::DoNotOptimize(pattern::buildPattern("crescent-region", in));
    } catch (const Error&) {
      ++refused;
    }
  }
  state.counters["refused"] = double(refused) / double(state.iterations());
}
BENCHMARK(BM_CrescentRegionDense)->Unit(benchmark::kMillisecond);

// A simple star-shaped loop of N vertices (the worst case for both: no early exit).
static geom2::Loop starLoop(int n) {
  geom2::Loop loop;
  for (int i = 0; i < n; ++i) {
    const double a = 2 * kPi * i / n;
    const double r = 1 + 0.3 * std::sin(7 * a);
    loop.push_back({r * std::cos(a), r * std::sin(a)});
  }
  return loop;
}
static void BM_IsSimpleSweep(benchmark::State& state) {
  const geom2::Loop loop = starLoop(int(state.range(0)));
  for (auto _ : state) benchmark::DoNotOptimize(geom2::isSimple(loop));
}
static void BM_IsSimpleEveryPair(benchmark::State& state) {
  const geom2::Loop loop = starLoop(int(state.range(0)));
  for (auto _ : state) benchmark::DoNotOptimize(test::simpleByEveryPair(loop));
}
BENCHMARK(BM_IsSimpleSweep)->Arg(64)->Arg(1024)->Arg(8192)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_IsSimpleEveryPair)->Arg(64)->Arg(1024)->Arg(8192)->Unit(benchmark::kMicrosecond);

// K thin bars through one centre at K angles, as in the SVG path fuzz_svg_path found slow
// (120 overlapping subpaths under the even-odd rule): every pair of bars crosses.
static std::vector<geom2::Loop> crossingBars(int k) {
  std::vector<geom2::Loop> loops;
  for (int i = 0; i < k; ++i) {
    const double a = kPi * (i + 0.37) / k;
    const Vec2 d(std::cos(a), std::sin(a)), n(-d.y, d.x);
    const Vec2 c = 0.05 * Vec2(std::cos(7.0 * i), std::sin(5.0 * i));
    loops.push_back({c - d - 0.02 * n, c + d - 0.02 * n, c + d + 0.02 * n, c - d + 0.02 * n});
  }
  return loops;
}
static void BM_EvenOddRegionPairwise(benchmark::State& state) {
  const auto loops = crossingBars(int(state.range(0)));
  std::size_t n = 0;
  for (auto _ : state) n = geom2::evenOddRegion(loops).size();
  state.counters["polygons"] = double(n);
}
static void BM_EvenOddRegionOneByOne(benchmark::State& state) {
  using K = CGAL::Exact_predicates_exact_constructions_kernel;
  const auto loops = crossingBars(int(state.range(0)));
  std::size_t n = 0;
  for (auto _ : state) {
    CGAL::Polygon_set_2<K> acc;
    for (const auto& l : loops) {
      CGAL::Polygon_2<K> p;
      for (const Vec2& v : l) p.push_back(K::Point_2(v.x, v.y));
      if (p.is_clockwise_oriented()) p.reverse_orientation();
      acc.symmetric_difference(CGAL::Polygon_with_holes_2<K>(p));
    }
    n = acc.number_of_polygons_with_holes();
  }
  state.counters["polygons"] = double(n);
}
BENCHMARK(BM_EvenOddRegionPairwise)->Arg(16)->Arg(64)->Arg(128)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_EvenOddRegionOneByOne)->Arg(16)->Arg(64)->Arg(128)->Unit(benchmark::kMillisecond);

// What running a Boolean operation on its own deep-stack thread costs (core/deep_stack.h):
// one thread made and joined per call.
static void BM_DeepStackCall(benchmark::State& state) {
  int n = 0;
  for (auto _ : state) n += withDeepStack([] { return 1; });
  benchmark::DoNotOptimize(n);
}
BENCHMARK(BM_DeepStackCall)->Unit(benchmark::kMicrosecond);

static const int registered = [] {
  for (const auto& info : pattern::allPatterns())
    benchmark::RegisterBenchmark(("BM_PatternDefaults/" + info.id).c_str(), BM_PatternDefaults,
                                 info.id)
        ->Unit(benchmark::kMicrosecond);
  return 0;
}();
BENCHMARK(BM_CrescentRegion1000)->Unit(benchmark::kMillisecond);

BENCHMARK_MAIN();

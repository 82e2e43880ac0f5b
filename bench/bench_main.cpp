#include "bench_main.h"

#include <benchmark/benchmark.h>

namespace jz::bench {

int runBenchmarks(int argc, char** argv, const std::function<void()>& summary) {
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  if (summary) summary();
  return 0;
}

}  // namespace jz::bench

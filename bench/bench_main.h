#pragma once
// The main of a benchmark program that prints a summary of its own after Google Benchmark's
// table: the figures of the same run side by side (ratios to a baseline measured with them).
#include <functional>

namespace jz::bench {

/// Runs the benchmarks the command line selects (Google Benchmark's flags), then summary.
/// Returns main's exit status (1 for an unknown flag).
int runBenchmarks(int argc, char** argv, const std::function<void()>& summary = {});

}  // namespace jz::bench

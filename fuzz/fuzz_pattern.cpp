// Pattern building from random parameters (pattern::buildPattern): any pattern, any values
// (in and out of range), random points: a polygon set or a user-class jz::Error. With the
// manufacturability check on (params.check 2, the default) a polygon set is the pattern's
// holes: one per hole its motifs make up, none enclosing paper.
#include <fuzzer/FuzzedDataProvider.h>

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>

#include "core/error.h"
#include "pattern/pattern_registry.h"
#include "pattern/piece_check.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  FuzzedDataProvider fdp(data, size);
  const auto& all = jz::pattern::allPatterns();
  const auto& info = all[fdp.ConsumeIntegralInRange<std::size_t>(0, all.size() - 1)];
  jz::pattern::PatternInput in;
  jz::pattern::ParamValues given;
  for (const auto& spec : info.params) {
    if (!fdp.ConsumeBool()) continue;
    // Mostly inside the range (where the builders work), sometimes anywhere.
    const double t = fdp.ConsumeProbability<double>();
    double v = spec.minValue + t * (spec.maxValue - spec.minValue);
    if (spec.integer) v = std::round(v);
    if (fdp.ConsumeIntegralInRange<int>(0, 15) == 0) v = fdp.ConsumeFloatingPoint<double>();
    given[spec.name] = v;
  }
  const int n = fdp.ConsumeIntegralInRange<int>(0, 12);
  for (int i = 0; i < n; ++i)
    in.points.push_back({fdp.ConsumeFloatingPointInRange<double>(-2, 2), fdp.ConsumeFloatingPointInRange<double>(-2, 2)});
  const int r = fdp.ConsumeIntegralInRange<int>(0, 8);
  for (int i = 0; i < r; ++i)
    in.region.push_back({fdp.ConsumeFloatingPointInRange<double>(-2, 2), fdp.ConsumeFloatingPointInRange<double>(-2, 2)});
  in.scale = fdp.ConsumeFloatingPointInRange<double>(0.01, 10);
  // Sampling and the minimum feature at 1e-3 and 0.01 model units, in the pattern's units.
  in.tolerance = 1e-3 / in.scale;
  in.minFeature = 0.01 / in.scale;
  // JZ_FUZZ_VERBOSE=1: say which pattern and values an input builds (to see what a slow or
  // failing input does).
  if (std::getenv("JZ_FUZZ_VERBOSE")) {
    std::fprintf(stderr, "pattern %s, scale %g, %zu points, %zu region points\n", info.id.c_str(), in.scale,
                 in.points.size(), in.region.size());
    for (const auto& [name, v] : given) std::fprintf(stderr, "  %s = %.17g\n", name.c_str(), v);
  }
  try {
    in.params = jz::pattern::resolveParams(info, given);
    const jz::geom2::PolygonSet set = jz::pattern::buildPattern(info.id, in);
    if (in.params["check"] == 2) {
      const std::size_t holes = jz::pattern::intendedHoles(jz::pattern::buildPatternParts(info.id, in));
      bool island = false;
      for (const auto& p : set) island |= !p.holes.empty();
      if (set.size() != holes || island) {
        std::fprintf(stderr, "%zu holes built, the pattern has %zu%s\n", set.size(), holes, island ? "; an island" : "");
        std::abort();
      }
    }
  } catch (const jz::Error& e) {
    if (!e.isUserError()) std::abort();
  }
  return 0;
}

#include "pattern/default_ranges.h"

#include <cmath>

#include "core/error.h"
#include "pattern/pattern_registry.h"

namespace jz::pattern {
namespace {

bool builds(const PatternInfo& info, const std::string& name, double value, bool integer) {
  PatternInput in;
  std::vector<std::string> warnings;
  in.warnings = &warnings;
  try {
    in.params = resolveParams(info, {{name, integer ? std::round(value) : value}});
    return !buildPattern(info.id, in).empty();
  } catch (const Error& e) {
    if (e.code() == ErrorCode::Internal) throw;
    return false;
  }
}

}  // namespace

std::vector<BuildableRange> buildableRanges(const PatternInfo& info, int scanSteps, int bisectSteps) {
  std::vector<BuildableRange> out;
  // A free line builds from its points only; a region pattern needs its region: their
  // layouts are the user's, not the defaults'.
  if (info.points == PointsUse::Stroke || info.needsRegion || info.id == "svg") return out;
  for (const ParamSpec& s : info.params) {
    if (s.name == "min_width" || s.name == "check") continue;
    if (!builds(info, s.name, s.defaultValue, s.integer)) continue;
    BuildableRange r{s.name, s.defaultValue, s.defaultValue, false};
    // Walk out from the default in scanSteps steps each way; the first that fails bounds the
    // run, and a bisection between it and the last that built finds the end.
    auto extend = [&](double& end, double limit) {
      const double step = (limit - s.defaultValue) / scanSteps;
      if (step == 0) return true;
      for (int i = 1; i <= scanSteps; ++i) {
        const double v = s.defaultValue + step * i;
        if (builds(info, s.name, v, s.integer)) {
          end = v;
          continue;
        }
        double good = end, bad = v;
        for (int k = 0; k < bisectSteps && (!s.integer || std::abs(bad - good) > 1); ++k) {
          const double mid = s.integer ? std::round(0.5 * (good + bad)) : 0.5 * (good + bad);
          if (mid == good || mid == bad) break;
          (builds(info, s.name, mid, s.integer) ? good : bad) = mid;
        }
        end = good;
        return false;
      }
      return true;
    };
    const bool low = extend(r.lo, s.minValue);
    const bool high = extend(r.hi, s.maxValue);
    r.whole = low && high;
    if (s.integer) r.lo = std::round(r.lo), r.hi = std::round(r.hi);
    out.push_back(r);
  }
  return out;
}

}  // namespace jz::pattern

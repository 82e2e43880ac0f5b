#include "pattern/param_range.h"

#include <cmath>
#include <string>

#include "core/error.h"
#include "pattern/pattern_registry.h"

namespace jz::pattern {

std::vector<ValueRange> acceptedValues(std::string_view id, const PatternInput& input, std::string_view name,
                                       int samples) {
  const PatternInfo& info = patternInfo(id);
  const ParamSpec* spec = findParam(info, name);
  if (!spec)
    throw Error(ErrorCode::InvalidArgument, "pattern '" + std::string(id) + "' has no parameter '" + std::string(name) + "'");
  PatternInput in = input;
  std::vector<std::string> warnings;  // params.check = 1: findings are not refusals
  in.warnings = &warnings;
  // The parameters the caller gave stay given; name is given too, at each probe.
  ParamValues given;
  if (input.params.pattern() == info.id)
    for (const auto& [k, x] : input.params.values())
      if (input.params.given(k)) given[k] = x;
  auto accepted = [&](double v) {
    given[spec->name] = v;
    in.params = resolveParams(info, given);  // v is within the schema's range
    try {
      (void)buildPattern(id, in);
      return true;
    } catch (const Error& e) {
      if (!e.isUserError()) throw;
      return false;
    }
  };
  // The probes: every whole number of a count (at most 200 of them), else evenly spread.
  std::vector<double> at;
  if (spec->integer && spec->maxValue - spec->minValue <= 200) {
    for (double v = std::ceil(spec->minValue); v <= spec->maxValue; v += 1) at.push_back(v);
  } else {
    const int n = std::max(samples, 2);
    for (int k = 0; k < n; ++k) {
      double v = spec->minValue + (spec->maxValue - spec->minValue) * double(k) / double(n - 1);
      if (spec->integer) v = std::round(v);
      at.push_back(v);
    }
  }
  std::vector<bool> ok(at.size());
  for (std::size_t k = 0; k < at.size(); ++k) ok[k] = accepted(at[k]);
  // Between an accepted and a refused probe the change is found by bisection (not for counts:
  // their probes are the values).
  const double eps = 1e-4 * (spec->maxValue - spec->minValue);
  auto edge = [&](double good, double bad) {
    if (spec->integer) return good;
    while (std::abs(bad - good) > eps) {
      const double mid = 0.5 * (good + bad);
      (accepted(mid) ? good : bad) = mid;
    }
    return good;
  };
  std::vector<ValueRange> out;
  for (std::size_t k = 0; k < at.size(); ++k) {
    if (!ok[k]) continue;
    ValueRange r;
    r.lo = k > 0 && !ok[k - 1] ? edge(at[k], at[k - 1]) : at[k];
    std::size_t j = k;
    while (j + 1 < at.size() && ok[j + 1]) ++j;
    r.hi = j + 1 < at.size() ? edge(at[j], at[j + 1]) : at[j];
    out.push_back(r);
    k = j;
  }
  return out;
}

std::optional<ValueRange> rangeHolding(const std::vector<ValueRange>& ranges, double v) {
  for (const ValueRange& r : ranges)
    if (r.contains(v)) return r;
  return std::nullopt;
}

}  // namespace jz::pattern

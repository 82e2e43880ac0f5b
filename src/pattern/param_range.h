#pragma once
// The values of one parameter a pattern accepts given the others: buildPattern refuses many
// combinations inside the schema's ranges ("w_e is too small for l_w and gap: the crescents
// would overlap", "the gap must be smaller than half the mouth width"), so the valid range of
// a parameter depends on the rest. Found by asking the builder: the schema's range sampled
// (every whole number of a count), each change between accepted and refused refined by
// bisection. A build costs tens of microseconds to a millisecond, a parameter's range a few
// dozen builds. The viewer's sliders offer these ranges; `jianzhi patterns --json` may
// publish them at the defaults.
#include <optional>
#include <string_view>
#include <vector>

#include "pattern/pattern_input.h"

namespace jz::pattern {

struct ValueRange {
  double lo = 0, hi = 0;  // both accepted
  [[nodiscard]] bool contains(double v) const { return v >= lo && v <= hi; }
};

/// The values of parameter `name` of pattern id that buildPattern(id, input) accepts, with
/// input.params giving the other parameters: sorted, disjoint ranges whose ends are accepted
/// values (each found within 1e-4 of the schema's range of a change to refused), empty when
/// none is. samples: points probed across the range (a count: each whole number, up to 200).
/// Throws jz::Error for an unknown pattern or parameter.
std::vector<ValueRange> acceptedValues(std::string_view id, const PatternInput& input, std::string_view name,
                                       int samples = 33);

/// The range of ranges that holds v, or nullopt (v is refused).
std::optional<ValueRange> rangeHolding(const std::vector<ValueRange>& ranges, double v);

}  // namespace jz::pattern

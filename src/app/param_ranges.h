#pragma once
// The ranges the editor's sliders offer: of each parameter, the values the pattern accepts
// given the others (pattern/param_range.h), at the placement's scale (the minimum feature is
// model units), so that a slider never offers a value that will be refused for the parameters
// alone. Kept for the last few parameter sets, and not made again while a slider is held (a
// slider's range depends on the other parameters only).
#include <map>
#include <string>
#include <vector>

#include "pattern/param_range.h"
#include "scene/scene.h"

namespace jz::app {

using AcceptedRanges = std::map<std::string, std::vector<pattern::ValueRange>>;

class ParamRanges {
 public:
  /// Each parameter's accepted values for p (empty for a pattern whose values cannot be
  /// resolved, or pattern "svg"). frozen: return the last result instead of computing one
  /// (a slider is held).
  const AcceptedRanges& of(const scene::Placement& p, bool frozen = false);

 private:
  struct Entry {
    scene::Placement key;
    AcceptedRanges ranges;
  };
  std::vector<Entry> cache_;  // newest last
  AcceptedRanges none_;
  const AcceptedRanges* last_ = &none_;
};

/// acceptedValues for every parameter of p's pattern, as the placement would build it.
AcceptedRanges acceptedRanges(const scene::Placement& p);

}  // namespace jz::app

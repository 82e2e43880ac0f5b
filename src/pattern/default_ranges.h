#pragma once
// Where a pattern's default layout stops building: for each parameter, with every other one
// at its default, the values around the default at which buildPattern succeeds (the motifs
// do not overlap, the rules of PatternInfo::constraints hold, the manufacturability check
// passes). What `patterns --json` publishes beside the ranges, so that a slider or a script
// can stay where the pattern is not refused. Found by building: a scan of the range, then a
// bisection at each end of the run that holds the default.
#include <string>
#include <vector>

#include "pattern/param_schema.h"

namespace jz::pattern {

struct BuildableRange {
  std::string name;
  double lo = 0, hi = 0;  // buildable from lo to hi (within the schema's [min, max])
  bool whole = false;     // the schema's whole range builds (as far as the scan saw)
};

/// One entry per parameter of info whose default builds, except min_width and check, and
/// none for patterns that need input to build (points of a stroke, a region, an SVG design).
/// scanSteps: samples of each range; bisectSteps: refinement at each end.
std::vector<BuildableRange> buildableRanges(const PatternInfo& info, int scanSteps = 12, int bisectSteps = 10);

}  // namespace jz::pattern

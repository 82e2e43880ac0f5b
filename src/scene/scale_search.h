#pragma once
// The largest scale at which a placement that does not fit can be cut where it is: what a
// "does not fit" message suggests instead of a guess. A bisection over the placement's scale,
// each step a whole placement (region, chart, cut plan) on the given mesh.
#include <optional>
#include <string>

#include "scene/place_pattern.h"
#include "scene/scene.h"
#include "surface/mesh.h"

namespace jz::scene {

struct ScaleSearch {
  std::optional<double> fits;  // the largest scale found that fits (below p.scale), if any
  double smallestTried = 0;    // the search went down to this scale
  int trials = 0;              // placements tried
};

/// Halves p.scale until the placement fits (at most maxHalvings times), then bisects between
/// the last scale that failed and the first that fit (refineSteps times). Whether it fits is
/// preparePlacement + trim::planCut succeeding; a placement error other than "does not fit"
/// (a parameter out of range, a mesh defect) counts as not fitting.
ScaleSearch largestFittingScale(const surface::Mesh& mesh, const Placement& p, const SurfaceAnchor& anchor,
                                const PlaceOptions& options, int maxHalvings = 7, int refineSteps = 5);

/// The clause a message gets from a search: "the largest scale that fits at this anchor is
/// about 0.42 (now 1)" or "no scale down to 0.0078 fits at this anchor (now 1): move it".
std::string scaleAdvice(const ScaleSearch& s, double scale);

/// message with the advice put after its first clause (the text up to the first ": " or
/// "; "), so that what the user can do comes before the diagnostics.
std::string withScaleAdvice(const std::string& message, const std::string& advice);

}  // namespace jz::scene

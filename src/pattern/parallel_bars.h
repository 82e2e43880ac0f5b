#pragma once
// The n-parallel-bars template of the grouped crescent patterns (§3.1, Fig. 4a): `count` bars of
// constant length l_s crossing a central line at spacing d_s (measured along the line), each
// turned by θ_s from the line's direction (θ_s = 90° makes them perpendicular). The central line
// is the x axis through the anchor, or a natural spline through the user's points (§4.2).
#include <vector>

#include "core/math.h"

namespace jz::pattern {

struct Bar {
  Vec2 a, b;  // a crescent mapped onto the bar goes from a to b and bulges to the left
};

struct ParallelBars {
  int count = 7;
  double spacing = 0.12;     // d_s, along the central line
  double length = 0.5;       // l_s
  double angle = kPi / 2;    // θ_s, radians, from the central line's direction
};

/// Bars centred on the central line, symmetric about its midpoint (the anchor for the straight
/// default). centralLine: empty for the x axis, else >= 2 points (pattern units); bars beyond
/// the ends of a curved line are dropped.
std::vector<Bar> parallelBars(const ParallelBars& t, const std::vector<Vec2>& centralLine);

}  // namespace jz::pattern

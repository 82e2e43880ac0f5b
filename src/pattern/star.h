#pragma once
// The n-fold star template of the circular patterns (§3.1, Fig. 5): n rotational axes through
// the centre, the first at angle `rotation`. Each on-axis crescent has its base p1 p2 mapped onto
// its axis (as crescents are mapped onto the bars of Fig. 4), starting at distance d_c from the
// centre and bulging counter-clockwise, so the crescents swirl around the centre with exact
// n-fold rotational symmetry.
#include <vector>

#include "core/math.h"
#include "pattern/parallel_bars.h"

namespace jz::pattern {

struct StarTemplate {
  int n = 8;
  double distance = 0.08;  // d_c: centre to the inner end of each crescent base
  double length = 0.4;     // l_cs: the crescent base along the axis
  double rotation = kPi / 2;
};

/// Unit direction of axis k.
Vec2 starAxis(const StarTemplate& t, int k);
/// The n crescent bases: from d_c·axis to (d_c + l_cs)·axis (crescent bulges to the left).
std::vector<Bar> starSlots(const StarTemplate& t);

}  // namespace jz::pattern

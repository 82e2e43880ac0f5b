#pragma once
// The template of grouped crescents in an irregular region (§3.1, Fig. 4b; the Door God's
// armour): parallel bars at orientation θ_s and spacing d_s cover the region, each extended to
// the region's border (a bar that crosses a concave region several times gives several
// intervals). Crescent positions along each bar subdivide it by l_cs; every other bar is offset by
// half a step, so the rows interleave like scales. Only crescents that lie entirely inside the
// region are kept.
#include <vector>

#include "core/math.h"
#include "geom2/polygon.h"
#include "pattern/parallel_bars.h"

namespace jz::pattern {

struct RegionBars {
  double angle = 0.0;     // θ_s, radians: direction of the bars (0 = along +x)
  double spacing = 0.1;   // d_s, between bars
  double step = 0.16;     // l_cs, crescent slot along a bar (crescent base = step − gap)
  double gap = 0.03;      // paper bridge between neighbouring horns on a bar
};

/// The bars clipped to the region: one Bar per interval inside it, in bar order. barIndex
/// receives the index of the (infinite) bar each interval belongs to.
std::vector<Bar> regionBarIntervals(const RegionBars& t, const geom2::Loop& region,
                                    std::vector<int>* barIndex = nullptr);

/// The crescent bases (segments a -> b, crescent bulging to the left, i.e. towards +normal of
/// the bar direction) placed on the bars: slot k of bar j covers [k·step + phase_j, (k+1)·step +
/// phase_j] along the bar, phase_j = (j odd ? step/2 : 0), and the base is the slot shrunk by
/// gap/2 at both ends.
std::vector<Bar> regionCrescentSlots(const RegionBars& t, const geom2::Loop& region);

/// True if every vertex of loop is inside region and no region vertex is inside loop (for the
/// pattern sizes here equivalent to loop ⊂ region).
bool loopInside(const geom2::Loop& loop, const geom2::Loop& region);

}  // namespace jz::pattern

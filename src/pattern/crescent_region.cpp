// Grouped crescents in an irregular region (GCP2, §3.1, Fig. 4b, the Door God's armour).
#include <algorithm>
#include <cmath>

#include "geom2/boolean.h"
#include "pattern/common_params.h"
#include "pattern/crescent.h"
#include "pattern/named_patterns.h"
#include "pattern/region_bars.h"

namespace jz::pattern {

geom2::Loop defaultRegion() {
  // An irregular, slightly concave blob about 1.3 x 1 units around the anchor, used when no
  // region is given (the gallery and `jianzhi patterns` defaults).
  geom2::Loop r;
  const int n = 96;
  for (int i = 0; i < n; ++i) {
    const double a = 2 * kPi * i / n;
    const double rad = 0.52 + 0.09 * std::cos(3 * a + 0.4) + 0.06 * std::sin(2 * a);
    r.push_back({1.2 * rad * std::cos(a), rad * std::sin(a)});
  }
  return r;
}

PatternInfo crescentRegionInfo() {
  PatternInfo info{"crescent-region",
                   "Grouped crescents filling an irregular region (GCP2)",
                   "Fig. 4b: bars at angle theta_s and spacing d_s extended to the border of the "
                   "region; crescents of slot l_cs along each bar, every other bar offset by "
                   "half a slot (scale-like armour). Crescents that do not fit wholly inside "
                   "the region are dropped; crescents that overlap or touch (bars closer than "
                   "the crescents are tall) are refused. The region is the chart of a boundary "
                   "drawn on the model (region mode boundary), or the `points` as a polygon in pattern units "
                   "(a flat sheet); without either a built-in blob is used.",
                   {
                       common::barSpacing(0.1),
                       // Not a crescent's base (common::crescentLength): the slot a crescent and a gap take.
                       {"l_cs", "crescent slot along a bar (base = l_cs - gap)", "model units", 0.16, 0.02, 1.0},
                       {"theta_s", "bar direction (0 = +x)", "degrees", 0, -180, 180},
                       common::camber(0.3),
                       common::crescentWidth(0.03),
                       common::gap(0.03, "paper bridge between neighbouring horns on a bar"),
                   }};
  info.needsRegion = true;
  info.points = PointsUse::Outline;
  info.overlapAdvice = "make d_s or the gap larger, or camber or l_w smaller";
  info.constraints = {"gap < l_cs: a crescent's base (l_cs - gap) is longer than zero"};
  return info;
}

PatternBuild buildCrescentRegion(const BuildContext& ctx) {
  ctx.requireWidth(ctx["l_w"], "the crescent width l_w");
  if (!ctx.input->region.empty() && !ctx.input->points.empty())
    ctx.fail("give the region either as points or from a drawn boundary, not both");
  geom2::Loop region = !ctx.input->region.empty()   ? ctx.input->region
                       : !ctx.input->points.empty() ? geom2::Loop(ctx.input->points)
                                                    : defaultRegion();
  if (region.size() < 3 || !geom2::isSimple(region))
    ctx.fail("the region must be a simple polygon with at least 3 vertices");
  if (geom2::signedArea(region) < 0) std::reverse(region.begin(), region.end());
  const double margin = ctx.input->regionMargin;
  const RegionBars t{ctx["theta_s"] * kPi / 180.0, ctx["d_s"], ctx["l_cs"], ctx["gap"]};
  const double base = t.step - t.gap;
  if (base <= 0) ctx.fail("the horn gap must be smaller than the slot l_cs");
  PatternBuild b;
  const geom2::Loop local = crescent({base, ctx["camber"] * base, ctx["l_w"]}, ctx.tol);
  for (const Bar& slot : regionCrescentSlots(t, region)) {
    geom2::Loop c = placeOnSegment(local, slot.a, slot.b);
    if (!loopInside(c, region)) continue;
    bool clear = true;  // every vertex at least margin from the outline
    for (std::size_t i = 0; clear && margin > 0 && i < c.size(); ++i)
      for (std::size_t k = 0; k < region.size(); ++k)
        if (geom2::pointSegmentDistance(c[i], region[k], region[(k + 1) % region.size()]) < margin) {
          clear = false;
          break;
        }
    if (clear) b.loops.push_back(std::move(c));
  }
  if (b.loops.empty()) ctx.fail("no crescent fits inside the region");
  // Armour scales: each crescent a hole of its own, paper all around it. Bars closer than
  // the crescents are tall make the rows overlap, and thousands of overlapping crescents
  // merged into one hole took CGAL's exact union over a minute under UBSan (fuzz_pattern
  // timed out); refused here, before any union, naming two of them.
  if (const auto met = geom2::firstLoopsThatMeet(b.loops)) {
    const geom2::Box2 p = geom2::bounds(b.loops[met->first]), q = geom2::bounds(b.loops[met->second]);
    const Vec2 near = 0.25 * (p.lo + p.hi + q.lo + q.hi);
    ctx.fail("crescents " + std::to_string(met->first + 1) + " and " + std::to_string(met->second + 1) + " of " +
             std::to_string(b.loops.size()) + " overlap or touch near (" + formatNumber(near.x) + ", " +
             formatNumber(near.y) + "): each needs paper around it; make the bar spacing d_s = " +
             formatNumber(ctx["d_s"]) + " or the gap larger, or camber or l_w smaller");
  }
  for (const Bar& bar : regionBarIntervals(t, region)) b.guides.push_back({bar.a, bar.b});
  std::vector<Vec2> border = region;
  border.push_back(region.front());
  b.guides.push_back(border);
  return b;
}

}  // namespace jz::pattern

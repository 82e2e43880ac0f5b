#include "pattern/common_params.h"
#include "pattern/eye.h"

#include <algorithm>
#include <limits>

#include "pattern/circle_motif.h"
#include "pattern/cross.h"

namespace jz::pattern {

namespace {

std::vector<ParamSpec> crossParams() {
  return {
      {"l_e", "length of the cross line the crescents span (eye length)", "model units", 1.0, 0.1,
       3.0},
      {"w_e", "length of the perpendicular cross line (eye opening, apex to apex)", "model units",
       0.5, 0.05, 3.0},
      common::crescentWidth(0.08, "crescent width across its apex p0"),
      common::gap(0.03, "paper bridge between the two crescents' horns"),
  };
}

/// Minimum distance from point c to the boundary of any loop.
double clearance(const std::vector<geom2::Loop>& loops, const Vec2& c) {
  double d = std::numeric_limits<double>::max();
  for (const geom2::Loop& l : loops)
    for (std::size_t i = 0; i < l.size(); ++i)
      d = std::min(d, geom2::pointSegmentDistance(c, l[i], l[(i + 1) % l.size()]));
  return d;
}

std::vector<geom2::Loop> crescents(const BuildContext& ctx, double rotation) {
  const double w = ctx["w_e"], gap = ctx["gap"];
  if (w <= gap)
    ctx.fail("the cross line w_e = " + formatNumber(w) + " must be longer than the horn gap " +
             formatNumber(gap));
  ctx.requireWidth(ctx["l_w"], "the crescent width l_w");
  // The inner curve of each crescent, (h − l_w/2)·f above its base, must not cross the base
  // line towards the other crescent; then the two stay at least `gap` apart everywhere.
  if (w < gap + ctx["l_w"])
    ctx.fail("w_e = " + formatNumber(w) + " is too small for l_w = " + formatNumber(ctx["l_w"]) +
             " and gap = " + formatNumber(gap) + ": the crescents would overlap (need w_e >= " +
             formatNumber(gap + ctx["l_w"]) + ")");
  return crossCrescents({ctx["l_e"], w, rotation}, ctx["l_w"], gap, ctx.tol);
}

}  // namespace

PatternInfo eye1Info() {
  PatternInfo info{"eye1", "Eye (circle and two crescents)",
                   "Fig. 2/6: a cross template l_e x w_e with a circle of radius r_e at its centre "
                   "and two crescents above and below it.",
                   crossParams()};
  info.overlapAdvice = "make l_w or r_e smaller, or w_e or gap larger";
  info.constraints = {"w_e > gap: the cross line is longer than the horn gap",
                      "w_e >= gap + l_w: else the crescents would overlap",
                      "r_e <= (distance from the centre to the crescents) - min_width: the pupil keeps a paper "
                      "bridge to the crescents"};
  info.params.insert(info.params.begin() + 2,
                     ParamSpec{"r_e", "radius of the centre circle (pupil)", "model units", 0.1,
                               0.005, 0.5});
  return info;
}

PatternBuild buildEye1(const BuildContext& ctx) {
  PatternBuild b;
  b.loops = crescents(ctx, 0.0);
  const double r = ctx["r_e"];
  ctx.requireWidth(2 * r, "the circle diameter 2 r_e");
  // The circle is a separate hole: it must not touch the crescents (paper bridge >= minFeature).
  const double room = clearance(b.loops, Vec2(0));
  if (geom2::contains(b.loops[0], Vec2(0)) || geom2::contains(b.loops[1], Vec2(0)) ||
      room - r < ctx.minFeature)
    ctx.fail("the centre circle r_e = " + formatNumber(r) + " leaves less than the minimum " +
             "feature size " + formatNumber(ctx.minFeature) +
             " of paper to the crescents; r_e must be at most " +
             formatNumber(std::max(0.0, room - ctx.minFeature)) + " for these l_e, w_e, l_w");
  b.names = {"the upper crescent", "the lower crescent"};
  b.add(circleMotif(Vec2(0), r, ctx.tol), "the pupil");
  b.guides = crossGuides({ctx["l_e"], ctx["w_e"], 0.0});
  return b;
}

PatternInfo eye2Info() {
  PatternInfo info{"eye2", "Eye (two crescents, rotated template)",
                   "Fig. 2/6: the eye1 template rotated by 90 degrees, without the circle: two "
                   "crescents left and right of the centre.",
                   crossParams()};
  info.overlapAdvice = "make l_w smaller, or w_e or gap larger";
  info.constraints = {"w_e > gap: the cross line is longer than the horn gap",
                      "w_e >= gap + l_w: else the crescents would overlap"};
  return info;
}

PatternBuild buildEye2(const BuildContext& ctx) {
  PatternBuild b;
  b.loops = crescents(ctx, 0.5 * kPi);
  b.names = {"the left crescent", "the right crescent"};
  b.guides = crossGuides({ctx["l_e"], ctx["w_e"], 0.5 * kPi});
  return b;
}

}  // namespace jz::pattern

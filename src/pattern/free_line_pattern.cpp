// Free line pattern (§3.4): a tapered stroke along a spline through the user's points.
#include "pattern/free_line.h"
#include "pattern/named_patterns.h"

namespace jz::pattern {

PatternInfo freeLineInfo() {
  PatternInfo info{"free-line",
                   "Free line",
                   "§3.4: a stroke of width w_f along a natural spline through the control "
                   "points, tapering to sharp tips over the first and last `taper` of its "
                   "length. Without points a built-in S-stroke is used.",
                   {
                       {"w_f", "stroke width", "model units", 0.05, 0.002, 0.5},
                       {"taper", "fraction of the length that tapers at each end", "ratio", 0.3,
                        0.02, 0.5},
                   }};
  info.points = PointsUse::Stroke;
  return info;
}

PatternBuild buildFreeLine(const BuildContext& ctx) {
  ctx.requireWidth(ctx["w_f"], "the stroke width w_f");
  std::vector<Vec2> pts = ctx.input->points;
  if (pts.empty()) pts = {{-0.5, -0.1}, {-0.2, 0.12}, {0.15, -0.1}, {0.5, 0.1}};
  if (pts.size() < 2) ctx.fail("a free line needs at least 2 control points");
  for (std::size_t i = 1; i < pts.size(); ++i)
    if (glm::length(pts[i] - pts[i - 1]) <= ctx.tol)
      ctx.fail("control points " + std::to_string(i - 1) + " and " + std::to_string(i) +
               " coincide");
  const FreeLineParams p{ctx["w_f"], ctx["taper"]};
  const NaturalSpline2 skeleton(pts);
  const double rmin = minCurvatureRadius(skeleton);
  if (rmin < 0.5 * p.width)
    ctx.fail("the skeleton bends with radius " + formatNumber(rmin) +
             ", tighter than half the stroke width " + formatNumber(0.5 * p.width));
  PatternBuild b;
  b.loops.push_back(freeLine(pts, p, ctx.tol));
  if (!geom2::isSimple(b.loops.back()))
    ctx.fail("the stroke crosses itself; move the control points apart");
  b.guides.push_back(sampleCurve([&](double u) { return skeleton.at(u); }, 0,
                                 skeleton.paramLength(), ctx.tol));
  return b;
}

}  // namespace jz::pattern

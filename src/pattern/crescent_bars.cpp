// Grouped crescents in a region of constant width (GCP1, §3.1, Fig. 4a): one crescent mapped
// onto each bar of an n-parallel-bars template.
#include "pattern/common_params.h"
#include "pattern/crescent.h"
#include "pattern/named_patterns.h"
#include "pattern/parallel_bars.h"
#include "pattern/spline.h"

namespace jz::pattern {

PatternInfo crescentBarsInfo() {
  PatternInfo info{"crescent-bars",
                   "Grouped crescents on parallel bars (GCP1)",
                   "Fig. 4a: count bars of length l_s, spacing d_s and orientation theta_s "
                   "across a central line (the x axis, or a spline through the given points), "
                   "with a crescent mapped onto each bar; anchor at the middle of the line.",
                   {
                       {"count", "number of bars", "count", 7, 1, 200, true},
                       common::barSpacing(0.12, "bar spacing along the central line"),
                       {"l_s", "bar length (= crescent base)", "model units", 0.5, 0.02, 3.0},
                       {"theta_s", "bar angle from the central line", "degrees", 90, 10, 170},
                       common::camber(0.2, "crescent camber h_cs / l_s"),
                       common::crescentWidth(0.05),
                   }};
  info.points = PointsUse::CentralLine;
  info.overlapAdvice = "make d_s larger, or l_w or camber smaller";
  return info;
}

PatternBuild buildCrescentBars(const BuildContext& ctx) {
  ctx.requireWidth(ctx["l_w"], "the crescent width l_w");
  const ParallelBars t{int(ctx["count"]), ctx["d_s"], ctx["l_s"], ctx["theta_s"] * kPi / 180.0};
  const std::vector<Vec2>& pts = ctx.input->points;
  if (pts.size() == 1) ctx.fail("a central line needs at least 2 points");
  for (std::size_t i = 1; i < pts.size(); ++i)
    if (glm::length(pts[i] - pts[i - 1]) <= ctx.tol)
      ctx.fail("central line points " + std::to_string(i - 1) + " and " + std::to_string(i) +
               " coincide");
  PatternBuild b;
  const double h = ctx["camber"] * t.length;
  const geom2::Loop local = crescent({t.length, h, ctx["l_w"]}, ctx.tol);
  for (const Bar& bar : parallelBars(t, ctx.input->points)) {
    b.add(placeOnSegment(local, bar.a, bar.b), "crescent " + std::to_string(b.loops.size() + 1));
    b.guides.push_back({bar.a, bar.b});
  }
  if (b.loops.empty()) ctx.fail("no bar fits on the central line");
  if (ctx.input->points.size() >= 2) {
    const NaturalSpline2 line(ctx.input->points);
    b.guides.push_back(
        sampleCurve([&](double u) { return line.at(u); }, 0, line.paramLength(), ctx.tol));
  }
  else
    b.guides.push_back({Vec2(-0.5 * (t.count - 1) * t.spacing - 0.1, 0),
                        Vec2(0.5 * (t.count - 1) * t.spacing + 0.1, 0)});
  return b;
}

}  // namespace jz::pattern

// Saw-toothed pattern (STP, §3.3, Fig. 7): triangles on a crescent-shaped skeleton (comb
// template), unioned with the crescent they stand on.
#include "pattern/common_params.h"
#include "pattern/comb.h"
#include "pattern/free_line.h"
#include "pattern/named_patterns.h"
#include "pattern/spline.h"

namespace jz::pattern {

PatternInfo sawtoothInfo() {
  PatternInfo info{"sawtooth",
          "Saw-toothed pattern (fur)",
          "Fig. 7: a crescent back of base l_cs with n_t triangles (base w_t, height h_t) "
          "standing on its outer curve like the teeth of a comb; anchor at the middle of the "
          "base. Given a central line (points, or a strip drawn on the model), the back follows "
          "it: a crescent-wide band along the spline, the teeth on its left side (fur along a "
          "body line).",
          {
              common::crescentLength(1.0, "crescent back: base length"),
              common::camber(0.25, "crescent back: camber h_cs / l_cs"),
              common::crescentWidth(0.1, "crescent back: width across its apex"),
              {"n_t", "number of teeth (density)", "count", 9, 1, 80, true},
              common::toothWidth(0.08, "tooth base width"),
              common::toothHeight(0.12, "tooth height"),
          }};
  info.overlapAdvice = "make w_t smaller or n_t smaller";
  info.constraints = {"w_t <= 0.2 * l_cs when n_t > 1: the end teeth stand on the back, not past its horns "
                      "(the teeth span the middle 80% of the back)"};
  info.points = PointsUse::CentralLine;
  return info;
}

PatternBuild buildSawtooth(const BuildContext& ctx) {
  ctx.requireWidth(ctx["l_w"], "the crescent width l_w");
  ctx.requireWidth(ctx["w_t"], "the tooth base w_t");
  CombTemplate t;
  t.back = {ctx["l_cs"], ctx["camber"] * ctx["l_cs"], ctx["l_w"]};
  t.count = int(ctx["n_t"]);
  t.toothWidth = ctx["w_t"];
  t.toothHeight = ctx["h_t"];
  if (t.count > 1 && t.toothWidth > 2 * (1 - t.span) * 0.5 * t.back.length)
    ctx.fail("the end teeth (w_t = " + formatNumber(t.toothWidth) + ") stick out past the horns "
             "of the back; w_t must be at most " +
             formatNumber(2 * (1 - t.span) * 0.5 * t.back.length) + " for l_cs = " +
             formatNumber(t.back.length));
  PatternBuild b;
  const std::vector<Vec2>& pts = ctx.input->points;
  if (pts.size() == 1) ctx.fail("a central line needs at least 2 points");
  for (std::size_t i = 1; i < pts.size(); ++i)
    if (glm::length(pts[i] - pts[i - 1]) <= ctx.tol)
      ctx.fail("central line points " + std::to_string(i - 1) + " and " + std::to_string(i) + " coincide");
  if (pts.size() >= 2) {
    // Along the line: the back's width is the crescent's (l_w at the middle, horns at the ends).
    const NaturalSpline2 line(pts);
    const double len = line.paramLength();
    const std::function<double(double)> width = [&](double u) {
      return t.back.width * crescentProfile(std::abs(2 * u / len - 1));
    };
    // Tighter than the back's half width, the band folds over itself; teeth crowding into a
    // bend are the manufacturability check's (an island of paper between them is refused).
    if (const double r = minCurvatureRadius(line); r < 0.5 * t.back.width)
      ctx.fail("the central line bends with radius " + formatNumber(r) + ", tighter than the back's half width " +
               formatNumber(0.5 * t.back.width));
    b.add(bandAlong(line, width, ctx.tol), "the back");
    if (!geom2::isSimple(b.loops.back())) ctx.fail("the back crosses itself; move the central line's points apart");
    for (geom2::Loop& tooth : combTeethAlong(line, width, t)) b.add(std::move(tooth), "tooth " + std::to_string(b.loops.size()));
    b.hole.assign(b.loops.size(), 0);
    b.guides.push_back(sampleCurve([&](double u) { return line.at(u); }, 0, len, ctx.tol));
    return b;
  }
  // One hole: the teeth stand on the back and are united with it.
  b.add(crescent(t.back, ctx.tol), "the back");
  for (geom2::Loop& tooth : combTeeth(t)) b.add(std::move(tooth), "tooth " + std::to_string(b.loops.size()));
  b.hole.assign(b.loops.size(), 0);
  b.guides.push_back(combSkeleton(t, ctx.tol));
  return b;
}

}  // namespace jz::pattern

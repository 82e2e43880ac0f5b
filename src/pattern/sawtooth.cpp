// Saw-toothed pattern (STP, §3.3, Fig. 7): triangles on a crescent-shaped skeleton (comb
// template), unioned with the crescent they stand on.
#include "pattern/common_params.h"
#include "pattern/comb.h"
#include "pattern/named_patterns.h"

namespace jz::pattern {

PatternInfo sawtoothInfo() {
  PatternInfo info{"sawtooth",
          "Saw-toothed pattern (fur)",
          "Fig. 7: a crescent back of base l_cs with n_t triangles (base w_t, height h_t) "
          "standing on its outer curve like the teeth of a comb; anchor at the middle of the "
          "base.",
          {
              common::crescentLength(1.0, "crescent back: base length"),
              common::camber(0.25, "crescent back: camber h_cs / l_cs"),
              common::crescentWidth(0.1, "crescent back: width across its apex"),
              {"n_t", "number of teeth (density)", "count", 9, 1, 80, true},
              {"w_t", "tooth base width", "model units", 0.08, 0.005, 0.5},
              {"h_t", "tooth height", "model units", 0.12, 0.005, 1.0},
          }};
  info.overlapAdvice = "make w_t smaller or n_t smaller";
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
  // One hole: the teeth stand on the back and are united with it.
  b.add(crescent(t.back, ctx.tol), "the back");
  for (geom2::Loop& tooth : combTeeth(t)) b.add(std::move(tooth), "tooth " + std::to_string(b.loops.size()));
  b.hole.assign(b.loops.size(), 0);
  b.guides.push_back(combSkeleton(t, ctx.tol));
  return b;
}

}  // namespace jz::pattern

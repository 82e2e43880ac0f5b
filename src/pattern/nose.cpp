// Nose. The paper shows two noses in Fig. 2 but omits their construction ("trivial"); this one
// is our design from the same motifs, in the spirit of Fig. 2: two nostril circles, each hugged
// from outside by a crescent wing bulging away from it, and a tall narrow triangle above them for
// the bridge of the nose, all separate holes with paper bridges of `gap` between them.
#include <algorithm>

#include "pattern/common_params.h"
#include "pattern/circle_motif.h"
#include "pattern/crescent.h"
#include "pattern/named_patterns.h"
#include "pattern/triangle_motif.h"

namespace jz::pattern {

PatternInfo noseInfo() {
  PatternInfo info{"nose",
          "Nose (nostrils, wings and bridge)",
          "Our design (the paper omits it): nostril circles r_n at +-w_n/2, crescent wings of "
          "length l_cs outside them, and a triangle w_b x h_b above for the bridge; anchor "
          "between the nostrils.",
          {
              {"w_n", "distance between the nostril centres", "model units", 0.4, 0.05, 3.0},
              {"r_n", "nostril radius", "model units", 0.05, 0.005, 1.0},
              common::crescentLength(0.3, "wing crescent length"),
              common::camber(0.3, "wing crescent camber"),
              common::crescentWidth(0.05, "wing crescent width"),
              {"w_b", "bridge triangle base", "model units", 0.1, 0.005, 1.0},
              {"h_b", "bridge triangle height", "model units", 0.35, 0.005, 3.0},
              common::gap(0.03),
          }};
  info.overlapAdvice = "make gap or w_n larger, or r_n, l_w, camber or w_b smaller";
  return info;
}

PatternBuild buildNose(const BuildContext& ctx) {
  const double wn = ctx["w_n"], rn = ctx["r_n"], l = ctx["l_cs"], gap = ctx["gap"];
  ctx.requireWidth(ctx["l_w"], "the wing width l_w");
  ctx.requireWidth(2 * rn, "the nostril diameter 2 r_n");
  ctx.requireWidth(ctx["w_b"], "the bridge base w_b");
  PatternBuild b;
  const double h = ctx["camber"] * l;
  for (double side : {-1.0, 1.0}) {
    const Vec2 c(side * 0.5 * wn, 0);
    const std::string which = side < 0 ? "left" : "right";
    b.add(circleMotif(c, rn, ctx.tol), "the " + which + " nostril");
    // The wing's base is a vertical chord just outside the nostril; it bulges outwards.
    const double x0 = side * (0.5 * wn + rn + gap + std::max(0.0, 0.5 * ctx["l_w"] - h));
    const Vec2 lo(x0, -0.5 * l), hi(x0, 0.5 * l);
    // crescentOnSegment bulges to the left of a -> b: upwards bulges to -x, downwards to +x.
    b.add(side < 0 ? crescentOnSegment(lo, hi, h, ctx["l_w"], ctx.tol)
                   : crescentOnSegment(hi, lo, h, ctx["l_w"], ctx.tol),
          "the " + which + " wing");
  }
  const double yb = rn + gap;
  b.add(triangleAt(Vec2(0, yb), Vec2(0, 1), ctx["w_b"], ctx["h_b"]), "the bridge");
  b.guides.push_back({Vec2(-0.5 * wn, 0), Vec2(0.5 * wn, 0)});
  b.guides.push_back({Vec2(0, 0), Vec2(0, yb + ctx["h_b"])});
  return b;
}

}  // namespace jz::pattern

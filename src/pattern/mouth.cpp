// Mouth. The paper shows two mouths in Fig. 2 but omits their construction; this one is our
// design from the same motifs: a wide lower-lip crescent bulging down, an upper lip of two
// crescents bulging up that meet at the middle like a cupid's bow, and a small circle (dimple)
// beyond each corner. All pieces are separate holes, `gap` apart.
#include "pattern/common_params.h"
#include "pattern/circle_motif.h"
#include "pattern/crescent.h"
#include "pattern/named_patterns.h"

namespace jz::pattern {

PatternInfo mouthInfo() {
  PatternInfo info{"mouth",
          "Mouth (lips and dimples)",
          "Our design (the paper omits it): a lower-lip crescent of length w_m and camber c_l, "
          "an upper lip of two crescents of camber c_u, and dimple circles r_d at the corners; "
          "anchor at the middle of the mouth line.",
          {
              {"w_m", "mouth width (corner to corner)", "model units", 1.0, 0.1, 3.0},
              {"c_l", "lower lip camber", "ratio", 0.22, 0.0, 1.0},
              {"c_u", "upper lip camber (each half)", "ratio", 0.15, 0.0, 1.0},
              common::crescentWidth(0.06, "lip width across the apex"),
              {"r_d", "dimple radius", "model units", 0.03, 0.005, 0.5},
              common::gap(0.03),
          }};
  info.overlapAdvice = "make gap larger, or l_w, c_l, c_u or r_d smaller";
  info.constraints = {"gap < w_m / 2: the lips meet the corners on either side of the gap"};
  return info;
}

PatternBuild buildMouth(const BuildContext& ctx) {
  const double w = ctx["w_m"], lw = ctx["l_w"], gap = ctx["gap"], rd = ctx["r_d"];
  ctx.requireWidth(lw, "the lip width l_w");
  ctx.requireWidth(2 * rd, "the dimple diameter 2 r_d");
  if (gap >= 0.5 * w) ctx.fail("the gap must be smaller than half the mouth width");
  PatternBuild b;
  const double half = 0.5 * w, y = 0.5 * gap;
  // Lower lip: right corner -> left corner bulges down (left of the direction -x is -y).
  b.add(crescentOnSegment({half, -y}, {-half, -y}, ctx["c_l"] * w, lw, ctx.tol), "the lower lip");
  // Upper lip halves: corner -> middle (left half) and middle -> corner (right half) bulge up.
  const double lu = half - 0.5 * gap;
  b.add(crescentOnSegment({-half, y}, {-0.5 * gap, y}, ctx["c_u"] * lu, lw, ctx.tol), "the upper lip's left half");
  b.add(crescentOnSegment({0.5 * gap, y}, {half, y}, ctx["c_u"] * lu, lw, ctx.tol), "the upper lip's right half");
  for (double side : {-1.0, 1.0})
    b.add(circleMotif(Vec2(side * (half + gap + rd), 0), rd, ctx.tol),
          side < 0 ? "the left dimple" : "the right dimple");
  b.guides.push_back({Vec2(-half, 0), Vec2(half, 0)});
  return b;
}

}  // namespace jz::pattern

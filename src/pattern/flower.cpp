// Flower (§6, Fig. 13): n petals around a centre circle; length and width of the petals are the
// blooming animation's parameters.
#include <cmath>

#include "pattern/common_params.h"
#include "pattern/circle_motif.h"
#include "pattern/crescent.h"
#include "pattern/named_patterns.h"
#include "pattern/star.h"

namespace jz::pattern {

PatternInfo flowerInfo() {
  PatternInfo info{"flower",
          "Flower (blooming)",
          "§6 / Fig. 13: a centre circle r_c and n petals of length l_p and width w_p on the "
          "axes of an n-fold star, starting gap beyond the circle. A petal is a crescent motif "
          "of camber c_p (0 = a symmetric pointed lens); animate l_p and w_p to bloom.",
          {
              {"n", "number of petals", "count", 6, 3, 24, true},
              {"l_p", "petal length", "model units", 0.35, 0.02, 2.0},
              {"w_p", "petal width", "model units", 0.16, 0.005, 1.0},
              {"c_p", "petal camber (0 = straight lens)", "ratio", 0.0, 0.0, 0.5},
              {"r_c", "radius of the centre circle", "model units", 0.1, 0.005, 1.0},
              common::gap(0.03, "paper between the centre and the petals"),
              common::direction(90, "direction of the first petal (90 = up)"),
          }};
  info.overlapAdvice = "make w_p or c_p smaller, r_c + gap larger, or n smaller";
  return info;
}

PatternBuild buildFlower(const BuildContext& ctx) {
  ctx.requireWidth(ctx["w_p"], "the petal width w_p");
  ctx.requireWidth(2 * ctx["r_c"], "the centre diameter 2 r_c");
  const StarTemplate t{int(ctx["n"]), ctx["r_c"] + ctx["gap"], ctx["l_p"],
                       ctx["theta"] * kPi / 180.0};
  PatternBuild b;
  b.add(circleMotif(Vec2(0), ctx["r_c"], ctx.tol), "the centre circle");
  // A lens of camber 0: both curves ±(w_p/2)·f, sharp tips at both ends.
  const geom2::Loop petal = crescent({t.length, ctx["c_p"] * t.length, ctx["w_p"]}, ctx.tol);
  for (int k = 0; k < t.n; ++k) {
    const Vec2 d = starAxis(t, k);
    b.add(placeOnSegment(petal, t.distance * d, (t.distance + t.length) * d), "petal " + std::to_string(k + 1));
    b.guides.push_back({Vec2(0), (t.distance + t.length) * d});
  }
  return b;
}

}  // namespace jz::pattern

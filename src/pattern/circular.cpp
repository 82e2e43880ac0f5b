// Circular pattern (CP, §3.1, Fig. 5): crescents on the n axes of a star template.
#include <cmath>

#include "pattern/common_params.h"
#include "pattern/crescent.h"
#include "pattern/named_patterns.h"
#include "pattern/star.h"

namespace jz::pattern {

PatternInfo circularInfo() {
  PatternInfo info{"circular",
          "Circular pattern (crescents on an n-fold star)",
          "Fig. 5: n crescents on the axes of an n-fold star, each base starting d_c from the "
          "centre and bulging counter-clockwise (exact n-fold rotational symmetry); used for "
          "joints.",
          {
              {"n", "number of axes (and crescents)", "count", 8, 2, 32, true},
              {"d_c", "distance from the centre to the inner end of each crescent", "model units",
               0.08, 0.0, 2.0},
              common::crescentLength(0.4, "crescent base length along its axis"),
              common::camber(0.2),
              common::crescentWidth(0.05),
              common::direction(90, "direction of the first axis (0 = +x, 90 = up)"),
          }};
  info.overlapAdvice = "make l_w, camber or l_cs smaller, d_c larger, or n smaller";
  return info;
}

PatternBuild buildCircular(const BuildContext& ctx) {
  ctx.requireWidth(ctx["l_w"], "the crescent width l_w");
  const StarTemplate t{int(ctx["n"]), ctx["d_c"], ctx["l_cs"], ctx["theta"] * kPi / 180.0};
  PatternBuild b;
  const double h = ctx["camber"] * t.length;
  // One crescent built once and rotated n times: the symmetry is exact up to rounding.
  const geom2::Loop local = crescent({t.length, h, ctx["l_w"]}, ctx.tol);
  for (int k = 0; k < t.n; ++k) {
    const Vec2 d = starAxis(t, k);
    b.add(placeOnSegment(local, t.distance * d, (t.distance + t.length) * d), "crescent " + std::to_string(k + 1));
    b.guides.push_back({Vec2(0), (t.distance + t.length) * d});
  }
  return b;
}

}  // namespace jz::pattern

// The motifs of Fig. 2 placed on their own: a single crescent (§3.1, Fig. 3), a circle and a
// triangle (§3.3). The named patterns are built from these; an artist also wants one hole of
// one of them (a single eyebrow, a dot, a tooth) without a template around it.
#include <cmath>

#include "pattern/circle_motif.h"
#include "pattern/common_params.h"
#include "pattern/crescent.h"
#include "pattern/named_patterns.h"
#include "pattern/triangle_motif.h"

namespace jz::pattern {
namespace {

geom2::Loop rotated(geom2::Loop loop, double degrees) {
  if (degrees == 0) return loop;
  const double a = degrees * kPi / 180.0;
  for (Vec2& v : loop) v = rotate2(v, a);
  return loop;
}

}  // namespace

PatternInfo crescentInfo() {
  return {"crescent",
          "Crescent (a single crescent motif)",
          "Fig. 3: one crescent of base l_cs, skeleton height h_cs and width l_w across its "
          "apex, its base centred on the anchor and bulging towards theta; area 0.625 l_w l_cs.",
          {
              common::crescentLength(0.4, "base length p1 p2"),
              {"h_cs", "skeleton apex above the base", "model units", 0.08, 0.0, 3.0},
              common::crescentWidth(0.06, "width across the apex p0"),
              common::direction(90, "direction the crescent bulges to (90 = up)"),
          }};
}

PatternBuild buildCrescent(const BuildContext& ctx) {
  ctx.requireWidth(ctx["l_w"], "the crescent width l_w");
  PatternBuild b;
  // The local frame bulges to +y; theta 90 keeps it.
  b.add(rotated(crescent({ctx["l_cs"], ctx["h_cs"], ctx["l_w"]}, ctx.tol), ctx["theta"] - 90), "the crescent");
  b.guides.push_back({rotate2(Vec2(-0.5 * ctx["l_cs"], 0), (ctx["theta"] - 90) * kPi / 180.0),
                      rotate2(Vec2(0.5 * ctx["l_cs"], 0), (ctx["theta"] - 90) * kPi / 180.0)});
  return b;
}

PatternInfo circleInfo() {
  return {"circle",
          "Circle (a single round hole)",
          "The circle motif: a round hole of radius r centred on the anchor, sampled to the "
          "placement's tolerance (an inscribed polygon).",
          {{"r", "radius", "model units", 0.1, 0.005, 2.0}}};
}

PatternBuild buildCircle(const BuildContext& ctx) {
  ctx.requireWidth(2 * ctx["r"], "the circle diameter 2 r");
  PatternBuild b;
  b.add(circleMotif(Vec2(0), ctx["r"], ctx.tol), "the circle");
  return b;
}

PatternInfo triangleInfo() {
  return {"triangle",
          "Triangle (a single triangle motif)",
          "§3.3's triangle motif: an isosceles triangle of base w_t and height h_t, its base "
          "centred on the anchor and its apex towards theta; area w_t h_t / 2.",
          {
              common::toothWidth(0.2, "base width"),
              common::toothHeight(0.3, "height"),
              common::direction(90, "direction of the apex (90 = up)"),
          }};
}

PatternBuild buildTriangle(const BuildContext& ctx) {
  ctx.requireWidth(ctx["w_t"], "the base w_t");
  PatternBuild b;
  b.add(rotated(triangleMotif(ctx["w_t"], ctx["h_t"]), ctx["theta"] - 90), "the triangle");
  return b;
}

}  // namespace jz::pattern

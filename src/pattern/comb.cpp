#include "pattern/comb.h"

#include <algorithm>
#include <cmath>

#include "pattern/spline.h"

namespace jz::pattern {

namespace {

struct Curve {
  double half, amp, width;
  [[nodiscard]] Vec2 at(double x) const { return {x, amp * crescentProfile(x / half)}; }
  [[nodiscard]] Vec2 tangent(double x) const {
    const Vec2 d(1.0, amp * crescentProfileSlope(x / half) / half);
    return d / glm::length(d);
  }
  [[nodiscard]] double localWidth(double x) const { return width * crescentProfile(x / half); }
};

}  // namespace

std::vector<Vec2> combSkeleton(const CombTemplate& t, double tol) {
  const Curve c{0.5 * t.back.length, t.back.height + 0.5 * t.back.width, t.back.width};
  return sampleCurve([&](double x) { return c.at(x); }, -c.half, c.half, tol);
}

namespace {

// count teeth on an outer curve at(x), x in [x0, x1], spaced evenly by arc length, each
// pointing along the curve's left normal and pushed into the body by half its local width.
// byArc: the base corners half a tooth apart by arc length (a curve of any parameter), else by
// the parameter projected on the tangent (the crescent's x, the original construction).
template <class OuterCurve>
std::vector<geom2::Loop> teethOn(const OuterCurve& c, double x0, double x1, const CombTemplate& t, bool byArc) {
  // Arc-length table of the outer curve over the span.
  const int n = 512;
  std::vector<double> xs(n + 1), arc(n + 1, 0.0);
  for (int i = 0; i <= n; ++i) {
    xs[std::size_t(i)] = x0 + (x1 - x0) * i / n;
    if (i > 0)
      arc[std::size_t(i)] = arc[std::size_t(i - 1)] +
                            glm::length(c.at(xs[std::size_t(i)]) - c.at(xs[std::size_t(i - 1)]));
  }
  auto xAtArc = [&](double s) {
    s = std::clamp(s, 0.0, arc.back());
    const auto it = std::lower_bound(arc.begin(), arc.end(), s);
    const std::size_t i = std::clamp<std::size_t>(std::size_t(it - arc.begin()), 1, std::size_t(n));
    const double f = (s - arc[i - 1]) / std::max(1e-300, arc[i] - arc[i - 1]);
    return xs[i - 1] + f * (xs[i] - xs[i - 1]);
  };
  std::vector<geom2::Loop> teeth;
  const double total = arc.back();
  for (int k = 0; k < t.count; ++k) {
    const double s = t.count == 1 ? 0.5 * total : total * k / (t.count - 1);
    const double xm = xAtArc(s);
    // Base corners on the curve, a chord of about w_t apart.
    const Vec2 tm = c.tangent(xm);
    const double dx = 0.5 * t.toothWidth * tm.x;
    const double xl = byArc ? xAtArc(std::max(0.0, s - 0.5 * t.toothWidth)) : xm - dx;
    const double xr = byArc ? xAtArc(std::min(total, s + 0.5 * t.toothWidth)) : xm + dx;
    const Vec2 bl = c.at(xl), br = c.at(xr);
    const Vec2 n0(-tm.y, tm.x);  // outward (left of increasing x)
    const double depth = 0.5 * std::min(c.localWidth(xl), c.localWidth(xr));
    const Vec2 apex = 0.5 * (bl + br) + t.toothHeight * n0;
    // A "house": the base chord bl -> br on the curve, pushed into the body by `depth` along
    // the tooth's normal (both bottom corners move the same way, so it never crosses itself).
    // Along a drawn curve the shoulders sit a little inside the back too: a corner exactly on
    // the band's exact curve lies on or just off its sampled outline, and their union then
    // touched itself there (a bull's back, at 14 teeth).
    const double shoulder = byArc ? 0.25 * depth : 0.0;
    teeth.push_back({bl - depth * n0, br - depth * n0, br - shoulder * n0, apex, bl - shoulder * n0});
  }
  return teeth;
}

}  // namespace

std::vector<geom2::Loop> combTeeth(const CombTemplate& t) {
  const Curve c{0.5 * t.back.length, t.back.height + 0.5 * t.back.width, t.back.width};
  return teethOn(c, -t.span * c.half, t.span * c.half, t, false);
}

std::vector<geom2::Loop> combTeethAlong(const NaturalSpline2& skeleton, const std::function<double(double)>& width,
                                        const CombTemplate& t) {
  struct Left {
    const NaturalSpline2& s;
    const std::function<double(double)>& w;
    [[nodiscard]] Vec2 tangent(double u) const { return s.tangent(u); }
    [[nodiscard]] Vec2 at(double u) const {
      const Vec2 d = s.tangent(u);
      return s.at(u) + 0.5 * w(u) * Vec2(-d.y, d.x);
    }
    [[nodiscard]] double localWidth(double u) const { return w(u); }
  } c{skeleton, width};
  const double len = skeleton.paramLength();
  return teethOn(c, 0.5 * (1 - t.span) * len, 0.5 * (1 + t.span) * len, t, true);
}

}  // namespace jz::pattern

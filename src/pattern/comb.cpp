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

std::vector<geom2::Loop> combTeeth(const CombTemplate& t) {
  const Curve c{0.5 * t.back.length, t.back.height + 0.5 * t.back.width, t.back.width};
  // Arc-length table of the outer curve over the span.
  const double x0 = -t.span * c.half, x1 = t.span * c.half;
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
    const Vec2 bl = c.at(xm - dx), br = c.at(xm + dx);
    const Vec2 n0(-tm.y, tm.x);  // outward (left of increasing x)
    const double depth = 0.5 * std::min(c.localWidth(xm - dx), c.localWidth(xm + dx));
    const Vec2 apex = 0.5 * (bl + br) + t.toothHeight * n0;
    // A "house": the base chord bl -> br on the curve, pushed into the body by `depth` along
    // the tooth's normal (both bottom corners move the same way, so it never crosses itself).
    teeth.push_back({bl - depth * n0, br - depth * n0, br, apex, bl});
  }
  return teeth;
}

}  // namespace jz::pattern

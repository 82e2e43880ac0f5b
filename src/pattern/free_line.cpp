#include "pattern/free_line.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/error.h"

namespace jz::pattern {

double freeLineWidth(const FreeLineParams& p, double u, double len) {
  const double tau = p.taper * len;
  const double s = std::min(u, len - u);
  if (s <= 0) return 0.0;
  if (s >= tau) return p.width;
  const double sigma = s / tau;
  return p.width * sigma * (2.0 - sigma);
}

double minCurvatureRadius(const NaturalSpline2& c) {
  double r = std::numeric_limits<double>::infinity();
  const int n = 64 * int(c.points().size());
  for (int i = 0; i <= n; ++i) {
    const double u = c.paramLength() * i / n;
    const Vec2 d1 = c.derivative(u), d2 = c.secondDerivative(u);
    const double k = std::abs(cross2(d1, d2)) / std::pow(glm::length(d1), 3.0);
    if (k > 0) r = std::min(r, 1.0 / k);
  }
  return r;
}

geom2::Loop bandAlong(const NaturalSpline2& skeleton, const std::function<double(double)>& width, double tol) {
  const double len = skeleton.paramLength();
  auto side = [&](double sign) {
    return [&, sign](double u) {
      const Vec2 t = skeleton.tangent(u);
      return skeleton.at(u) + sign * 0.5 * width(u) * Vec2(-t.y, t.x);
    };
  };
  // Counter-clockwise: along the right side from the first tip to the last, back along the left.
  // Knots are split points too, so the sampler never steps over a control point.
  const std::vector<Vec2>& points = skeleton.points();
  const int minSeg = 4 * int(points.size());
  std::vector<Vec2> right = sampleCurve(side(-1.0), 0.0, len, tol, minSeg);
  std::vector<Vec2> left = sampleCurve(side(1.0), len, 0.0, tol, minSeg);
  right.front() = points.front();
  right.back() = points.back();
  geom2::Loop loop = std::move(right);
  loop.insert(loop.end(), left.begin() + 1, left.end() - 1);
  return loop;
}

geom2::Loop freeLine(const std::vector<Vec2>& points, const FreeLineParams& p, double tol) {
  JZ_ASSERT(p.width > 0 && p.taper > 0 && p.taper <= 0.5, "free line: bad width or taper");
  const NaturalSpline2 skeleton(points);
  const double len = skeleton.paramLength();
  return bandAlong(skeleton, [&](double u) { return freeLineWidth(p, u, len); }, tol);
}

}  // namespace jz::pattern

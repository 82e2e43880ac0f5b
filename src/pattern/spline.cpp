#include "pattern/spline.h"

#include <algorithm>
#include <cmath>

#include "core/error.h"
#include "geom2/polygon.h"

namespace jz::pattern {

double crescentProfile(double t) {
  t = std::min(1.0, std::abs(t));
  return 1.0 - 1.5 * t * t + 0.5 * t * t * t;
}

double crescentProfileSlope(double x) {
  const double t = std::min(1.0, std::abs(x));
  const double d = -3.0 * t + 1.5 * t * t;
  return x < 0 ? -d : d;
}

NaturalSpline2::NaturalSpline2(std::vector<Vec2> points) : points_(std::move(points)) {
  JZ_ASSERT(points_.size() >= 2, "a spline needs at least two points");
  const std::size_t n = points_.size();
  knots_.assign(n, 0.0);
  for (std::size_t i = 1; i < n; ++i) {
    const double d = glm::length(points_[i] - points_[i - 1]);
    JZ_ASSERT(d > 0, "spline control points must be distinct");
    knots_[i] = knots_[i - 1] + d;
  }
  // Natural cubic spline: tridiagonal system for the second derivatives M_i, M_0 = M_{n-1} = 0.
  m_.assign(n, Vec2(0));
  if (n < 3) return;
  std::vector<double> a(n, 0), b(n, 1), c(n, 0);
  std::vector<Vec2> r(n, Vec2(0));
  for (std::size_t i = 1; i + 1 < n; ++i) {
    const double h0 = knots_[i] - knots_[i - 1], h1 = knots_[i + 1] - knots_[i];
    a[i] = h0 / 6.0;
    b[i] = (h0 + h1) / 3.0;
    c[i] = h1 / 6.0;
    r[i] = (points_[i + 1] - points_[i]) / h1 - (points_[i] - points_[i - 1]) / h0;
  }
  // Thomas algorithm (rows 0 and n-1 are the identity).
  for (std::size_t i = 1; i < n; ++i) {
    const double w = a[i] / b[i - 1];
    b[i] -= w * c[i - 1];
    r[i] -= w * r[i - 1];
  }
  m_[n - 1] = r[n - 1] / b[n - 1];
  for (std::size_t i = n - 1; i-- > 0;) m_[i] = (r[i] - c[i] * m_[i + 1]) / b[i];
  m_[0] = Vec2(0);
  m_[n - 1] = Vec2(0);
}

std::size_t NaturalSpline2::segment(double u) const {
  const auto it = std::upper_bound(knots_.begin(), knots_.end(), u);
  std::size_t i = it == knots_.begin() ? 0 : std::size_t(it - knots_.begin()) - 1;
  return std::min(i, knots_.size() - 2);
}

Vec2 NaturalSpline2::at(double u) const {
  const std::size_t i = segment(u);
  const double h = knots_[i + 1] - knots_[i];
  const double A = (knots_[i + 1] - u) / h, B = (u - knots_[i]) / h;
  return A * points_[i] + B * points_[i + 1] +
         ((A * A * A - A) * m_[i] + (B * B * B - B) * m_[i + 1]) * (h * h / 6.0);
}

Vec2 NaturalSpline2::derivative(double u) const {
  const std::size_t i = segment(u);
  const double h = knots_[i + 1] - knots_[i];
  const double A = (knots_[i + 1] - u) / h, B = (u - knots_[i]) / h;
  return (points_[i + 1] - points_[i]) / h - (3 * A * A - 1) / 6.0 * h * m_[i] +
         (3 * B * B - 1) / 6.0 * h * m_[i + 1];
}

Vec2 NaturalSpline2::secondDerivative(double u) const {
  const std::size_t i = segment(u);
  const double h = knots_[i + 1] - knots_[i];
  const double A = (knots_[i + 1] - u) / h, B = (u - knots_[i]) / h;
  return A * m_[i] + B * m_[i + 1];
}

Vec2 NaturalSpline2::tangent(double u) const {
  const Vec2 d = derivative(u);
  const double l = glm::length(d);
  return l > 0 ? d / l : Vec2(1, 0);
}

namespace {

void refine(const std::function<Vec2(double)>& c, double a, const Vec2& pa, double b,
            const Vec2& pb, double tol, int depth, std::vector<double>& out) {
  const double m = 0.5 * (a + b);
  const Vec2 pm = c(m);
  double dev = geom2::pointSegmentDistance(pm, pa, pb);
  if (dev <= tol) {
    dev = std::max(geom2::pointSegmentDistance(c(0.75 * a + 0.25 * b), pa, pb),
                   geom2::pointSegmentDistance(c(0.25 * a + 0.75 * b), pa, pb));
  }
  if (dev > tol && depth > 0) {
    refine(c, a, pa, m, pm, tol, depth - 1, out);
    refine(c, m, pm, b, pb, tol, depth - 1, out);
    return;
  }
  out.push_back(b);
}

}  // namespace

std::vector<double> sampleCurveParams(const std::function<Vec2(double)>& c, double t0, double t1,
                                      double tol, int minSegments, int maxDepth) {
  JZ_ASSERT(tol > 0, "sampling tolerance must be positive");
  minSegments = std::max(1, minSegments);
  std::vector<double> out{t0};
  Vec2 prev = c(t0);
  for (int k = 0; k < minSegments; ++k) {
    const double a = t0 + (t1 - t0) * k / minSegments;
    const double b = k + 1 == minSegments ? t1 : t0 + (t1 - t0) * (k + 1) / minSegments;
    const Vec2 pb = c(b);
    refine(c, a, prev, b, pb, tol, maxDepth, out);
    prev = pb;
  }
  return out;
}

std::vector<Vec2> sampleCurve(const std::function<Vec2(double)>& c, double t0, double t1,
                              double tol, int minSegments, int maxDepth) {
  std::vector<Vec2> pts;
  for (double t : sampleCurveParams(c, t0, t1, tol, minSegments, maxDepth)) pts.push_back(c(t));
  return pts;
}

}  // namespace jz::pattern

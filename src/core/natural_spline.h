#pragma once
// The natural cubic spline (C2, through every point, zero second derivative at both ends)
// through points of any dimension, parameterised by chord length: the paper's spline for free
// lines, central lines and region boundaries (§3.4, §4.2), in the plane (pattern/spline.h)
// and on the model (surface/surface_curve.h). Each coordinate is the classical spline of
// Numerical Recipes §3.3 over the same knots: one tridiagonal solve (Thomas algorithm) for the
// second derivatives, then the cubic between two knots from its end values and end second
// derivatives. Cost: O(n) to build, O(log n) to evaluate at a parameter.
#include <algorithm>
#include <cstddef>
#include <vector>

#include "core/error.h"
#include "core/math.h"

namespace jz {

/// V: a glm vector (Vec2, Vec3).
template <class V>
class NaturalSpline {
 public:
  NaturalSpline() = default;
  /// points: >= 2, consecutive ones distinct. Two points give a straight segment.
  explicit NaturalSpline(std::vector<V> points) : points_(std::move(points)) {
    JZ_ASSERT(points_.size() >= 2, "a spline needs at least two points");
    const std::size_t n = points_.size();
    knots_.assign(n, 0.0);
    for (std::size_t i = 1; i < n; ++i) {
      const double d = glm::length(points_[i] - points_[i - 1]);
      JZ_ASSERT(d > 0, "spline control points must be distinct");
      knots_[i] = knots_[i - 1] + d;
    }
    solveSecondDerivatives();
  }

  /// The point at parameter u in [0, paramLength()] (outside: the end cubic extended).
  [[nodiscard]] V at(double u) const { return atSegment(segment(u), u); }
  /// The point at u on the cubic between knots i and i + 1 (i < points().size() - 1).
  [[nodiscard]] V atSegment(std::size_t i, double u) const {
    const double h = knots_[i + 1] - knots_[i];
    const double A = (knots_[i + 1] - u) / h, B = (u - knots_[i]) / h;
    return A * points_[i] + B * points_[i + 1] +
           ((A * A * A - A) * m_[i] + (B * B * B - B) * m_[i + 1]) * (h * h / 6.0);
  }
  /// d/du.
  [[nodiscard]] V derivative(double u) const {
    const std::size_t i = segment(u);
    const double h = knots_[i + 1] - knots_[i];
    const double A = (knots_[i + 1] - u) / h, B = (u - knots_[i]) / h;
    return (points_[i + 1] - points_[i]) / h - (3 * A * A - 1) / 6.0 * h * m_[i] +
           (3 * B * B - 1) / 6.0 * h * m_[i + 1];
  }
  /// The unit tangent (the first axis where the derivative vanishes).
  [[nodiscard]] V tangent(double u) const {
    const V d = derivative(u);
    const double l = glm::length(d);
    if (l > 0) return d / l;
    V x(0);
    x[0] = 1;
    return x;
  }
  [[nodiscard]] V secondDerivative(double u) const {
    const std::size_t i = segment(u);
    const double h = knots_[i + 1] - knots_[i];
    const double A = (knots_[i + 1] - u) / h, B = (u - knots_[i]) / h;
    return A * m_[i] + B * m_[i + 1];
  }
  /// The index i of the cubic that holds u (knots()[i] <= u < knots()[i + 1], clamped).
  [[nodiscard]] std::size_t segment(double u) const {
    const auto it = std::upper_bound(knots_.begin(), knots_.end(), u);
    std::size_t i = it == knots_.begin() ? 0 : std::size_t(it - knots_.begin()) - 1;
    return std::min(i, knots_.size() - 2);
  }
  [[nodiscard]] double paramLength() const { return knots_.empty() ? 0.0 : knots_.back(); }
  [[nodiscard]] const std::vector<V>& points() const { return points_; }
  /// Cumulative chord lengths: the parameter of each point.
  [[nodiscard]] const std::vector<double>& knots() const { return knots_; }

 private:
  // The tridiagonal system for the second derivatives M_i, with M_0 = M_{n-1} = 0.
  void solveSecondDerivatives() {
    const std::size_t n = points_.size();
    m_.assign(n, V(0));
    if (n < 3) return;
    std::vector<double> a(n, 0), b(n, 1), c(n, 0);
    std::vector<V> r(n, V(0));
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
    m_[0] = V(0);
    m_[n - 1] = V(0);
  }

  std::vector<V> points_;
  std::vector<double> knots_;  // cumulative chord lengths
  std::vector<V> m_;           // second derivatives at the knots
};

}  // namespace jz

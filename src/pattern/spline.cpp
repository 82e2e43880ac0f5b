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

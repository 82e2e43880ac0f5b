// Motifs: crescent, circle, triangle against closed forms; every loop closed, simple and
// counter-clockwise over sweeps of the parameters; tolerance-driven sampling.
#include <gtest/gtest.h>

#include <cmath>

#include "geom2/polygon.h"
#include "pattern/circle_motif.h"
#include "pattern/crescent.h"
#include "pattern/spline.h"
#include "pattern/triangle_motif.h"

using namespace jz;
using namespace jz::pattern;

namespace {

/// Max distance of the polygon's edges from a curve given as y = g(x) over the edge: evaluated
/// at edge midpoints, vertical distance (an upper bound on the normal distance).
double maxVerticalDeviation(const geom2::Loop& loop, const std::function<double(double)>& g,
                            bool upperHalf, double hornX) {
  double dev = 0;
  std::size_t measured = 0;
  for (std::size_t i = 0; i < loop.size(); ++i) {
    const Vec2 a = loop[i], b = loop[(i + 1) % loop.size()];
    const bool isUpper = a.x > b.x;  // CCW: the upper curve runs right to left
    if (isUpper != upperHalf || std::abs(a.x) > hornX || std::abs(b.x) > hornX) continue;
    const Vec2 m = 0.5 * (a + b);
    dev = std::max(dev, std::abs(g(m.x) - m.y));
    ++measured;
  }
  // No edge measured: NaN, so that a bound on the deviation fails instead of passing on 0.
  return measured >= 4 ? dev : std::nan("");
}

}  // namespace

TEST(CrescentProfile, IsTheNaturalSplineThroughThreePoints) {
  EXPECT_DOUBLE_EQ(crescentProfile(0), 1.0);
  EXPECT_DOUBLE_EQ(crescentProfile(1), 0.0);
  EXPECT_DOUBLE_EQ(crescentProfile(-1), 0.0);
  // f'' = -3 + 3t vanishes at the ends (natural), f' = 0 at the apex (smooth).
  const double h = 1e-5;
  EXPECT_NEAR((crescentProfile(1) - 2 * crescentProfile(1 - h) + crescentProfile(1 - 2 * h)) /
                  (h * h),
              0.0, 1e-3);
  EXPECT_NEAR(crescentProfileSlope(0.0), 0.0, 1e-15);
  // The natural spline class agrees with the closed form through (-1,0),(0,1),(1,0) at x = 0.5:
  // parameterised by chord length it is not a graph in x, so compare the closed form with the
  // spline of a very flat triangle, where chord length ~ x.
  NaturalSpline2 flat({{-1, 0}, {0, 1e-4}, {1, 0}});
  const Vec2 p = flat.at(flat.paramLength() * 0.75);
  EXPECT_NEAR(p.y / 1e-4, crescentProfile(p.x), 1e-3);
}

TEST(Crescent, SimpleCounterClockwiseWithExactSharpHornsOverParameterSweep) {
  for (double l : {0.02, 0.1, 0.3, 1.0, 3.0})
    for (double camber : {0.0, 0.05, 0.2, 0.5, 1.0})
      for (double wRel : {0.01, 0.1, 0.3, 0.8}) {
        const CrescentParams p{l, camber * l, wRel * l};
        const double tol = 1e-3 * l;
        const geom2::Loop loop = crescent(p, tol);
        SCOPED_TRACE(testing::Message() << "l=" << l << " camber=" << camber << " w=" << p.width);
        ASSERT_GE(loop.size(), 6u);
        EXPECT_TRUE(geom2::isSimple(loop));
        EXPECT_GT(geom2::signedArea(loop), 0.0);
        // Horns are exact vertices at p1, p2 ...
        EXPECT_EQ(loop.front(), Vec2(-0.5 * l, 0));
        std::size_t horn2 = loop.size();
        for (std::size_t i = 0; i < loop.size(); ++i)
          if (loop[i] == Vec2(0.5 * l, 0)) horn2 = i;
        ASSERT_LT(horn2, loop.size());
        // ... and sharp: the interior angle at each horn is well below 180 degrees and equals
        // the angle between the two curves' exact tangents there.
        auto angleAt = [&](std::size_t i) {
          const Vec2 a = loop[(i + loop.size() - 1) % loop.size()] - loop[i];
          const Vec2 b = loop[(i + 1) % loop.size()] - loop[i];
          return std::acos(glm::dot(a, b) / (glm::length(a) * glm::length(b)));
        };
        const double slopeHi = 1.5 * (p.height + 0.5 * p.width) * 2 / l;
        const double slopeLo = 1.5 * (p.height - 0.5 * p.width) * 2 / l;
        const double exact = std::atan(slopeHi) - std::atan(slopeLo);
        EXPECT_NEAR(angleAt(0), exact, 0.05 * exact + 1e-3);
        EXPECT_NEAR(angleAt(horn2), exact, 0.05 * exact + 1e-3);
        EXPECT_LT(angleAt(0), 0.99 * kPi);
        // Area converges to the closed form 0.625 l_w l_cs.
        const double perimeter = 2.5 * l + 4 * p.height;
        EXPECT_NEAR(geom2::area(geom2::Polygon{loop, {}}), crescentArea(p), perimeter * tol);
      }
}

TEST(Crescent, SamplingFollowsTheToleranceNotAFixedCount) {
  const CrescentParams p{1.0, 0.2, 0.1};
  std::size_t previous = 0;
  double previousErr = 1;
  for (double tol : {1e-2, 1e-3, 1e-4, 1e-5}) {
    const geom2::Loop loop = crescent(p, tol);
    // Chord deviation measured against the exact curves stays within the tolerance.
    const double half = 0.5 * p.length;
    auto hi = [&](double x) { return (p.height + 0.5 * p.width) * crescentProfile(x / half); };
    auto lo = [&](double x) { return (p.height - 0.5 * p.width) * crescentProfile(x / half); };
    EXPECT_LE(maxVerticalDeviation(loop, hi, true, half), 1.5 * tol);
    EXPECT_LE(maxVerticalDeviation(loop, lo, false, half), 1.5 * tol);
    EXPECT_GT(loop.size(), previous);
    previous = loop.size();
    const double err = std::abs(geom2::signedArea(loop) - crescentArea(p));
    EXPECT_LT(err, previousErr);
    previousErr = err;
  }
  // A crescent ten times larger at the same tolerance needs more vertices (density follows
  // size in model units).
  EXPECT_GT(crescent({10.0, 2.0, 1.0}, 1e-3).size(), crescent(p, 1e-3).size());
}

TEST(Crescent, ShrinksToZeroAreaAsWidthVanishes) {
  double previous = 1e9;
  for (double w : {0.1, 0.01, 1e-3, 1e-4, 1e-6}) {
    const double a = geom2::signedArea(crescent({1.0, 0.2, w}, 1e-4));
    EXPECT_GT(a, 0);
    EXPECT_LT(a, previous);
    EXPECT_NEAR(a, 0.625 * w, 0.625 * w * 0.01 + 1e-9);
    previous = a;
  }
}

TEST(Crescent, AreaGrowsWithWidthAndLength) {
  double prev = 0;
  for (double w = 0.01; w <= 0.3; w += 0.01) {
    const double a = geom2::signedArea(crescent({1.0, 0.2, w}, 1e-4));
    EXPECT_GT(a, prev);
    prev = a;
  }
  prev = 0;
  for (double l = 0.1; l <= 3; l += 0.1) {
    const double a = geom2::signedArea(crescent({l, 0.2 * l, 0.05}, 1e-4));
    EXPECT_GT(a, prev);
    prev = a;
  }
}

TEST(Crescent, OnSegmentBulgesLeftWithHornsExactlyOnTheSegmentEnds) {
  const Vec2 a(0.3, -0.2), b(-0.5, 0.4);
  const geom2::Loop loop = crescentOnSegment(a, b, 0.2, 0.05, 1e-4);
  EXPECT_TRUE(geom2::isSimple(loop));
  EXPECT_GT(geom2::signedArea(loop), 0);
  EXPECT_EQ(loop.front(), a);
  EXPECT_NE(std::find(loop.begin(), loop.end(), b), loop.end());
  // Every vertex lies on the left of a -> b (or on it).
  for (const Vec2& v : loop) EXPECT_GE(cross2(b - a, v - a), -1e-12);
  EXPECT_NEAR(geom2::signedArea(loop), 0.625 * 0.05 * glm::length(b - a), 1e-4);
}

TEST(Circle, AreaAndDeviationAgainstClosedFormOverSweep) {
  for (double r : {0.005, 0.05, 0.5, 5.0})
    for (double tol : {1e-2, 1e-3, 1e-4}) {
      if (tol >= r) continue;
      const geom2::Loop c = circleMotif(Vec2(0.2, -0.1), r, tol);
      EXPECT_TRUE(geom2::isSimple(c));
      EXPECT_GT(geom2::signedArea(c), 0);
      // Inscribed polygon: area below pi r^2 by at most perimeter * sagitta.
      const double a = geom2::signedArea(c);
      EXPECT_LE(a, kPi * r * r);
      EXPECT_GE(a, kPi * r * r - 2 * kPi * r * tol);
      // Sagitta within tolerance: each edge midpoint within tol of the circle.
      for (std::size_t i = 0; i < c.size(); ++i) {
        const Vec2 m = 0.5 * (c[i] + c[(i + 1) % c.size()]);
        EXPECT_LE(r - glm::length(m - Vec2(0.2, -0.1)), tol * (1 + 1e-9));
      }
    }
}

TEST(Triangle, ExactArea) {
  for (double w : {0.01, 0.2, 2.0})
    for (double h : {0.01, 0.3, 3.0}) {
      const geom2::Loop t = triangleMotif(w, h);
      EXPECT_TRUE(geom2::isSimple(t));
      EXPECT_DOUBLE_EQ(geom2::signedArea(t), 0.5 * w * h);
      const geom2::Loop u = triangleAt({1, 2}, glm::normalize(Vec2(1, 1)), w, h);
      EXPECT_NEAR(geom2::signedArea(u), 0.5 * w * h, 1e-12);
    }
}

TEST(Sampling, StraightLineNeedsOnlyTheMinimumSegments) {
  auto line = [](double t) { return Vec2(t, 2 * t); };
  EXPECT_EQ(sampleCurve(line, 0, 1, 1e-6, 4).size(), 5u);
}

// geom2::LoopIndex against brute force over every edge: on concave loops (a wavy star, both
// orientations) and random triangles of every size around them, a triangle the index says no
// edge meets is at a positive distance from every edge, and one farther than its margin is
// never said to be met; the inside test agrees with the crossing number over all edges.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>

#include "geom2/loop_index.h"
#include "geom2/predicates.h"

using namespace jz;

namespace {

std::vector<Vec2> wavyStar(int n, double phase, bool ccw) {
  std::vector<Vec2> loop;
  for (int i = 0; i < n; ++i) {
    const double t = 2 * kPi * i / n;
    const double r = 1 + 0.45 * std::sin(7 * t + phase) + 0.1 * std::cos(23 * t);
    loop.push_back(Vec2(0.3, -0.2) + r * Vec2(std::cos(t), std::sin(t)));
  }
  if (!ccw) std::reverse(loop.begin(), loop.end());
  return loop;
}

bool insideTriangle(const Vec2& p, const std::array<Vec2, 3>& t) {
  const int a = geom2::orientation(t[0], t[1], p), b = geom2::orientation(t[1], t[2], p),
            c = geom2::orientation(t[2], t[0], p);
  return (a >= 0 && b >= 0 && c >= 0) || (a <= 0 && b <= 0 && c <= 0);
}

// Distance from the closed triangle t to the nearest edge of the loop (0 where one meets it).
double distanceToLoop(const std::vector<Vec2>& loop, const std::array<Vec2, 3>& t) {
  double best = 1e300;
  for (std::size_t i = 0; i < loop.size(); ++i) {
    const Vec2 a = loop[i], b = loop[(i + 1) % loop.size()];
    if (insideTriangle(a, t) || insideTriangle(b, t)) return 0;
    for (int k = 0; k < 3; ++k) {
      Vec2 p, q;
      best = std::min(best, geom2::segmentSegmentDistance(a, b, t[std::size_t(k)], t[std::size_t((k + 1) % 3)], p, q));
    }
  }
  return best;
}

bool crossingParity(const std::vector<Vec2>& loop, const Vec2& p) {
  bool inside = false;
  for (std::size_t i = 0; i < loop.size(); ++i) {
    const Vec2 a = loop[i], b = loop[(i + 1) % loop.size()];
    if ((a.y > p.y) != (b.y > p.y) && a.x + (p.y - a.y) * (b.x - a.x) / (b.y - a.y) > p.x) inside = !inside;
  }
  return inside;
}

double distanceToLoop(const std::vector<Vec2>& loop, const Vec2& p) {
  double best = 1e300;
  for (std::size_t i = 0; i < loop.size(); ++i)
    best = std::min(best, geom2::pointSegmentDistance(p, loop[i], loop[(i + 1) % loop.size()]));
  return best;
}

}  // namespace

TEST(LoopIndex, ATriangleNotMetIsClearOfEveryEdgeAndOneClearIsNotMet) {
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(-2.0, 2.5), size(-3.0, 0.0);
  for (const bool ccw : {true, false}) {
    const std::vector<Vec2> loop = wavyStar(301, ccw ? 0.2 : 1.1, ccw);
    const geom2::LoopIndex index(loop);
    EXPECT_EQ(index.orientation(), ccw ? 1.0 : -1.0);
    int met = 0, clear = 0;
    for (int trial = 0; trial < 4000; ++trial) {
      const Vec2 c(u(rng), u(rng));
      const double s = std::pow(10.0, size(rng));  // triangles 0.001 to 1 across
      std::array<Vec2, 3> t{c, c + s * Vec2(u(rng), u(rng)), c + s * Vec2(u(rng), u(rng))};
      const double d = distanceToLoop(loop, t);
      const bool mayMeet = index.mayMeet(t);
      if (!mayMeet) { EXPECT_GT(d, 0) << "trial " << trial; }
      if (d > 1e-6) { EXPECT_FALSE(mayMeet) << "trial " << trial << " distance " << d; }
      met += mayMeet, clear += !mayMeet;
    }
    EXPECT_GT(met, 300);  // both answers were asked for many times
    EXPECT_GT(clear, 300);
  }
}

TEST(LoopIndex, InsideIsTheCrossingNumberOverEveryEdge) {
  std::mt19937 rng(9);
  std::uniform_real_distribution<double> u(-2.0, 2.5);
  for (const bool ccw : {true, false}) {
    const std::vector<Vec2> loop = wavyStar(257, 0.7, ccw);
    const geom2::LoopIndex index(loop);
    int inside = 0, tested = 0;
    for (int trial = 0; trial < 20000; ++trial) {
      const Vec2 p(u(rng), u(rng));
      if (distanceToLoop(loop, p) < 1e-9) continue;  // the index answers for points off the loop
      const bool expected = crossingParity(loop, p);
      ASSERT_EQ(index.contains(p), expected) << "point " << p.x << " " << p.y;
      inside += expected, ++tested;
    }
    EXPECT_GT(inside, tested / 10);
    EXPECT_LT(inside, tested * 9 / 10);
  }
  // A loop too short to enclose anything, and an empty one.
  EXPECT_FALSE(geom2::LoopIndex({Vec2(0), Vec2(1, 0)}).contains(Vec2(0.5, 0)));
  EXPECT_FALSE(geom2::LoopIndex({}).mayMeet({Vec2(0), Vec2(1, 0), Vec2(0, 1)}));
}

// Points far outside the loop's box or not finite are answered without a cell lookup outside
// the grid: outside, and not met.
TEST(LoopIndex, FarAndNonFinitePointsAreOutside) {
  const geom2::LoopIndex index(wavyStar(64, 0.0, true));
  const double nan = std::numeric_limits<double>::quiet_NaN(), big = 1e300;
  EXPECT_TRUE(index.contains(Vec2(0.3, -0.2)));  // the star's centre
  for (const Vec2 p : {Vec2(nan, 0), Vec2(0, nan), Vec2(big, 0), Vec2(-big, -big), Vec2(0.3, big)}) {
    EXPECT_FALSE(index.contains(p));
    EXPECT_FALSE(index.mayMeet({p, p + Vec2(1, 0), p + Vec2(0, 1)}));
  }
  // A triangle from the centre to far away crosses the loop.
  EXPECT_TRUE(index.mayMeet({Vec2(0.3, -0.2), Vec2(big, 0), Vec2(big, 1)}));
}

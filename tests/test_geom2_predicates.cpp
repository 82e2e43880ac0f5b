// The shared 2D predicates (geom2/predicates.h) against brute force: random segments on a
// small integer grid (so touching and collinear cases are frequent and exact), distances
// against dense sampling, and the symmetries each predicate must have.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>

#include "geom2/polygon.h"
#include "geom2/predicates.h"
#include "simple_by_every_pair.h"

using namespace jz;

namespace {

// Distance between segments by sampling both densely (an upper bound, tight to 1/n).
double sampledDistance(const Vec2& a, const Vec2& b, const Vec2& c, const Vec2& d, int n = 400) {
  double best = 1e300;
  for (int i = 0; i <= n; ++i) {
    const Vec2 p = a + (double(i) / n) * (b - a);
    best = std::min(best, geom2::pointSegmentDistance(p, c, d));
  }
  for (int i = 0; i <= n; ++i) {
    const Vec2 q = c + (double(i) / n) * (d - c);
    best = std::min(best, geom2::pointSegmentDistance(q, a, b));
  }
  return best;
}

}  // namespace

// The sweep in isSimple tests only edges whose boxes overlap; it must answer as the test of
// every pair does: loops on a small integer grid (touching, collinear and repeated vertices are
// frequent) and large star-shaped loops, some with one vertex pushed across the outline.
TEST(Geom2Predicates, IsSimpleAgreesWithTheTestOfEveryPairOfEdges) {
  std::mt19937 rng(7);
  std::uniform_int_distribution<int> coord(0, 6);
  int simple = 0, notSimple = 0;
  for (int t = 0; t < 4000; ++t) {
    geom2::Loop loop;
    const int n = 3 + t % 9;
    for (int i = 0; i < n; ++i) loop.push_back(Vec2(coord(rng), coord(rng)));
    const bool expected = test::simpleByEveryPair(loop);
    ASSERT_EQ(geom2::isSimple(loop), expected) << "grid loop " << t;
    (expected ? simple : notSimple)++;
  }
  std::uniform_real_distribution<double> u(0, 1);
  for (int t = 0; t < 60; ++t) {
    geom2::Loop loop;
    const int n = 50 + 40 * t;
    for (int i = 0; i < n; ++i) {
      const double a = 2 * 3.141592653589793 * (i + 0.5 * u(rng)) / n;
      const double r = 1 + 0.5 * u(rng);
      loop.push_back(Vec2(r * std::cos(a), r * std::sin(a)));
    }
    if (t % 2) loop[std::size_t(t) % loop.size()] *= -0.5;  // through the middle: crosses
    const bool expected = test::simpleByEveryPair(loop);
    ASSERT_EQ(geom2::isSimple(loop), expected) << "star loop " << t << " (" << n << " vertices)";
    (expected ? simple : notSimple)++;
  }
  EXPECT_GT(simple, 300);
  EXPECT_GT(notSimple, 300);
}

TEST(Geom2Predicates, SegmentTestsAgreeWithDistanceAndEachOther) {
  std::mt19937 rng(11);
  std::uniform_int_distribution<int> u(0, 4);
  int intersecting = 0, touchingOnly = 0, disjoint = 0;
  for (int k = 0; k < 4000; ++k) {
    const Vec2 a(u(rng), u(rng)), b(u(rng), u(rng)), c(u(rng), u(rng)), d(u(rng), u(rng));
    if (a == b || c == d) continue;
    const bool meet = geom2::segmentsIntersect(a, b, c, d);
    const bool proper = geom2::segmentsCrossProperly(a, b, c, d);
    // Symmetric in the two segments and in each segment's direction.
    ASSERT_EQ(meet, geom2::segmentsIntersect(c, d, a, b));
    ASSERT_EQ(meet, geom2::segmentsIntersect(b, a, d, c));
    ASSERT_EQ(proper, geom2::segmentsCrossProperly(d, c, b, a));
    ASSERT_TRUE(!proper || meet);
    Vec2 p, q;
    const double dist = geom2::segmentSegmentDistance(a, b, c, d, p, q);
    // The closest points lie on their segments and are dist apart.
    ASSERT_NEAR(geom2::pointSegmentDistance(p, a, b), 0, 1e-12);
    ASSERT_NEAR(geom2::pointSegmentDistance(q, c, d), 0, 1e-12);
    ASSERT_NEAR(glm::length(p - q), dist, 1e-12);
    ASSERT_LE(dist, sampledDistance(a, b, c, d) + 1e-12);
    ASSERT_GE(dist, sampledDistance(a, b, c, d) - 0.02);
    // Closed segments meet exactly when they are at distance 0 (integer points: exact).
    ASSERT_EQ(meet, dist < 1e-12) << a.x << "," << a.y << " " << b.x << "," << b.y << " / " << c.x << ","
                                  << c.y << " " << d.x << "," << d.y;
    intersecting += proper;
    touchingOnly += meet && !proper;
    disjoint += !meet;
  }
  // Every case occurred often (the grid makes touching and collinear cases common).
  EXPECT_GT(intersecting, 200);
  EXPECT_GT(touchingOnly, 200);
  EXPECT_GT(disjoint, 200);
}

TEST(Geom2Predicates, OrientationAndTolerance) {
  const Vec2 a(0, 0), b(1, 0);
  EXPECT_EQ(geom2::orientation(a, b, {0.5, 1}), 1);
  EXPECT_EQ(geom2::orientation(a, b, {0.5, -1}), -1);
  EXPECT_EQ(geom2::orientation(a, b, {2, 0}), 0);
  EXPECT_EQ(geom2::orientation(a, b, {0.5, 1e-9}, 1e-6), 0);
  // Collinear: overlapping closed segments meet, separated ones do not.
  EXPECT_TRUE(geom2::segmentsIntersect(a, b, {0.5, 0}, {2, 0}));
  EXPECT_FALSE(geom2::segmentsIntersect(a, b, {1.5, 0}, {2, 0}));
  EXPECT_FALSE(geom2::segmentsCrossProperly(a, b, {0.5, 0}, {2, 0}));
  // An end on the other segment: touching, not a proper crossing.
  EXPECT_TRUE(geom2::segmentsIntersect(a, b, {0.5, 0}, {0.5, 1}));
  EXPECT_FALSE(geom2::segmentsCrossProperly(a, b, {0.5, 0}, {0.5, 1}));
  EXPECT_TRUE(geom2::segmentsCrossProperly(a, b, {0.5, -1}, {0.5, 1}));
  EXPECT_EQ(geom2::closestPointOnSegment({3, 4}, a, a), a);
}

// The shared 2D predicates (geom2/predicates.h) against brute force: random segments on a
// small integer grid (so touching and collinear cases are frequent and exact), distances
// against dense sampling, and the symmetries each predicate must have.
#include <gtest/gtest.h>

#include <random>

#include "geom2/predicates.h"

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

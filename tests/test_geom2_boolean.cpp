// 2D union / intersection / difference (CGAL) against hand-computable areas and topology.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "core/error.h"
#include "geom2/boolean.h"
#include "geom2/cdt.h"
#include "geom2/polygon.h"

using namespace jz;
using namespace jz::geom2;

namespace {
Loop rect(double x0, double y0, double x1, double y1) {
  return {{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}};
}
void expectOriented(const PolygonSet& s) {
  for (const Polygon& p : s) {
    EXPECT_TRUE(isSimple(p.outer));
    EXPECT_GT(signedArea(p.outer), 0);
    for (const Loop& h : p.holes) {
      EXPECT_TRUE(isSimple(h));
      EXPECT_LT(signedArea(h), 0);
    }
  }
}
}  // namespace

TEST(Boolean, OverlappingSquaresUnionToOnePolygon) {
  Loop b = rect(1, 1, 3, 3);
  std::reverse(b.begin(), b.end());  // input orientation does not matter
  const PolygonSet s = unionOfLoops({rect(0, 0, 2, 2), b});
  ASSERT_EQ(s.size(), 1u);
  expectOriented(s);
  EXPECT_NEAR(area(s), 7.0, 1e-12);
  EXPECT_EQ(s[0].outer.size(), 8u);
}

TEST(Boolean, FourBarsMakeARingWithAClockwiseHole) {
  const PolygonSet s = unionOfLoops(
      {rect(0, 0, 4, 1), rect(3, 0, 4, 4), rect(0, 3, 4, 4), rect(0, 0, 1, 4)});
  ASSERT_EQ(s.size(), 1u);
  ASSERT_EQ(s[0].holes.size(), 1u);
  expectOriented(s);
  EXPECT_NEAR(area(s), 16.0 - 4.0, 1e-12);
  EXPECT_FALSE(contains(s, Vec2(2, 2)));
  EXPECT_TRUE(contains(s, Vec2(0.5, 2)));
}

TEST(Boolean, DisjointLoopsPassThroughOriented) {
  Loop a = rect(0, 0, 1, 1), b = rect(2, 0, 3, 1);
  std::reverse(a.begin(), a.end());
  const PolygonSet s = unionOfLoops({a, b});
  ASSERT_EQ(s.size(), 2u);
  expectOriented(s);
  EXPECT_NEAR(area(s), 2.0, 1e-15);
}

TEST(Boolean, ChainOfOverlapsIsGroupedTransitively) {
  std::vector<Loop> loops;
  for (int i = 0; i < 50; ++i) loops.push_back(rect(i * 0.9, 0, i * 0.9 + 1, 1));
  const PolygonSet s = unionOfLoops(loops);
  ASSERT_EQ(s.size(), 1u);
  EXPECT_NEAR(area(s), 49 * 0.9 + 1, 1e-9);
}

TEST(Boolean, IntersectionAndDifference) {
  const PolygonSet a{{rect(0, 0, 2, 2), {}}}, b{{rect(1, 1, 3, 3), {}}};
  EXPECT_NEAR(area(intersectionOf(a, b)), 1.0, 1e-12);
  const PolygonSet d = differenceOf(a, b);
  expectOriented(d);
  EXPECT_NEAR(area(d), 3.0, 1e-12);
  const PolygonSet hole = differenceOf({{rect(0, 0, 3, 3), {}}}, {{rect(1, 1, 2, 2), {}}});
  ASSERT_EQ(hole.size(), 1u);
  EXPECT_EQ(hole[0].holes.size(), 1u);
  expectOriented(hole);
}

TEST(Boolean, NestedAndTouchingLoopsAreJoined) {
  // A small square inside a big one: the union is the big one.
  const PolygonSet nested = unionOfLoops({rect(0, 0, 4, 4), rect(1, 1, 2, 2)});
  ASSERT_EQ(nested.size(), 1u);
  EXPECT_NEAR(area(nested), 16.0, 1e-12);
  // Squares sharing an edge merge into one rectangle.
  const PolygonSet edge = unionOfLoops({rect(0, 0, 1, 1), rect(1, 0, 2, 1)});
  ASSERT_EQ(edge.size(), 1u);
  EXPECT_NEAR(area(edge), 2.0, 1e-12);
  // Overlapping boxes but disjoint regions (an L and a square in its notch) stay apart.
  const Loop L{{0, 0}, {3, 0}, {3, 1}, {1, 1}, {1, 3}, {0, 3}};
  const PolygonSet apart = unionOfLoops({L, rect(1.5, 1.5, 2.5, 2.5)});
  EXPECT_EQ(apart.size(), 2u);
}

// CGAL's filters overflow beyond kMaxExactCoordinate (boolean.h): every exact operation refuses
// such input as bad input, before CGAL sees it, and takes what lies just inside the bound.
TEST(Boolean, ExactOperationsRefuseCoordinatesBeyondTheirRange) {
  const double m = kMaxExactCoordinate;
  const Loop unit = rect(0, 0, 1, 1);
  for (const double far : {2 * m, std::numeric_limits<double>::infinity(), std::nan("")}) {
    const Loop bad{{0.5, 0.25}, {far, 0.5}, {0.5, 0.75}};
    auto expectRefused = [&](auto&& op, const char* what) {
      try {
        op();
        ADD_FAILURE() << what << " took a coordinate " << far;
      } catch (const Error& e) {
        EXPECT_EQ(e.code(), ErrorCode::InvalidArgument) << what << ": " << e.what();
      }
    };
    expectRefused([&] { (void)unionOfLoops({unit, bad}); }, "union");
    expectRefused([&] { (void)intersectionOf({{unit, {}}}, {{bad, {}}}); }, "intersection");
    expectRefused([&] { (void)differenceOf({{unit, {}}}, {{bad, {}}}); }, "difference");
    expectRefused([&] { (void)evenOddRegion({unit, bad}); }, "even-odd");
    if (std::isfinite(far)) {  // non-finite CDT input is a bug upstream (asserted), not bad input
      CdtInput in;
      in.points = {{0, 0}, {1, 0}, {far, 1}};
      in.constraints = {{0, 1}, {1, 2}, {2, 0}};
      expectRefused([&] { (void)constrainedDelaunay(in); }, "CDT");
    }
  }
  CdtInput in;
  in.points = {{0, 0}, {1, 0}, {0.99 * m, 1}};
  in.constraints = {{0, 1}, {1, 2}, {2, 0}};
  EXPECT_EQ(constrainedDelaunay(in).triangles.size(), 1u);
  const PolygonSet x = intersectionOf({{unit, {}}}, {{Loop{{0.5, 0.25}, {0.99 * m, 0.5}, {0.5, 0.75}}, {}}});
  ASSERT_EQ(x.size(), 1u);
  EXPECT_NEAR(signedArea(x[0].outer), 0.25, 1e-9);  // the spike's part with x in [0.5, 1]
}

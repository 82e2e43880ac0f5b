// geom2::TriangleLocator::containsScaled against a locator built on the scaled points: the
// chart policy asks about a chart scaled about its origin without building a locator for it.
#include <gtest/gtest.h>

#include <random>

#include "geom2/triangle_locator.h"
#include "param/lscm.h"
#include "surface/primitives.h"

using namespace jz;

TEST(TriangleLocator, AScaledQueryAnswersAsALocatorOnTheScaledPoints) {
  // A shaken grid's chart (uneven triangles, a ragged border) with its origin inside.
  const surface::Mesh grid = surface::makeGrid(14, 2.0, 0.35);
  std::vector<surface::FaceId> faces(grid.faceCount());
  for (std::size_t f = 0; f < faces.size(); ++f) faces[f] = surface::FaceId(f);
  const param::Chart chart = param::computeLscm(grid, faces);
  std::vector<Vec2> uv = chart.uv;
  Vec2 centre(0);
  for (const Vec2& p : uv) centre += p;
  centre /= double(uv.size());
  for (Vec2& p : uv) p -= centre;
  const geom2::TriangleLocator base(uv, chart.triangles);
  std::mt19937 gen(20261224);
  auto uniform = [&](double lo, double hi) { return std::uniform_real_distribution<double>(lo, hi)(gen); };
  std::size_t inside = 0, outside = 0;
  for (double scale : {1e-3, 0.37, 0.9, 1.0, std::exp(0.123), 2.5, 7e3}) {
    std::vector<Vec2> scaled = uv;
    for (Vec2& p : scaled) p *= scale;
    const geom2::TriangleLocator fresh(scaled, chart.triangles);
    // Queries where the answer is delicate: on scaled vertices and edges (inside, between
    // triangles), just off them, and at random over and around the chart.
    std::vector<Vec2> queries;
    for (std::size_t t = 0; t < chart.triangles.size(); t += 3) {
      const auto& tri = chart.triangles[t];
      const Vec2 a = scaled[std::size_t(tri[0])], b = scaled[std::size_t(tri[1])];
      queries.push_back(a);
      queries.push_back(0.5 * (a + b));
      queries.push_back(a + (b - a) * 1e-13);
      queries.push_back(a + Vec2(-(b - a).y, (b - a).x) * 1e-12);
    }
    for (int i = 0; i < 3000; ++i) queries.push_back(scale * Vec2(uniform(-1.4, 1.4), uniform(-1.4, 1.4)));
    for (double tol : {1e-12, 1e-9, 1e-4})  // (with none, see the header)
      for (const Vec2& q : queries) {
        const bool want = fresh.locate(q, tol).has_value();
        ASSERT_EQ(base.containsScaled(q, scale, tol), want) << "scale " << scale << " tol " << tol << " at " << q.x << ", " << q.y;
        (want ? inside : outside) += 1;
      }
  }
  EXPECT_GT(inside, 1000u);
  EXPECT_GT(outside, 1000u);
  // No scale, or not a finite one: nothing is inside.
  EXPECT_FALSE(base.containsScaled(Vec2(0), 0.0));
  EXPECT_FALSE(base.containsScaled(Vec2(0), std::nan("")));
  EXPECT_FALSE(base.containsScaled(Vec2(std::nan(""), 0), 1.0));
}

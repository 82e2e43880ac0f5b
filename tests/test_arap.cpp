// ARAP's line search and energies (param/arap.h) against the full measures they stand for:
// the counts it ends with are a full recount's (it counts branch points on the border only
// while no triangle can flip), and its energies, from the closest rotations, are arapEnergy.
// The fold-free contract itself (no new folds, energy never rising) is in
// test_chart_fold_free.cpp.
#include <gtest/gtest.h>

#include <cmath>

#include "param/arap.h"
#include "param/lscm.h"
#include "param/tutte.h"
#include "surface/primitives.h"
#include "surface/region.h"
#include "mesh_checks.h"

using namespace jz;

namespace {

// The unit sphere less a small cap around the south pole, grown from the north pole.
surface::Region deepCup(const surface::Mesh& sphere, double radius) {
  return surface::growCircularRegion(sphere, test::nearestFace(sphere, Vec3(0, 0, 1)), Vec3(0, 0, 1), radius);
}

}  // namespace

// The line search counts branch points only on the chart's border while every triangle stays
// positive (param/arap.cpp: an interior vertex's angle sum is a multiple of 2 pi that cannot
// jump). Started from a fold-free chart with a branch point inside and a border to move, the
// counts it ends with must be the full ones; a shortcut that forgot the interior's branch
// points, or the border's, would differ.
TEST(Arap, CountsMatchAFullRecount) {
  const surface::Mesh sphere = surface::makeIcosphere(4);
  std::vector<param::Chart> starts;
  for (double radius : {1.0, 1.6}) starts.push_back(param::computeTutte(sphere, deepCup(sphere, radius).faces));
  starts.push_back(param::computeLscm(sphere, deepCup(sphere, 1.97).faces));  // folded
  // A cap whose chart wraps twice around its centre vertex, every triangle positive: the
  // Tutte chart with each vertex's polar angle around the centre doubled.
  {
    const surface::Region cap = deepCup(sphere, 0.8);
    param::Chart c = param::computeTutte(sphere, cap.faces);
    std::vector<int> degree(c.uv.size(), 0);
    for (const auto& t : c.triangles)
      for (int k : t) ++degree[std::size_t(k)];
    std::size_t centre = 0;
    double best = 1e300;
    for (std::size_t v = 0; v < c.uv.size(); ++v)
      if (glm::length(c.uv[v]) < best) best = glm::length(c.uv[v]), centre = v;
    const Vec2 o = c.uv[centre];
    for (Vec2& p : c.uv) {
      const Vec2 d = p - o;
      const double r = glm::length(d), a = std::atan2(d.y, d.x);
      p = o + r * Vec2(std::cos(2 * a), std::sin(2 * a));
    }
    if (c.flippedCount() == 0 && c.branchVertices() > 0) starts.push_back(c);
  }
  ASSERT_EQ(starts.size(), 4u) << "the wrapped chart must be fold-free with a branch point";
  ASSERT_GT(starts.back().branchVertices(), 0u);
  for (std::size_t i = 0; i < starts.size(); ++i) {
    param::Chart chart = starts[i];
    const param::ArapStats s = param::refineArap(sphere, chart);
    SCOPED_TRACE("start " + std::to_string(i));
    EXPECT_GT(s.rounds, 0);
    EXPECT_EQ(s.flipped, chart.flippedCount());
    EXPECT_EQ(s.crossings, chart.borderCrossings());
    EXPECT_EQ(s.branches, chart.branchVertices());
    EXPECT_LE(chart.branchVertices(), starts[i].branchVertices());
  }
}

// refineArap's energies come from the closest rotations (||J||^2 - 2 |(a + d, c - b)| + 2 per
// unit area), arapEnergy's from the singular values: the same sum, on a fold-free start, a
// folded one (flipped faces count with signed sigma2) and after every refinement.
TEST(Arap, EnergiesAreArapEnergy) {
  const surface::Mesh sphere = surface::makeIcosphere(4);
  std::vector<param::Chart> starts;
  for (double radius : {1.0, 1.6}) starts.push_back(param::computeTutte(sphere, deepCup(sphere, radius).faces));
  param::Chart folded = starts.front();  // a few vertices pushed across their neighbours
  for (std::size_t v = 5; v < folded.uv.size(); v += folded.uv.size() / 6) folded.uv[v] *= -0.5;
  ASSERT_GT(folded.flippedCount(), 0u);
  starts.push_back(folded);
  for (param::Chart& chart : starts) {
    const double start = param::arapEnergy(sphere, chart);
    const param::ArapStats s = param::refineArap(sphere, chart);
    EXPECT_NEAR(s.energy.front(), start, 1e-10 * start);
    EXPECT_NEAR(s.energy.back(), param::arapEnergy(sphere, chart), 1e-10 * start);
    EXPECT_LT(s.energy.back(), s.energy.front());
  }
}

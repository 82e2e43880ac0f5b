// The fold-free chart (param/tutte.h) and its ARAP refinement (param/arap.h): Tutte's
// embedding has no flipped triangle and no border crossing on a strongly curved region where
// LSCM folds (regions on the cow's legs, horns, ears); ARAP rounds never add folds and never
// raise the ARAP energy, which falls well below Tutte's; inner border loops are handled.
#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>

#include <cmath>
#include <map>

#include "io/mesh_io.h"
#include "param/arap.h"
#include "param/chart_frame.h"
#include "param/lscm.h"
#include "param/tutte.h"
#include "surface/primitives.h"
#include "surface/region.h"
#include "mesh_checks.h"
#include "test_support.h"

using namespace jz;

namespace {

using test::nearestFace;

// The unit sphere less a small cap around the south pole, grown from the north pole.
surface::Region deepCup(const surface::Mesh& sphere, double radius) {
  return surface::growCircularRegion(sphere, nearestFace(sphere, Vec3(0, 0, 1)), Vec3(0, 0, 1), radius);
}

std::size_t problems(const param::Chart& c) { return c.flippedCount() + c.borderCrossings() + c.branchVertices(); }

}  // namespace

TEST(ChartFoldFree, TutteHasNoFoldWhereLscmFolds) {
  // Circular regions of radius 0.12 of the diagonal on the cow (legs, horns, ears, tail: the
  // strongly curved places where LSCM folds), anchors at every 53rd face.
  const surface::Mesh cow = io::readMesh(test::dataPath("cgal_cow.obj"));
  const double radius = 0.12 * cow.bounds().diagonal();
  std::size_t lscmFolds = 0, disks = 0;
  for (std::size_t f = 0; f < cow.faceCount(); f += 53) {
    const auto p = cow.facePositions(surface::FaceId(f));
    surface::Region region = surface::growCircularRegion(cow, surface::FaceId(f), (p[0] + p[1] + p[2]) / 3.0, radius);
    surface::fillRegionHoles(cow, region, std::max<std::size_t>(8, region.faces.size() / 8));
    if (!surface::regionTopology(cow, region).isDisk()) continue;
    ++disks;
    if (problems(param::computeLscm(cow, region.faces)) == 0) continue;
    ++lscmFolds;
    param::Chart tutte = param::computeTutte(cow, region.faces);
    ASSERT_EQ(tutte.flippedCount(), 0u) << "face " << f;
    ASSERT_EQ(tutte.borderCrossings(), 0u) << "face " << f;
    ASSERT_EQ(tutte.branchVertices(), 0u) << "face " << f;
    param::refineArap(cow, tutte);
    ASSERT_EQ(problems(tutte), 0u) << "face " << f << " after ARAP";
  }
  // The case must be one LSCM gets wrong, or the test shows nothing.
  EXPECT_GE(lscmFolds, 3u) << "of " << disks << " disks";
}

TEST(ChartFoldFree, ArapNeverAddsFoldsAndLowersItsEnergy) {
  const surface::Mesh sphere = surface::makeIcosphere(4);
  for (double radius : {1.0, 1.6}) {
    const surface::Region cap = deepCup(sphere, radius);
    param::Chart chart = param::computeTutte(sphere, cap.faces);
    ASSERT_EQ(problems(chart), 0u);
    const double start = param::arapEnergy(sphere, chart);
    double last = start;
    for (int round = 0; round < 10; ++round) {
      param::ArapOptions one;
      one.iterations = 1;
      const param::ArapStats s = param::refineArap(sphere, chart, one);
      ASSERT_EQ(problems(chart), 0u) << "round " << round;
      EXPECT_NEAR(s.energy.front(), last, 1e-9 * start);
      EXPECT_LE(s.energy.back(), last * (1 + 1e-12)) << "round " << round;
      last = s.energy.back();
    }
    EXPECT_LT(last, 0.5 * start) << "radius " << radius;
  }
}

// A chart no longer wanted (the chart policy drops the fold-free chart it computes beside the
// others when one of theirs is taken): ARAP starts no round once told, and runs when not.
TEST(ChartFoldFree, ArapStartsNoRoundOnceCancelled) {
  const surface::Mesh sphere = surface::makeIcosphere(4);
  const surface::Region cap = deepCup(sphere, 1.6);
  const param::Chart start = param::computeTutte(sphere, cap.faces);
  std::atomic<bool> cancel{true};
  param::ArapOptions o;
  o.cancel = &cancel;
  param::Chart chart = start;
  EXPECT_EQ(param::refineArap(sphere, chart, o).rounds, 0);
  EXPECT_EQ(chart.uv, start.uv);
  cancel = false;
  EXPECT_GT(param::refineArap(sphere, chart, o).rounds, 0);
}

TEST(ChartFoldFree, ArapFromAFoldedStartNeverAddsFolds) {
  const surface::Mesh sphere = surface::makeIcosphere(4);
  const surface::Region cup = deepCup(sphere, 1.97);
  param::Chart chart = param::computeLscm(sphere, cup.faces);
  const std::size_t flipped = chart.flippedCount(), crossings = chart.borderCrossings(),
                    branches = chart.branchVertices();
  const param::ArapStats s = param::refineArap(sphere, chart);
  EXPECT_LE(chart.flippedCount(), flipped);
  EXPECT_LE(chart.borderCrossings(), crossings);
  EXPECT_LE(chart.branchVertices(), branches);
  for (std::size_t i = 1; i < s.energy.size(); ++i) EXPECT_LE(s.energy[i], s.energy[i - 1] * (1 + 1e-12));
}

TEST(ChartFoldFree, TutteOfARegionWithInnerHolesIsAnEmbedding) {
  // A flat grid with two islands of faces taken out: three border loops.
  const surface::Mesh grid = surface::makeGrid(24, 2.0, 0.3);
  std::vector<surface::FaceId> faces;
  for (std::size_t f = 0; f < grid.faceCount(); ++f) {
    const auto p = grid.facePositions(surface::FaceId(f));
    const Vec3 c = (p[0] + p[1] + p[2]) / 3.0;
    if (glm::length(Vec2(c.x - 0.4, c.y)) < 0.2 || glm::length(Vec2(c.x + 0.3, c.y + 0.3)) < 0.15) continue;
    faces.push_back(surface::FaceId(f));
  }
  const param::Chart chart = param::computeTutte(grid, faces);
  ASSERT_EQ(param::borderLoops(chart).size(), 3u);
  EXPECT_EQ(chart.flippedCount(), 0u);
  EXPECT_EQ(chart.borderCrossings(), 0u);
  EXPECT_EQ(chart.branchVertices(), 0u);
}

TEST(ChartFoldFree, ChartsAreDeterministic) {
  const surface::Mesh sphere = surface::makeIcosphere(3);
  const surface::Region cap = deepCup(sphere, 1.5);
  param::Chart a = param::computeTutte(sphere, cap.faces), b = param::computeTutte(sphere, cap.faces);
  param::refineArap(sphere, a);
  param::refineArap(sphere, b);
  ASSERT_EQ(a.uv.size(), b.uv.size());
  for (std::size_t v = 0; v < a.uv.size(); ++v) {
    EXPECT_EQ(a.uv[v].x, b.uv[v].x);
    EXPECT_EQ(a.uv[v].y, b.uv[v].y);
  }
}

// Each interior vertex of Tutte's chart is the weighted mean of its neighbours with the
// weights param/tutte.h names: w_ij = sqrt(m_ij m_ji) by default, Floater's m_ij for MeanValue
// (m_ij = sum over the triangles at i on edge ij of tan(theta_i / 2) / |x_j - x_i|), and
// both charts are embeddings. The weights are recomputed here from the 3D triangles.
TEST(ChartFoldFree, TutteSolvesTheWeightedMeanSystemItNames) {
  const surface::Mesh sphere = surface::makeIcosphere(4);
  const surface::Region cap = deepCup(sphere, 1.3);
  for (param::TutteWeights weights : {param::TutteWeights::SymmetricMeanValue, param::TutteWeights::MeanValue}) {
    param::TutteOptions o;
    o.weights = weights;
    const param::Chart chart = param::computeTutte(sphere, cap.faces, o);
    ASSERT_EQ(problems(chart), 0u);
    const std::size_t n = chart.vertices.size();
    std::vector<std::map<int, double>> m(n);  // m[i][j]
    for (const auto& t : chart.triangles)
      for (int k = 0; k < 3; ++k) {
        const Vec3 x = chart.positions[std::size_t(t[k])];
        const Vec3 a = chart.positions[std::size_t(t[(k + 1) % 3])] - x, b = chart.positions[std::size_t(t[(k + 2) % 3])] - x;
        const double theta = std::acos(glm::dot(a, b) / (glm::length(a) * glm::length(b)));
        m[std::size_t(t[k])][t[(k + 1) % 3]] += std::tan(theta / 2) / glm::length(a);
        m[std::size_t(t[k])][t[(k + 2) % 3]] += std::tan(theta / 2) / glm::length(b);
      }
    std::vector<char> border(n, 0);
    for (const auto& loop : param::borderLoops(chart))
      for (int v : loop) border[std::size_t(v)] = 1;
    double radius = 0;
    for (const Vec2& p : chart.uv) radius = std::max(radius, glm::length(p));
    std::size_t interior = 0;
    for (std::size_t i = 0; i < n; ++i) {
      if (border[i]) continue;
      ++interior;
      Vec2 residual(0);
      double sum = 0;
      for (const auto& [j, mij] : m[i]) {
        const double w = weights == param::TutteWeights::MeanValue ? mij : std::sqrt(mij * m[std::size_t(j)].at(int(i)));
        residual += w * (chart.uv[i] - chart.uv[std::size_t(j)]);
        sum += w;
      }
      ASSERT_LT(glm::length(residual), 1e-9 * sum * radius) << "vertex " << i;
    }
    EXPECT_GT(interior, n / 2);
  }
}

// A flat annulus whose hole is 1e-4 of its radius, with as many vertices on the hole's border
// as on the outer one (rings of 300 vertices at geometrically growing radii: thin triangles
// near the hole, and a fan centre of 300 neighbours closing it for the solve). Tutte's chart
// of a flat region keeps the hole about as small as it is (an isometry up to the circle's
// pull would keep its share of the area exactly), with either weighting, and has no fold.
TEST(ChartFoldFree, TutteKeepsATinyHoleWithManyBorderVerticesSmall) {
  constexpr int kRing = 300, kRings = 40;
  const double inner = 1e-4;
  std::vector<Vec3> pos;
  std::vector<std::array<int, 3>> tris;
  for (int r = 0; r <= kRings; ++r) {
    const double radius = inner * std::pow(1 / inner, double(r) / kRings);
    for (int i = 0; i < kRing; ++i) {
      const double a = 2 * kPi * (i + 0.5 * (r % 2)) / kRing;
      pos.emplace_back(radius * std::cos(a), radius * std::sin(a), 0.0);
    }
  }
  auto at = [&](int r, int i) { return r * kRing + (i % kRing); };
  for (int r = 0; r < kRings; ++r)
    for (int i = 0; i < kRing; ++i) {
      // counter-clockwise seen from +z
      const int a = at(r, i), b = at(r, i + 1), c = at(r + 1, i), d = at(r + 1, i + 1);
      if (r % 2 == 0) {
        tris.push_back({a, b, c});
        tris.push_back({b, d, c});
      } else {
        tris.push_back({a, d, c});
        tris.push_back({a, b, d});
      }
    }
  const surface::Mesh annulus = surface::Mesh::fromTriangles(pos, tris);
  std::vector<surface::FaceId> faces;
  for (std::size_t f = 0; f < annulus.faceCount(); ++f) faces.push_back(surface::FaceId(f));
  for (param::TutteWeights weights : {param::TutteWeights::SymmetricMeanValue, param::TutteWeights::MeanValue}) {
    param::TutteOptions o;
    o.weights = weights;
    const param::Chart chart = param::computeTutte(annulus, faces, o);
    EXPECT_EQ(problems(chart), 0u);
    const auto loops = param::borderLoops(chart);
    ASSERT_EQ(loops.size(), 2u);
    // The hole's area in the chart over the outer circle's (both by the shoelace formula).
    auto area = [&](const std::vector<int>& loop) {
      double s = 0;
      for (std::size_t i = 0; i < loop.size(); ++i)
        s += cross2(chart.uv[std::size_t(loop[i])], chart.uv[std::size_t(loop[(i + 1) % loop.size()])]);
      return std::abs(0.5 * s);
    };
    const double a0 = area(loops[0]), a1 = area(loops[1]);
    const double share = std::min(a0, a1) / std::max(a0, a1);
    EXPECT_LT(share, 100 * inner * inner) << "weights " << int(weights);
  }
}

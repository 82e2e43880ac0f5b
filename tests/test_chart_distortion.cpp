// Distortion measures (param/distortion.h) against closed forms: on a flat grid whose chart is
// a known linear map A, every face's singular values are A's, the hole under a pattern has
// 1/det(A) times its chart area (concave loops and holes included), and the reach is the
// farthest pattern vertex mapped back through A^-1.
#include <gtest/gtest.h>

#include <cmath>

#include "param/arap.h"
#include "param/chart_frame.h"
#include "param/distortion.h"
#include "param/embedding_problem.h"
#include "param/lscm.h"
#include "surface/primitives.h"
#include "mapped_chart.h"

using namespace jz;

namespace {

struct Linear {
  double a, b, c, d;  // [[a, b], [c, d]]
  [[nodiscard]] Vec2 operator()(const Vec2& p) const { return {a * p.x + b * p.y, c * p.x + d * p.y}; }
  [[nodiscard]] double det() const { return a * d - b * c; }
  [[nodiscard]] Linear inverse() const { return {d / det(), -b / det(), -c / det(), a / det()}; }
};

// R(theta) diag(s1, s2) R(phi): singular values s1, |s2| by construction.
Linear composed(double theta, double s1, double s2, double phi) {
  const double ct = std::cos(theta), st = std::sin(theta), cp = std::cos(phi), sp = std::sin(phi);
  // [ct -st; st ct] [s1 0; 0 s2] [cp -sp; sp cp]
  return {ct * s1 * cp - st * s2 * sp, -ct * s1 * sp - st * s2 * cp,
          st * s1 * cp + ct * s2 * sp, -st * s1 * sp + ct * s2 * cp};
}

param::Chart mappedGrid(const surface::Mesh& grid, const Linear& m) {
  return test::mappedChart(grid, [&](const Vec3& p) { return m(Vec2(p.x, p.y)); });
}

// The faces of a sphere whose centroid lies above height z.
std::vector<surface::FaceId> capAbove(const surface::Mesh& sphere, double z) {
  std::vector<surface::FaceId> cap;
  for (std::size_t f = 0; f < sphere.faceCount(); ++f) {
    const auto p = sphere.facePositions(surface::FaceId(f));
    if ((p[0] + p[1] + p[2]).z / 3.0 > z) cap.push_back(surface::FaceId(f));
  }
  return cap;
}

std::vector<Vec2> square(Vec2 c, double h, bool ccw) {
  std::vector<Vec2> s{c + Vec2(-h, -h), c + Vec2(h, -h), c + Vec2(h, h), c + Vec2(-h, h)};
  if (!ccw) std::reverse(s.begin(), s.end());
  return s;
}

}  // namespace

TEST(ChartDistortion, SingularValuesOfAKnownAffineMap) {
  const surface::Mesh grid = surface::makeGrid(8, 2.0, 0.3);
  for (const auto& [s1, s2] : {std::pair{3.0, 0.5}, std::pair{1.0, 1.0}, std::pair{0.7, -0.2}}) {
    const Linear m = composed(0.4, s1, s2, -1.1);
    const param::Chart chart = mappedGrid(grid, m);
    for (std::size_t i = 0; i < chart.triangles.size(); ++i) {
      const param::SingularValues sv = param::faceSingularValues(grid, chart, i);
      EXPECT_NEAR(sv.sigma1, std::max(std::abs(s1), std::abs(s2)), 1e-12);
      // sigma2 carries the sign of the determinant (a mirrored map flips every face).
      EXPECT_NEAR(sv.sigma2, s1 * s2 / std::max(std::abs(s1), std::abs(s2)), 1e-12);
    }
  }
}

TEST(ChartDistortion, HoleAreaAndReachOfAPatternUnderALinearChart) {
  const surface::Mesh grid = surface::makeGrid(20, 6.0, 0.35);
  const Linear m = composed(0.3, 1.6, 0.8, 0.9);  // det 1.28
  const param::Chart chart = mappedGrid(grid, m);
  const Linear inv = m.inverse();
  // A square with a square hole, and a concave L (clipping must get concave loops right);
  // all well inside the chart of the grid.
  std::vector<std::vector<Vec2>> loops{square(Vec2(0.3, -0.2), 0.6, true), square(Vec2(0.4, -0.1), 0.2, false),
                                       {{-1.2, 0.5}, {-0.4, 0.5}, {-0.4, 0.7}, {-1.0, 0.7}, {-1.0, 1.3}, {-1.2, 1.3}}};
  double chartArea = 0;
  double farthest = 0;
  for (const auto& l : loops) {
    for (std::size_t i = 0; i < l.size(); ++i) {
      chartArea += 0.5 * cross2(l[i], l[(i + 1) % l.size()]);
      farthest = std::max(farthest, glm::length(inv(l[i])));
    }
  }
  const param::PatternDistortion d = param::patternDistortion(grid, chart, loops, Vec3(0));
  EXPECT_NEAR(d.patternArea, 1.44 - 0.16 + 0.16 + 0.12, 1e-12);
  EXPECT_NEAR(d.patternArea, chartArea, 1e-12);
  EXPECT_NEAR(d.holeArea, chartArea / m.det(), 1e-10);
  EXPECT_NEAR(d.areaRatio, 1 / m.det(), 1e-10);
  EXPECT_NEAR(d.reach, farthest, 1e-10);
  EXPECT_NEAR(d.maxScale, 1.6, 1e-12);
  EXPECT_NEAR(d.minScale, 0.8, 1e-12);
  EXPECT_NEAR(d.maxAnisotropy, 2.0, 1e-12);
  EXPECT_EQ(d.foldedCovered, 0u);
  EXPECT_GT(d.coveredFaces, 10u);
  EXPECT_LT(d.coveredFaces, chart.triangles.size() / 2);
}

TEST(ChartDistortion, FoldedFacesUnderThePatternAreCounted) {
  const surface::Mesh grid = surface::makeGrid(6, 2.0);
  param::Chart chart = mappedGrid(grid, {1, 0, 0, 1});
  // Pull one interior vertex across its neighbours: the faces around it flip.
  const int v = chart.localIndex(surface::VertexId(3 * 7 + 3));  // the grid's centre vertex
  chart.uv[v] += Vec2(0.8, 0.05);
  const auto d = param::patternDistortion(grid, chart, {square(Vec2(0), 0.9, true)}, Vec3(0));
  EXPECT_GT(d.foldedCovered, 0u);
  EXPECT_EQ(d.foldedCovered, chart.flippedCount());
  EXPECT_LE(d.minScale, 0);
}

// A chart keeps its vertices' positions (Chart::fromFaces) and the per-face loops read them; a
// chart built by hand, without them, asks the mesh: both give the same bits.
TEST(ChartDistortion, TheChartsOwnPositionsGiveWhatTheMeshGives) {
  const surface::Mesh sphere = surface::makeIcosphere(3);
  const std::vector<surface::FaceId> cap = capAbove(sphere, 0.2);
  param::Chart with = param::computeLscm(sphere, cap);
  ASSERT_EQ(with.positions.size(), with.vertices.size());
  for (std::size_t i = 0; i < with.faces.size(); ++i) {
    const auto a = with.facePositions(sphere, i), b = sphere.facePositions(with.faces[i]);
    for (int k = 0; k < 3; ++k) ASSERT_EQ(a[std::size_t(k)], b[std::size_t(k)]);
    ASSERT_EQ(with.faceArea(sphere, i), sphere.faceArea(with.faces[i]));
  }
  param::Chart without = with;
  without.positions.clear();
  param::ChartFrameOptions frame;
  frame.scaleRadius = 0.3;  // the scale over the faces near the anchor: every face's position read
  param::normalizeChart(sphere, with, param::ChartAnchor{0, Vec3(1.0 / 3)}, frame);
  param::normalizeChart(sphere, without, param::ChartAnchor{0, Vec3(1.0 / 3)}, frame);
  ASSERT_EQ(with.uv, without.uv);
  EXPECT_EQ(param::arapEnergy(sphere, with), param::arapEnergy(sphere, without));
  EXPECT_EQ(param::embeddingProblem(sphere, with, 2.0), param::embeddingProblem(sphere, without, 2.0));
  std::vector<Vec2> loop;
  for (int i = 0; i < 40; ++i) loop.push_back(0.3 * Vec2(std::cos(0.05 + i * kPi / 20), std::sin(0.05 + i * kPi / 20)));
  const Vec3 anchor = sphere.pointAt(with.faces[0], Vec3(1.0 / 3));
  const auto d1 = param::patternDistortion(sphere, with, {loop}, anchor);
  const auto d2 = param::patternDistortion(sphere, without, {loop}, anchor);
  EXPECT_GT(d1.coveredFaces, 10u);
  EXPECT_EQ(d1.holeArea, d2.holeArea);
  EXPECT_EQ(d1.reach, d2.reach);
  EXPECT_EQ(d1.maxScale, d2.maxScale);
  EXPECT_EQ(d1.minScale, d2.minScale);
  param::refineArap(sphere, with);
  param::refineArap(sphere, without);
  EXPECT_EQ(with.uv, without.uv);
}


namespace {

// Sutherland-Hodgman of the whole loop against every triangle: what patternDistortion computed
// before it skipped the triangles no loop edge meets.
std::vector<Vec2> clipped(std::vector<Vec2> poly, const std::array<Vec2, 3>& ccw) {
  for (int k = 0; k < 3 && !poly.empty(); ++k) {
    const Vec2 a = ccw[std::size_t(k)], b = ccw[std::size_t((k + 1) % 3)];
    std::vector<Vec2> out;
    for (std::size_t i = 0; i < poly.size(); ++i) {
      const Vec2 p = poly[i], q = poly[(i + 1) % poly.size()];
      const double sp = cross2(b - a, p - a), sq = cross2(b - a, q - a);
      if (sp >= 0) out.push_back(p);
      if ((sp >= 0) != (sq >= 0)) out.push_back(p + (q - p) * (sp / (sp - sq)));
    }
    poly = std::move(out);
  }
  return poly;
}

double signedArea(const std::vector<Vec2>& l) {
  double a = 0;
  for (std::size_t i = 0; i < l.size(); ++i) a += 0.5 * cross2(l[i], l[(i + 1) % l.size()]);
  return a;
}

}  // namespace

// The triangles under a loop that no edge of it meets count whole (or not at all) without
// being clipped: the figures are those of clipping every loop against every triangle, on a
// curved LSCM chart under a wavy loop with a hole and a concave L, where most covered
// triangles lie wholly inside.
TEST(ChartDistortion, TrianglesNoLoopEdgeMeetsCountAsClippingCountsThem) {
  const surface::Mesh sphere = surface::makeIcosphere(5);
  const std::vector<surface::FaceId> cap = capAbove(sphere, 0.1);
  param::Chart chart = param::computeLscm(sphere, cap);
  param::normalizeChart(sphere, chart, param::ChartAnchor{0, Vec3(1.0 / 3)}, {});
  std::vector<std::vector<Vec2>> loops(3);
  for (int i = 0; i < 180; ++i) {
    const double t = 2 * kPi * i / 180;
    loops[0].push_back(Vec2(0.05, 0) + (0.5 + 0.12 * std::sin(6 * t)) * Vec2(std::cos(t), std::sin(t)));
    loops[1].push_back(Vec2(0.1, 0.05) + 0.15 * Vec2(std::cos(-t), std::sin(-t)));  // a hole: clockwise
  }
  loops[2] = {{-0.9, 0.5}, {-0.7, 0.5}, {-0.7, 0.75}, {-0.3, 0.75}, {-0.3, 0.9}, {-0.9, 0.9}};
  const Vec3 anchor = sphere.pointAt(chart.faces[0], Vec3(1.0 / 3));
  const param::PatternDistortion d = param::patternDistortion(sphere, chart, loops, anchor);

  double hole = 0, reach = 0;
  std::size_t covered = 0, whole = 0;
  for (std::size_t i = 0; i < chart.triangles.size(); ++i) {
    const auto& t = chart.triangles[i];
    const std::array<Vec2, 3> c{chart.uv[t[0]], chart.uv[t[1]], chart.uv[t[2]]};
    const double area = 0.5 * cross2(c[1] - c[0], c[2] - c[0]);
    const std::array<Vec2, 3> ccw = area > 0 ? c : std::array<Vec2, 3>{c[0], c[2], c[1]};
    const auto p3 = chart.facePositions(sphere, i);
    double a = 0, faceReach = 0;
    for (const auto& loop : loops) {
      const std::vector<Vec2> poly = clipped(loop, ccw);
      if (poly.size() < 3) continue;
      a += signedArea(poly);
      for (const Vec2& p : poly) {
        const double b1 = 0.5 * cross2(p - c[0], c[2] - c[0]) / area, b2 = 0.5 * cross2(c[1] - c[0], p - c[0]) / area;
        faceReach = std::max(faceReach, glm::length((1 - b1 - b2) * p3[0] + b1 * p3[1] + b2 * p3[2] - anchor));
      }
    }
    if (!(std::abs(a) > 1e-12 * std::abs(area))) continue;
    ++covered;
    whole += std::abs(std::abs(a) - std::abs(area)) < 1e-12 * std::abs(area);
    hole += a * chart.faceArea(sphere, i) / std::abs(area);
    reach = std::max(reach, faceReach);
  }
  ASSERT_GT(covered, 500u);
  EXPECT_GT(whole, covered / 2);  // most covered triangles take the path without clipping
  EXPECT_EQ(d.coveredFaces, covered);
  EXPECT_NEAR(d.holeArea, hole, 1e-12 * hole);
  EXPECT_NEAR(d.reach, reach, 1e-12 * reach);
}

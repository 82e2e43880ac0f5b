// The split CDT (geom2/split_cdt.h: crossings computed exactly once, rounded, certified)
// against the exact one (CGAL's Constrained_triangulation_plus_2 over exact constructions):
// the same regions with the same tags (areas per parity class), the same crossings, the same
// intact constraints; degenerate inputs the certificate cannot vouch for go to the exact
// path. And on the test meshes: cuts through either give the same hole and the same
// untouched faces.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <random>

#include "core/error.h"
#include "geom2/cdt.h"
#include "geom2/split_cdt.h"
#include "io/mesh_io.h"
#include "pattern/pattern_registry.h"
#include "scene/place_pattern.h"
#include "surface/face_replacement.h"
#include "test_support.h"
#include "trim/cut_pattern.h"

using namespace jz;

namespace {

double triArea(const geom2::CdtResult& r, std::size_t t) {
  const auto& v = r.vertices;
  const auto& c = r.triangles[t];
  return 0.5 * cross2(v[std::size_t(c[1])] - v[std::size_t(c[0])], v[std::size_t(c[2])] - v[std::size_t(c[0])]);
}

std::map<std::uint32_t, double> areaByParity(const geom2::CdtResult& r) {
  std::map<std::uint32_t, double> a;
  for (std::size_t t = 0; t < r.triangles.size(); ++t) a[r.parity[t]] += triArea(r, t);
  return a;
}

std::vector<Vec2> crossingPoints(const geom2::CdtResult& r) {
  std::vector<Vec2> p;
  for (std::size_t v = 0; v < r.vertices.size(); ++v)
    if (r.sourcePoint[v] < 0) p.push_back(r.vertices[v]);
  std::sort(p.begin(), p.end(), [](const Vec2& a, const Vec2& b) { return std::tie(a.x, a.y) < std::tie(b.x, b.y); });
  return p;
}

// Split and exact agree: tags per area, crossings (to round-off), intact constraints, input
// points' vertices; the split triangles are counter-clockwise (their rounded points).
void expectSameAsExact(const geom2::CdtInput& in, const std::string& what) {
  const geom2::CdtResult e = geom2::constrainedDelaunay(in, geom2::CdtMethod::Exact);
  const geom2::CdtResult s = geom2::constrainedDelaunay(in, geom2::CdtMethod::Split);
  ASSERT_EQ(s.method, geom2::CdtMethod::Split) << what;
  if (s.vertices.empty()) return;  // refused: Auto takes the exact path (tested below)
  EXPECT_EQ(s.intact, e.intact) << what;
  ASSERT_EQ(s.pointVertex.size(), e.pointVertex.size());
  for (std::size_t i = 0; i < in.points.size(); ++i) {
    EXPECT_EQ(s.vertices[std::size_t(s.pointVertex[i])], e.vertices[std::size_t(e.pointVertex[i])]) << what;
    EXPECT_EQ(s.sourcePoint[std::size_t(s.pointVertex[i])], e.sourcePoint[std::size_t(e.pointVertex[i])]) << what;
  }
  const auto cs = crossingPoints(s), ce = crossingPoints(e);
  ASSERT_EQ(cs.size(), ce.size()) << what;
  double scale = 0;
  for (const Vec2& p : in.points) scale = std::max({scale, std::abs(p.x), std::abs(p.y)});
  // (Both near the exact point: the split path within a few units of round-off, the exact
  // path as CGAL rounds a lazy number, which may stop at a wider interval.)
  for (std::size_t i = 0; i < cs.size(); ++i) EXPECT_LE(glm::length(cs[i] - ce[i]), 1e-12 * scale) << what;
  for (std::size_t t = 0; t < s.triangles.size(); ++t) EXPECT_GT(triArea(s, t), 0) << what;
  const auto as = areaByParity(s), ae = areaByParity(e);
  ASSERT_EQ(as.size(), ae.size()) << what;
  for (const auto& [tag, area] : ae) {
    ASSERT_TRUE(as.count(tag)) << what << " tag " << tag;
    EXPECT_NEAR(as.at(tag), area, 1e-12 * scale * scale) << what << " tag " << tag;
  }
}

// A triangulated square grid (n x n cells, each split along a diagonal) as constraints of
// tag 1 on its border, 0 inside, and a closed polygon of tag 2 over it: the band's shape.
geom2::CdtInput gridWithLoop(int n, const geom2::Loop& loop) {
  geom2::CdtInput in;
  for (int y = 0; y <= n; ++y)
    for (int x = 0; x <= n; ++x) in.points.emplace_back(double(x) / n, double(y) / n);
  auto id = [&](int x, int y) { return y * (n + 1) + x; };
  auto add = [&](int a, int b, std::uint32_t tag) {
    in.constraints.emplace_back(a, b);
    in.tags.push_back(tag);
  };
  for (int y = 0; y <= n; ++y)
    for (int x = 0; x <= n; ++x) {
      if (x < n) add(id(x, y), id(x + 1, y), y == 0 || y == n ? 1u : 0u);
      if (y < n) add(id(x, y), id(x, y + 1), x == 0 || x == n ? 1u : 0u);
      if (x < n && y < n) add(id(x, y), id(x + 1, y + 1), 0u);
    }
  const int base = int(in.points.size());
  for (std::size_t i = 0; i < loop.size(); ++i) {
    in.points.push_back(loop[i]);
    add(base + int(i), base + int((i + 1) % loop.size()), 2u);
  }
  return in;
}

geom2::Loop circle(int n, double r, Vec2 c, double phase) {
  geom2::Loop l;
  for (int i = 0; i < n; ++i) {
    const double a = phase + 2 * kPi * i / n;
    l.push_back(c + r * Vec2(std::cos(a), std::sin(a)));
  }
  return l;
}

}  // namespace

TEST(SplitCdt, CircleOverAGridMatchesTheExactCdt) {
  for (int n : {3, 8, 20})
    for (double phase : {0.1, 0.7, 1.3}) {
      const auto in = gridWithLoop(n, circle(37, 0.31, Vec2(0.503, 0.497), phase));
      const auto s = geom2::constrainedDelaunay(in, geom2::CdtMethod::Split);
      EXPECT_FALSE(s.vertices.empty()) << "n " << n << ": a generic input is certified";
      expectSameAsExact(in, "grid " + std::to_string(n) + " phase " + std::to_string(phase));
      // Inside the loop and the grid: the circle's polygon area.
      double polygonArea = 0;
      const auto l = circle(37, 0.31, Vec2(0.503, 0.497), phase);
      for (std::size_t i = 0; i < l.size(); ++i) polygonArea += 0.5 * cross2(l[i], l[(i + 1) % l.size()]);
      EXPECT_NEAR(areaByParity(s)[3], polygonArea, 1e-13);
    }
}

TEST(SplitCdt, AutoTakesTheSplitPathOnGenericInputAndTheExactOneOtherwise) {
  const auto generic = gridWithLoop(6, circle(19, 0.3, Vec2(0.51, 0.49), 0.2));
  EXPECT_EQ(geom2::constrainedDelaunay(generic).method, geom2::CdtMethod::Split);
  // A pattern vertex exactly on a grid edge (a T-junction), a pattern edge along a grid edge
  // (overlap), and a pattern edge through a grid vertex: no proper crossing, so exact.
  // (Grid lines at k / 6; 0.5 = 3 / 6 exactly; dyadic coordinates keep these exact.)
  const std::vector<std::pair<std::string, geom2::Loop>> degenerate = {
      {"vertex on an edge", {{0.25, 0.5}, {0.45, 0.61}, {0.3, 0.8}}},
      {"edge along an edge", {{0.5, 0.5}, {2.0 / 3.0 + 1e-3, 0.5}, {0.6, 0.8}}},
      {"edge through a vertex", {{0.25, 0.375}, {0.75, 0.625}, {0.5, 0.9}}},
  };
  for (const auto& [what, loop] : degenerate) {
    const auto in = gridWithLoop(6, loop);
    const auto a = geom2::constrainedDelaunay(in);
    EXPECT_EQ(a.method, geom2::CdtMethod::Exact) << what;
    const auto s = geom2::constrainedDelaunay(in, geom2::CdtMethod::Split);
    EXPECT_TRUE(s.vertices.empty()) << what << ": refused";
    EXPECT_EQ(s.method, geom2::CdtMethod::Split);
  }
}

TEST(SplitCdt, ThreeConstraintsThroughOnePointGoExact) {
  // The unit square (tag 1, closed) with its two diagonals and a third segment through their
  // crossing (0.5, 0.5) (structural). (Tags mark regions only when they form closed loops:
  // open ones give a parity that depends on the path, so every test closes its loops.)
  geom2::CdtInput in;
  in.points = {{0, 0}, {1, 0}, {1, 1}, {0, 1}, {0.25, 0.5}, {0.75, 0.5}};
  in.constraints = {{0, 1}, {1, 2}, {2, 3}, {3, 0}, {0, 2}, {1, 3}, {4, 5}};
  in.tags = {1, 1, 1, 1, 0, 0, 0};
  EXPECT_EQ(geom2::constrainedDelaunay(in).method, geom2::CdtMethod::Exact);
  // Without the third: one crossing, certified, the same as exact.
  in.constraints.pop_back();
  in.tags.pop_back();
  EXPECT_EQ(geom2::constrainedDelaunay(in).method, geom2::CdtMethod::Split);
  expectSameAsExact(in, "two diagonals");
}

TEST(SplitCdt, CrossingsThatNearlyCoincideAreCertifiedOrGoExact) {
  // Many nearly concurrent lines crossing a long edge within a few units of round-off of each
  // other, and slivers: whichever path is taken, the answer is the exact one's.
  for (int k = 1; k <= 40; ++k) {
    geom2::CdtInput in;
    in.points = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
    in.constraints = {{0, 1}, {1, 2}, {2, 3}, {3, 0}, {0, 2}};
    in.tags = {1, 1, 1, 1, 0};
    for (int j = 0; j < 6; ++j) {
      // A thin closed triangle per j; their long edges nearly coincide.
      const double eps = std::ldexp(1.0, -50) * k * j;
      const int a = int(in.points.size());
      in.points.push_back({0.3 + eps, 0.2});
      in.points.push_back({0.7 - eps, 0.8 + 1e-17 * j});
      in.points.push_back({0.3 + eps + 1e-3 * (j + 1), 0.2 - 1e-3});
      for (int e = 0; e < 3; ++e) {
        in.constraints.emplace_back(a + e, a + (e + 1) % 3);
        in.tags.push_back(2u << j);
      }
    }
    const auto r = geom2::constrainedDelaunay(in);
    const auto e = geom2::constrainedDelaunay(in, geom2::CdtMethod::Exact);
    EXPECT_EQ(r.intact, e.intact) << k;
    const auto ar = areaByParity(r), ae = areaByParity(e);
    for (const auto& [tag, area] : ae) EXPECT_NEAR(ar.count(tag) ? ar.at(tag) : 0.0, area, 1e-14) << k << " tag " << tag;
    expectSameAsExact(in, "near-concurrent " + std::to_string(k));
  }
}

TEST(SplitCdt, RandomSegmentsOnACoarseLatticeAndOffIt) {
  // Triangles on coarse lattice points make touching, collinear and concurrent constraints
  // common; jittered ones make generic crossings. Either way the two paths agree.
  std::mt19937 rng(3);
  std::uniform_int_distribution<int> lattice(0, 6);
  std::uniform_real_distribution<double> jitter(-1e-3, 1e-3);
  int split = 0;
  for (int it = 0; it < 300; ++it) {
    geom2::CdtInput in;
    const bool onLattice = it % 2 == 0;
    const int n = 4 + it % 9;
    // n closed triangles, each with its own tag bit (of five).
    for (int i = 0; i < 3 * n; ++i) {
      Vec2 p(lattice(rng), lattice(rng));
      if (!onLattice) p += Vec2(jitter(rng), jitter(rng));
      in.points.push_back(p);
    }
    for (int i = 0; i < n; ++i)
      for (int e = 0; e < 3; ++e) {
        in.constraints.emplace_back(3 * i + e, 3 * i + (e + 1) % 3);
        in.tags.push_back(1u << (i % 5));
      }
    try {
      const auto r = geom2::constrainedDelaunay(in);
      split += r.method == geom2::CdtMethod::Split;
      expectSameAsExact(in, "random " + std::to_string(it));
    } catch (const Error& e) {
      ADD_FAILURE() << it << ": " << e.what();
    }
  }
  EXPECT_GT(split, 100) << "most jittered inputs are certified";
}

TEST(SplitCdt, CutsOnTheTestMeshesGiveTheSameHoleAndTheSameUntouchedFaces) {
  // Random placements on the test meshes (fixed seed), each cut twice: band CDT exact and
  // Auto. Same outcome (or the same refusal), the same faces removed (so every face outside
  // the band bit-identical, the mesh's own), the same hole: its boundary edges to round-off
  // of the crossings, the same area left.
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(0, 1);
  int cuts = 0, splitCuts = 0;
  for (const char* file : {"npm_bunny.obj", "cgal_cow.obj", "cgal_head.obj", "cgal_pig.obj", "cgal_elephant-with-holes.obj"}) {
    const surface::Mesh m = io::readMesh(test::dataPath(file));
    const double diag = m.bounds().diagonal();
    for (int it = 0; it < 24; ++it) {
      const auto& pats = pattern::allPatterns();
      const auto& info = pats[rng() % pats.size()];
      if (info.needsRegion) continue;
      scene::Placement p;
      p.pattern = info.id;
      p.scale = diag * (0.02 + 0.08 * u(rng));
      p.rotationDeg = 360 * u(rng);
      if (info.takesPoints()) p.points = {{-0.6, -0.1}, {-0.2, 0.15}, {0.3, 0.05}, {0.6, -0.2}};
      const double a = u(rng), b = u(rng) * (1 - a);
      const scene::SurfaceAnchor anchor{surface::FaceId(rng() % m.faceCount()), Vec3(a, b, 1 - a - b)};
      scene::PreparedPlacement prep;
      try {
        prep = scene::preparePlacement(m, p, anchor);
      } catch (const Error&) {
        continue;
      }
      const std::string what = std::string(file) + " " + p.pattern + " face " + std::to_string(anchor.face);
      trim::CutOptions exact, fast;
      exact.clearance = fast.clearance = prep.clearance;
      exact.cdtMethod = geom2::CdtMethod::Exact;
      std::optional<trim::CutPlan> pe, pf;
      std::string ee, ef;
      try { pe = trim::planCut(m, prep.chart, prep.patternInChart, exact); } catch (const Error& e) { ee = e.what(); }
      try { pf = trim::planCut(m, prep.chart, prep.patternInChart, fast); } catch (const Error& e) { ef = e.what(); }
      ASSERT_EQ(ee, ef) << what;
      if (!pe) continue;
      ++cuts;
      splitCuts += !pf->cdtExact;
      EXPECT_EQ(pe->replacement.remove, pf->replacement.remove) << what;
      EXPECT_EQ(pe->bandFaces, pf->bandFaces) << what;
      EXPECT_NEAR(pe->removedArea, pf->removedArea, 1e-12 * diag * diag) << what;
      // The holes' rims: boundary edges of the cut meshes, sorted, to round-off.
      auto rims = [&](const trim::CutPlan& plan, double& area) {
        surface::Mesh cut = m;
        surface::replaceFaces(cut, plan.replacement);
        area = 0;
        std::vector<std::pair<Vec3, Vec3>> edges;
        for (std::size_t f = 0; f < cut.faceCount(); ++f) {
          area += cut.faceArea(surface::FaceId(f));
          const auto v = cut.faceVertices(surface::FaceId(f));
          const auto n = cut.faceNeighbors(surface::FaceId(f));
          for (int k = 0; k < 3; ++k)
            if (n[std::size_t(k)] == surface::kInvalid) edges.emplace_back(cut.position(v[std::size_t(k)]), cut.position(v[std::size_t((k + 1) % 3)]));
        }
        auto lessV = [](const Vec3& x, const Vec3& y) { return std::tie(x.x, x.y, x.z) < std::tie(y.x, y.y, y.z); };
        std::sort(edges.begin(), edges.end(), [&](const auto& x, const auto& y) {
          return lessV(x.first, y.first) || (x.first == y.first && lessV(x.second, y.second));
        });
        return edges;
      };
      double areaE = 0, areaF = 0;
      const auto re = rims(*pe, areaE), rf = rims(*pf, areaF);
      EXPECT_NEAR(areaE, areaF, 1e-12 * diag * diag) << what;
      ASSERT_EQ(re.size(), rf.size()) << what;
      std::size_t far = 0;
      for (std::size_t i = 0; i < re.size(); ++i)
        far += glm::length(re[i].first - rf[i].first) > 1e-12 * diag || glm::length(re[i].second - rf[i].second) > 1e-12 * diag;
      EXPECT_EQ(far, 0u) << what;
    }
  }
  EXPECT_GE(cuts, 40);
  EXPECT_GE(splitCuts, cuts * 9 / 10) << "the split path is the common case";
}

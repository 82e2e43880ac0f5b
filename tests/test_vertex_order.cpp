// One elimination order per region for its solvers (param/vertex_order.h's chartVertexOrder;
// LscmOptions, TutteOptions and ArapOptions::vertexOrder): each solver factors in the order
// given restricted to its unknowns (where the vertices it drops sit does not change a bit),
// another order gives other rounding of the same result, and an order of the wrong size or
// with a repeated vertex is refused with an error that says so; on regions of a scan the chart
// order fills the factor less than the geometric nested dissection (why it is minimum degree).
#include <gtest/gtest.h>

#include <string>

#include <algorithm>
#include <numeric>

#include "core/error.h"
#include "io/mesh_io.h"
#include "mesh_checks.h"
#include "param/arap.h"
#include "param/lscm.h"
#include "param/nested_dissection.h"
#include "param/vertex_order.h"
#include "param/tutte.h"
#include "surface/primitives.h"
#include "surface/region.h"
#include "test_support.h"

#include <Eigen/SparseCholesky>

using namespace jz;

namespace {

// A cap of a level-5 icosphere (about 2,500 vertices: CHOLMOD's size for LSCM) with a small
// hole punched in it away from the seed, so Tutte's embedding closes an inner loop by a fan.
struct Holed {
  surface::Mesh sphere = surface::makeIcosphere(5);
  std::vector<surface::FaceId> faces;
  Holed() {
    const surface::Region cap =
        surface::growCircularRegion(sphere, test::nearestFace(sphere, Vec3(0, 0, 1)), Vec3(0, 0, 1), 1.0);
    const Vec3 hole = glm::normalize(Vec3(0.3, 0.1, 1.0));
    for (surface::FaceId f : cap.faces) {
      const auto p = sphere.facePositions(f);
      if (glm::length((p[0] + p[1] + p[2]) / 3.0 - hole) > 0.05) faces.push_back(f);
    }
  }
};

double maxDistance(const param::Chart& a, const param::Chart& b) {
  double d = 0;
  for (std::size_t i = 0; i < a.uv.size(); ++i) d = std::max(d, double(glm::length(a.uv[i] - b.uv[i])));
  return d;
}

double extent(const param::Chart& c) {
  double e = 0;
  for (const Vec2& p : c.uv) e = std::max(e, double(glm::length(p)));
  return e;
}

// The charts of one solver: a in the region's order, moved with the vertices the solver drops
// elsewhere in it (the same bits), reversed (other bits, the same chart to tol) and own (the
// solver's own order, the same chart to tol).
void expectOrderedAlike(const param::Chart& a, const param::Chart& moved, const param::Chart& reversed,
                        const param::Chart& own, double tol, const std::string& what) {
  EXPECT_EQ(moved.uv, a.uv) << what << ": the dropped vertices' place in the order matters";
  EXPECT_NE(reversed.uv, a.uv) << what << ": the order given is not used";
  EXPECT_LT(maxDistance(reversed, a), tol * extent(a)) << what;
  EXPECT_LT(maxDistance(own, a), tol * extent(a)) << what;
}

}  // namespace

TEST(VertexOrder, ChartOrderIsAPermutationThatRestrictsToTheUnknowns) {
  const Holed h;
  const param::Chart chart = param::Chart::fromFaces(h.sphere, h.faces);
  const std::vector<int> order = param::chartVertexOrder(chart);
  ASSERT_EQ(order.size(), chart.vertices.size());
  EXPECT_NO_THROW(param::checkVertexOrder(order, chart.vertices.size(), "test"));
  // Every other vertex an unknown, numbered in reverse: the restriction keeps the order's
  // sequence and renumbers.
  std::vector<int> unknownOf(order.size(), -1);
  int next = int((order.size() + 1) / 2);
  for (std::size_t v = 0; v < order.size(); v += 2) unknownOf[v] = --next;
  const std::vector<int> restricted = param::restrictOrder(order, unknownOf);
  std::vector<int> expected;
  for (int v : order)
    if (v % 2 == 0) expected.push_back(unknownOf[std::size_t(v)]);
  EXPECT_EQ(restricted, expected);
}

// order with the vertices of `moved` taken out and put in front (or at the back): the same
// order for the others.
static std::vector<int> movedTo(const std::vector<int>& order, const std::vector<int>& moved, bool front) {
  std::vector<char> is(order.size(), 0);
  for (int v : moved) is[std::size_t(v)] = 1;
  std::vector<int> out, rest;
  for (int v : order) (is[std::size_t(v)] ? out : rest).push_back(v);
  if (front) out.insert(out.end(), rest.begin(), rest.end());
  else out.insert(out.begin(), rest.begin(), rest.end());
  return out;
}

// Each solver factors in the order given, restricted to its unknowns: the vertices it drops
// (LSCM's pins, Tutte's outer border, ARAP's fixed vertex 0) may sit anywhere in it (the same
// bits), another order of its unknowns gives other rounding of the same result, and so does
// no order (the solver's own).
// The non-zeros of the Cholesky factor of the chart's vertex graph (its Laplacian's pattern)
// in the elimination order given.
long factorNonZeros(const param::Chart& chart, const std::vector<int>& order) {
  const int n = int(chart.vertices.size());
  std::vector<int> rank(static_cast<std::size_t>(n));
  for (int k = 0; k < n; ++k) rank[std::size_t(order[std::size_t(k)])] = k;
  std::vector<Eigen::Triplet<double>> entries;
  for (int v = 0; v < n; ++v) entries.emplace_back(v, v, 10.0);
  for (const auto& t : chart.triangles)
    for (int k = 0; k < 3; ++k) {
      const int a = rank[std::size_t(t[k])], b = rank[std::size_t(t[(k + 1) % 3])];
      entries.emplace_back(std::max(a, b), std::min(a, b), -1.0);
    }
  Eigen::SparseMatrix<double> lower(n, n);
  lower.setFromTriplets(entries.begin(), entries.end());
  Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>, Eigen::Lower, Eigen::NaturalOrdering<int>> f;
  f.analyzePattern(lower);
  f.factorize(lower);
  return long(f.matrixL().nestedExpression().nonZeros());
}

TEST(VertexOrder, OnRegionsOfAScanTheChartOrderFillsLessThanNestedDissection) {
  // Why the chart order is minimum degree at the sizes a chart policy tries: on regions of a
  // scanned mesh its factor has fewer non-zeros than the geometric nested dissection's.
  const surface::Mesh bunny = io::readMesh(test::dataPath("npm_bunny.obj"));
  const double diag = bunny.bounds().diagonal();
  int regions = 0;
  for (surface::FaceId seed : {100, 1500, 3000}) {
    const auto p = bunny.facePositions(seed);
    const surface::Region region = surface::growCircularRegion(bunny, seed, (p[0] + p[1] + p[2]) / 3.0, 0.3 * diag);
    const param::Chart chart = param::Chart::fromFaces(bunny, region.faces);
    if (chart.vertices.size() < 500) continue;
    ++regions;
    ASSERT_LT(chart.vertices.size(), std::size_t(param::kMinimumDegreeBelow));
    std::vector<int> offsets{0}, neighbours;
    std::vector<std::vector<int>> adjacent(chart.vertices.size());
    for (const auto& t : chart.triangles)
      for (int k = 0; k < 3; ++k) adjacent[std::size_t(t[k])].push_back(t[(k + 1) % 3]), adjacent[std::size_t(t[(k + 1) % 3])].push_back(t[k]);
    for (const auto& a : adjacent) {
      neighbours.insert(neighbours.end(), a.begin(), a.end());
      offsets.push_back(int(neighbours.size()));
    }
    const long chosen = factorNonZeros(chart, param::chartVertexOrder(chart));
    const long dissected = factorNonZeros(chart, param::nestedDissectionOrder(chart.positions, offsets, neighbours));
    EXPECT_LT(chosen, dissected) << "seed " << seed << ", " << chart.vertices.size() << " vertices";
  }
  EXPECT_GE(regions, 2);
}

TEST(VertexOrder, LscmFactorsInTheOrderGivenRestrictedToItsFreeVertices) {
  const Holed h;
  const param::Chart base = param::Chart::fromFaces(h.sphere, h.faces);
  const std::vector<int> order = param::chartVertexOrder(base);
  const auto loops = param::borderLoops(base);
  const std::vector<int>& outer = loops[0].size() > loops[1].size() ? loops[0] : loops[1];
  const std::vector<int> pins{outer[0], outer[outer.size() / 2]};
  const std::vector<int> pinsFirst = movedTo(order, pins, true);
  const std::vector<int> reversed(order.rbegin(), order.rend());
  std::vector<param::LscmSolver> solvers{param::LscmSolver::SimplicialLdlt};
  if (param::cholmodAvailable()) solvers.push_back(param::LscmSolver::Cholmod);
  for (param::LscmSolver solver : solvers) {
    param::LscmOptions o;
    o.solver = solver;
    o.pinned = pins;
    auto with = [&](const std::vector<int>* given) {
      o.vertexOrder = given;
      return param::computeLscm(h.sphere, h.faces, o);
    };
    const param::Chart a = with(&order);
    expectOrderedAlike(a, with(&pinsFirst), with(&reversed), with(nullptr), 1e-9, "LSCM solver " + std::to_string(int(solver)));
  }
}

TEST(VertexOrder, TutteFactorsInTheOrderGivenRestrictedToTheInterior) {
  const Holed h;
  const param::Chart base = param::Chart::fromFaces(h.sphere, h.faces);
  const auto loops = param::borderLoops(base);
  ASSERT_EQ(loops.size(), 2u) << "the cap has its hole";
  const std::vector<int>& outer = loops[0].size() > loops[1].size() ? loops[0] : loops[1];
  const std::vector<int> order = param::chartVertexOrder(base);
  const std::vector<int> borderLast = movedTo(order, outer, false);
  const std::vector<int> reversed(order.rbegin(), order.rend());
  auto with = [&](const std::vector<int>* given) {
    param::TutteOptions o;
    o.vertexOrder = given;
    return param::computeTutte(h.sphere, h.faces, o);
  };
  const param::Chart a = with(&order), c = with(&reversed);
  expectOrderedAlike(a, with(&borderLast), c, with(nullptr), 1e-9, "Tutte");
  EXPECT_EQ(c.flippedCount(), 0u);
}

TEST(VertexOrder, ArapFactorsInTheOrderGivenRestrictedToItsFreeVertices) {
  const Holed h;
  const std::vector<int> order = param::chartVertexOrder(param::Chart::fromFaces(h.sphere, h.faces));
  const std::vector<int> fixedFirst = movedTo(order, {0}, true);
  const std::vector<int> reversed(order.rbegin(), order.rend());
  const param::Chart start = param::computeTutte(h.sphere, h.faces);
  auto with = [&](const std::vector<int>* given) {
    param::ArapOptions o;
    o.iterations = 3;  // a few rounds: rounding differences stay far below the tolerance
    o.vertexOrder = given;
    param::Chart c = start;
    EXPECT_EQ(param::refineArap(h.sphere, c, o).rounds, 3);
    return c;
  };
  const param::Chart a = with(&order), c = with(&reversed);
  expectOrderedAlike(a, with(&fixedFirst), c, with(nullptr), 1e-8, "ARAP");
  EXPECT_EQ(c.flippedCount(), 0u);
}

TEST(VertexOrder, AWrongOrderIsRefusedNamingTheSolverAndTheSizes) {
  const surface::Mesh sphere = surface::makeIcosphere(3);
  const surface::Region cap =
      surface::growCircularRegion(sphere, test::nearestFace(sphere, Vec3(0, 0, 1)), Vec3(0, 0, 1), 1.0);
  const std::size_t n = param::Chart::fromFaces(sphere, cap.faces).vertices.size();
  std::vector<int> shorter(n - 1);
  std::iota(shorter.begin(), shorter.end(), 0);
  std::vector<int> repeated(n);
  std::iota(repeated.begin(), repeated.end(), 0);
  repeated[5] = 3;
  auto message = [](auto&& f) {
    try {
      f();
    } catch (const Error& e) {
      EXPECT_EQ(e.code(), ErrorCode::InvalidArgument);
      return std::string(e.what());
    }
    return std::string("no error");
  };
  param::LscmOptions lo;
  lo.vertexOrder = &shorter;
  const std::string sizes = std::to_string(n - 1) + " entries for a chart of " + std::to_string(n) + " vertices";
  const std::string lscm = message([&] { param::computeLscm(sphere, cap.faces, lo); });
  EXPECT_NE(lscm.find("LSCM"), std::string::npos) << lscm;
  EXPECT_NE(lscm.find(sizes), std::string::npos) << lscm;
  param::TutteOptions to;
  to.vertexOrder = &shorter;
  const std::string tutte = message([&] { param::computeTutte(sphere, cap.faces, to); });
  EXPECT_NE(tutte.find("Tutte"), std::string::npos) << tutte;
  EXPECT_NE(tutte.find(sizes), std::string::npos) << tutte;
  param::Chart chart = param::computeTutte(sphere, cap.faces);
  param::ArapOptions ao;
  ao.vertexOrder = &shorter;
  const std::string arap = message([&] { param::refineArap(sphere, chart, ao); });
  EXPECT_NE(arap.find("ARAP"), std::string::npos) << arap;
  EXPECT_NE(arap.find(sizes), std::string::npos) << arap;
  to.vertexOrder = &repeated;
  const std::string twice = message([&] { param::computeTutte(sphere, cap.faces, to); });
  EXPECT_NE(twice.find("not a permutation"), std::string::npos) << twice;
  EXPECT_NE(twice.find("vertex 3 twice"), std::string::npos) << twice;
}

// LSCM (param/lscm.h): a flat patch comes back as a similarity of itself; the energy obeys
// E = E_Dirichlet - Area (checked with an independent cotangent formula); curved disks
// flatten without flipped triangles; normalization gives model units and screen-up = +y.
#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <complex>
#include <algorithm>
#include <random>
#include <filesystem>

#include <dlfcn.h>

#include "io/mesh_io.h"
#include "mesh_checks.h"
#include "param/chart_frame.h"
#include "param/lscm.h"
#include "param/nested_dissection.h"
#include "surface/primitives.h"
#include "surface/region.h"
#include "test_support.h"

using namespace jz;

namespace {

std::vector<surface::FaceId> allFaces(const surface::Mesh& m) {
  std::vector<surface::FaceId> f(m.faceCount());
  for (std::size_t i = 0; i < f.size(); ++i) f[i] = surface::FaceId(i);
  return f;
}

// Best similarity w ~ a z + b (complex least squares) and its RMS residual.
double similarityResidual(const std::vector<Vec2>& from, const std::vector<Vec2>& to) {
  using C = std::complex<double>;
  const std::size_t n = from.size();
  C mz = 0, mw = 0;
  for (std::size_t i = 0; i < n; ++i) {
    mz += C(from[i].x, from[i].y);
    mw += C(to[i].x, to[i].y);
  }
  mz /= double(n);
  mw /= double(n);
  C num = 0;
  double den = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const C z = C(from[i].x, from[i].y) - mz, w = C(to[i].x, to[i].y) - mw;
    num += std::conj(z) * w;
    den += std::norm(z);
  }
  const C a = num / den;
  double r = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const C z = C(from[i].x, from[i].y) - mz, w = C(to[i].x, to[i].y) - mw;
    r += std::norm(a * z - w);
  }
  return std::sqrt(r / double(n));
}

// Independent Dirichlet energy: 1/4 sum_T sum_k cot(theta_k) |U_i - U_j|^2.
double dirichletCotan(const surface::Mesh& mesh, const param::Chart& chart) {
  double e = 0;
  for (std::size_t t = 0; t < chart.triangles.size(); ++t) {
    const auto p = mesh.facePositions(chart.faces[t]);
    for (int k = 0; k < 3; ++k) {
      const Vec3 a = p[(k + 1) % 3] - p[k], b = p[(k + 2) % 3] - p[k];
      const double cot = glm::dot(a, b) / glm::length(glm::cross(a, b));
      const Vec2 d = chart.uv[chart.triangles[t][(k + 1) % 3]] - chart.uv[chart.triangles[t][(k + 2) % 3]];
      e += 0.25 * cot * glm::dot(d, d);
    }
  }
  return e;
}

double imageArea(const param::Chart& chart) {
  double a = 0;
  for (std::size_t t = 0; t < chart.triangles.size(); ++t) a += chart.signedArea(t);
  return a;
}

// A fan of n triangles about vertex 0 turning `total` radians, its ring's points at the given
// radii; closed: the last triangle goes back to the first ring point.
param::Chart fanChart(int n, double total, bool closed, const std::function<double()>& radius) {
  param::Chart fan;
  fan.uv.push_back(Vec2(0));
  const int ring = closed ? n : n + 1;
  for (int i = 0; i < ring; ++i) fan.uv.push_back(Vec2(std::cos(i * total / n), std::sin(i * total / n)) * radius());
  for (int i = 0; i < n; ++i) fan.triangles.push_back({0, 1 + i, 1 + (i + 1) % ring});
  fan.vertices.resize(fan.uv.size());
  return fan;
}

// An m x m grid of two triangles per cell, each point moved by up to shake cells in x and y
// (uniform(lo, hi) draws): flipped triangles, folds and wrapped vertices.
template <typename Uniform>
param::Chart shakenGrid(int m, double shake, Uniform& uniform) {
  param::Chart g;
  for (int y = 0; y < m; ++y)
    for (int x = 0; x < m; ++x) g.uv.push_back(Vec2(x + uniform(-shake, shake), y + uniform(-shake, shake)));
  for (int y = 0; y + 1 < m; ++y)
    for (int x = 0; x + 1 < m; ++x) {
      const int v = y * m + x;
      g.triangles.push_back({v, v + 1, v + m + 1});
      g.triangles.push_back({v, v + m + 1, v + m});
    }
  g.vertices.resize(g.uv.size());
  return g;
}

surface::Region sphereCap(const surface::Mesh& sphere, double radius) {
  // Seed: the face nearest the north pole.
  return surface::growCircularRegion(sphere, test::nearestFace(sphere, Vec3(0, 0, 1)), Vec3(0, 0, 1), radius);
}

}  // namespace

TEST(Lscm, FlatPatchIsASimilarityOfItself) {
  for (double jitter : {0.0, 0.3}) {
    const surface::Mesh grid = surface::makeGrid(12, 2.0, jitter);
    const param::Chart chart = param::computeLscm(grid, allFaces(grid));
    std::vector<Vec2> flat;
    for (surface::VertexId v : chart.vertices) flat.emplace_back(grid.position(v).x, grid.position(v).y);
    EXPECT_LT(similarityResidual(flat, chart.uv), 1e-9) << "jitter " << jitter;
    EXPECT_EQ(chart.flippedCount(), 0u);
    EXPECT_LT(param::lscmEnergy(grid, chart), 1e-12);  // round-off only (area 4)
  }
}

TEST(Lscm, CurvedSurfaceIsNotASimilarity) {
  // The check above must be able to fail: a sphere cap cannot flatten isometrically.
  const surface::Mesh sphere = surface::makeIcosphere(4);
  const surface::Region cap = sphereCap(sphere, 1.0);
  const param::Chart chart = param::computeLscm(sphere, cap.faces);
  EXPECT_GT(param::lscmEnergy(sphere, chart), 1e-6);
}

TEST(Lscm, EnergyIdentityHoldsForSolutionAndArbitraryMaps) {
  const surface::Mesh sphere = surface::makeIcosphere(4);
  const surface::Region cap = sphereCap(sphere, 1.2);
  param::Chart chart = param::computeLscm(sphere, cap.faces);
  auto check = [&](const param::Chart& c) {
    const double e = param::lscmEnergy(sphere, c);
    const double ed = dirichletCotan(sphere, c);
    const double area = imageArea(c);
    EXPECT_NEAR(e, ed - area, 1e-11 * ed);
  };
  check(chart);
  // A deliberately non-conformal map: the identity identity must still hold.
  std::uint32_t s = 7;
  for (Vec2& p : chart.uv) {
    s = s * 1664525u + 1013904223u;
    p += Vec2(double(s % 1000) * 1e-4, double((s / 1000) % 1000) * 1e-4);
  }
  check(chart);
}

// The same system through each solver (param::LscmSolver): the identity above, the same
// map to round-off, and the same bits twice (the engine's replay compares runs bit for bit).
TEST(Lscm, EverySolverGivesTheSameMapAndTheIdentityHolds) {
  if (!param::cholmodAvailable()) GTEST_SKIP() << "built without CHOLMOD (libsuitesparse-dev)";
  const surface::Mesh sphere = surface::makeIcosphere(5);
  for (double radius : {0.6, 1.2}) {
    const surface::Region cap = sphereCap(sphere, radius);
    param::LscmOptions ldlt, cholmod;
    ldlt.solver = param::LscmSolver::SimplicialLdlt;
    cholmod.solver = param::LscmSolver::Cholmod;
    const param::Chart a = param::computeLscm(sphere, cap.faces, ldlt);
    const param::Chart b = param::computeLscm(sphere, cap.faces, cholmod);
    const param::Chart b2 = param::computeLscm(sphere, cap.faces, cholmod);
    double size = 0, diff = 0;
    for (std::size_t i = 0; i < a.uv.size(); ++i) {
      size = std::max(size, glm::length(a.uv[i]));
      diff = std::max(diff, glm::length(a.uv[i] - b.uv[i]));
      EXPECT_EQ(b.uv[i], b2.uv[i]) << "vertex " << i << ": CHOLMOD twice, different bits";
    }
    EXPECT_LT(diff, 1e-9 * size) << "cap " << radius;
    EXPECT_EQ(b.flippedCount(), 0u);
    const double e = param::lscmEnergy(sphere, b), ed = dirichletCotan(sphere, b), area = imageArea(b);
    EXPECT_NEAR(e, ed - area, 1e-11 * ed) << "cap " << radius;
    // The minimum: LDLT's and CHOLMOD's energies agree, and moving off it costs.
    EXPECT_NEAR(e, param::lscmEnergy(sphere, a), 1e-9 * e);
    param::Chart off = b;
    off.uv[std::size_t(off.localIndex(sphere.faceVertices(cap.faces[0])[0]))] += Vec2(1e-3 * size, 0);  // interior: free
    EXPECT_GT(param::lscmEnergy(sphere, off), e);
  }
}

namespace {

std::size_t threadsOfThisProcess() {
  std::size_t n = 0;
  for ([[maybe_unused]] const auto& e : std::filesystem::directory_iterator("/proc/self/task")) ++n;
  return n;
}

}  // namespace

// CHOLMOD's supernodal factorization runs its OpenMP loops with a team of 4 whatever
// OMP_NUM_THREADS says; LSCM keeps OpenMP serial while it factors (param/lscm.cpp), so no
// team starts (libgomp keeps a started team's threads: the process would have more) and
// OpenMP's setting is what it was afterwards. Run alone (ctest runs each test in its own
// process): a team started by an earlier test would already be there.
TEST(Lscm, CholmodStartsNoOpenMpTeamAndLeavesOpenMpAsItWas) {
  if (!param::cholmodAvailable()) GTEST_SKIP() << "built without CHOLMOD (libsuitesparse-dev)";
  auto* get = reinterpret_cast<int (*)()>(dlsym(RTLD_DEFAULT, "omp_get_max_active_levels"));
  if (!get) GTEST_SKIP() << "CHOLMOD is built without OpenMP: no team to start";
  const surface::Mesh sphere = surface::makeIcosphere(6);  // 80k faces: supernodes past CHOLMOD's 1024-entry threshold
  const surface::Region cap = sphereCap(sphere, 1.2);
  param::LscmOptions cholmod;
  cholmod.solver = param::LscmSolver::Cholmod;
  const int levels = get();
  const std::size_t before = threadsOfThisProcess();
  const param::Chart chart = param::computeLscm(sphere, cap.faces, cholmod);
  EXPECT_EQ(chart.flippedCount(), 0u);
  EXPECT_EQ(threadsOfThisProcess(), before);
  EXPECT_EQ(get(), levels);
}

TEST(NestedDissection, OrdersEveryVertexOnceAndNumbersTheSeparatorLast) {
  // An n x n grid graph: the order is a permutation, and the n vertices numbered last (the
  // top separator, a grid line across the widest axis) cut the rest in two.
  const int n = 40;
  std::vector<Vec3> points;
  std::vector<int> offsets{0}, neighbours;
  for (int y = 0; y < n; ++y)
    for (int x = 0; x < n; ++x) {
      points.emplace_back(x, y + 0.01 * x, 0);
      for (auto [dx, dy] : {std::pair{1, 0}, {-1, 0}, {0, 1}, {0, -1}})
        if (x + dx >= 0 && x + dx < n && y + dy >= 0 && y + dy < n) neighbours.push_back((y + dy) * n + x + dx);
      offsets.push_back(int(neighbours.size()));
    }
  const std::vector<int> order = param::nestedDissectionOrder(points, offsets, neighbours);
  ASSERT_EQ(order.size(), points.size());
  std::vector<int> seen(points.size(), 0);
  for (int v : order) ++seen[std::size_t(v)];
  EXPECT_TRUE(std::all_of(seen.begin(), seen.end(), [](int c) { return c == 1; }));
  std::vector<char> removed(points.size(), 0);
  for (std::size_t i = order.size() - n; i < order.size(); ++i) removed[std::size_t(order[i])] = 1;
  std::vector<int> comp(points.size(), -1);
  int comps = 0;
  for (std::size_t s = 0; s < points.size(); ++s) {
    if (removed[s] || comp[s] >= 0) continue;
    std::vector<int> stack{int(s)};
    comp[s] = comps;
    while (!stack.empty()) {
      const int v = stack.back();
      stack.pop_back();
      for (int k = offsets[std::size_t(v)]; k < offsets[std::size_t(v) + 1]; ++k) {
        const int w = neighbours[std::size_t(k)];
        if (!removed[std::size_t(w)] && comp[std::size_t(w)] < 0) comp[std::size_t(w)] = comps, stack.push_back(w);
      }
    }
    ++comps;
  }
  EXPECT_EQ(comps, 2) << "the last n vertices split the grid in two";
}

TEST(Lscm, CurvedDisksHaveNoFlippedTriangles) {
  const surface::Mesh sphere = surface::makeIcosphere(4);
  for (double r : {0.5, 1.0, 1.3}) {
    const surface::Region cap = sphereCap(sphere, r);
    ASSERT_TRUE(surface::regionTopology(sphere, cap).isDisk());
    const param::Chart chart = param::computeLscm(sphere, cap.faces);
    EXPECT_EQ(chart.flippedCount(), 0u) << "cap radius " << r;
  }
  // A real scanned mesh: regions on the bunny.
  const surface::Mesh bunny = io::readMesh(test::dataPath("npm_bunny.obj"));
  const double diag = bunny.bounds().diagonal();
  std::size_t disks = 0;
  for (surface::FaceId seed : {100, 1500, 3000}) {
    const auto p = bunny.facePositions(seed);
    surface::Region region = surface::growCircularRegion(bunny, seed, (p[0] + p[1] + p[2]) / 3.0, 0.12 * diag);
    if (!surface::regionTopology(bunny, region).isDisk()) continue;
    ++disks;
    const param::Chart chart = param::computeLscm(bunny, region.faces);
    EXPECT_EQ(chart.flippedCount(), 0u) << "seed " << seed;
  }
  EXPECT_GE(disks, 2u) << "the regions checked must be disks, or the loop checks nothing";
}

TEST(ChartFrame, AnchorAtOriginModelUnitsAndScreenUp) {
  // A tilted plane: the chart must give +y = the projected up direction, unit scale.
  surface::Mesh grid = surface::makeGrid(10, 2.0, 0.2);
  std::vector<Vec3> pos = grid.positions();
  const Mat3 rot = Mat3(glm::rotate(Mat4(1.0), 0.7, Vec3(1, 0.3, 0.2)));
  for (Vec3& p : pos) p = rot * p;
  const surface::Mesh tilted = surface::Mesh::fromTriangles(pos, grid.triangles());
  param::Chart chart = param::computeLscm(tilted, allFaces(tilted));
  const surface::FaceId anchorFace = 57;
  const std::size_t chartFace = std::find(chart.faces.begin(), chart.faces.end(), anchorFace) - chart.faces.begin();
  const Vec3 up(0, 1, 0);
  param::ChartFrameOptions opt;
  opt.up = up;
  const param::ChartFrame frame =
      param::normalizeChart(tilted, chart, param::ChartAnchor{chartFace, Vec3(0.2, 0.3, 0.5)}, opt);
  EXPECT_GT(frame.scale, 0);
  EXPECT_NEAR(glm::length(chart.pointAt(chartFace, Vec3(0.2, 0.3, 0.5))), 0.0, 1e-12);
  // Every 3D vector in the plane maps to the chart isometrically; "up" projected goes to +y.
  const Vec3 n = rot * Vec3(0, 0, 1);
  const Vec3 upT = glm::normalize(up - glm::dot(up, n) * n);
  const Vec3 rightT = glm::cross(upT, n);  // screen right when looking along -n
  for (std::size_t i = 0; i < chart.vertices.size(); ++i) {
    const auto fp = tilted.facePositions(anchorFace);
    const Vec3 anchor3 = 0.2 * fp[0] + 0.3 * fp[1] + 0.5 * fp[2];
    const Vec3 d = tilted.position(chart.vertices[i]) - anchor3;
    EXPECT_NEAR(chart.uv[i].y, glm::dot(d, upT), 1e-9);
    EXPECT_NEAR(chart.uv[i].x, glm::dot(d, rightT), 1e-9);
  }
}

TEST(ChartChecks, BranchPointsAndBorderCrossingsAreFound) {
  // A fan of 8 triangles of 90 degrees each around one vertex: every triangle is positive,
  // yet the chart covers the disk twice (the fuzzing of placements found LSCM doing this).
  param::Chart fan;
  fan.uv.push_back(Vec2(0));
  for (int i = 0; i < 8; ++i) fan.uv.push_back(Vec2(std::cos(i * kPi / 2), std::sin(i * kPi / 2)) * (1.0 + 0.1 * i));
  for (int i = 0; i < 8; ++i) fan.triangles.push_back({0, 1 + i, 1 + (i + 1) % 8});
  fan.vertices.resize(fan.uv.size());
  EXPECT_EQ(fan.flippedCount(), 0u);
  EXPECT_EQ(fan.branchVertices(), 1u);
  EXPECT_GT(fan.borderCrossings(), 0u);
  // A proper fan of 8 triangles of 45 degrees: no branch point, no crossing.
  param::Chart ok = fan;
  for (int i = 0; i < 8; ++i) ok.uv[1 + i] = Vec2(std::cos(i * kPi / 4), std::sin(i * kPi / 4));
  EXPECT_EQ(ok.flippedCount(), 0u);
  EXPECT_EQ(ok.branchVertices(), 0u);
  EXPECT_EQ(ok.borderCrossings(), 0u);
}

// branchVertices counts turns without an atan2 per corner; here it must agree with the plain
// angle sum (atan2 per corner, > 2 pi + 1e-6) on charts that fold, flip and wrap: fans that
// turn up to three times with corners of up to ~180 degrees, and randomly shaken grids.
TEST(ChartChecks, BranchVerticesAgreeWithTheAngleSum) {
  auto angleSumBranches = [](const param::Chart& c, bool& ambiguous) {
    std::vector<double> sum(c.uv.size(), 0.0);
    for (const auto& t : c.triangles)
      for (int k = 0; k < 3; ++k) {
        const Vec2 a = c.uv[t[(k + 1) % 3]] - c.uv[t[k]], b = c.uv[t[(k + 2) % 3]] - c.uv[t[k]];
        sum[t[k]] += std::atan2(std::abs(a.x * b.y - a.y * b.x), glm::dot(a, b));
      }
    std::size_t n = 0;
    for (double s : sum) {
      ambiguous = ambiguous || std::abs(s - (2 * kPi + 1e-6)) < 1e-9;
      n += s > 2 * kPi + 1e-6;
    }
    return n;
  };
  std::mt19937 gen(20261215);
  auto uniform = [&](double lo, double hi) { return std::uniform_real_distribution<double>(lo, hi)(gen); };
  int checked = 0, withBranches = 0, multiTurn = 0;
  // Fans: n corners of equal angle (obtuse ones included) around vertex 0.
  for (int n = 3; n <= 40; ++n)
    for (double total : {1.5 * kPi, 2 * kPi, 2.5 * kPi, 4 * kPi, 5.9 * kPi}) {
      if (total / n >= kPi) continue;
      param::Chart fan = fanChart(n, total, std::fmod(total, 2 * kPi) == 0, [&] { return uniform(0.5, 2.0); });
      bool ambiguous = false;
      const std::size_t expected = angleSumBranches(fan, ambiguous);
      if (ambiguous) continue;
      SCOPED_TRACE("fan of " + std::to_string(n) + " corners turning " + std::to_string(total / kPi) + " pi");
      EXPECT_EQ(fan.branchVertices(), expected);
      EXPECT_EQ(expected, total > 2 * kPi ? 1u : 0u);
      ++checked;
      multiTurn += total > 4 * kPi;
    }
  // Grids shaken by up to 0.3 to 3 cells: flipped triangles, folds and wrapped vertices.
  for (int trial = 0; trial < 300; ++trial) {
    const double shake = uniform(0.3, 3.0);
    const param::Chart g = shakenGrid(6, shake, uniform);
    bool ambiguous = false;
    const std::size_t expected = angleSumBranches(g, ambiguous);
    if (ambiguous) continue;
    EXPECT_EQ(g.branchVertices(), expected) << "trial " << trial << ", shake " << shake;
    ++checked;
    withBranches += expected > 0;
  }
  // Flat corners of exactly pi, twice, then a little more: the running direction reaches a
  // full turn exactly at a half-plane's edge (a counter stepping by whole corners misses it).
  {
    param::Chart flat;
    flat.uv = {Vec2(0), Vec2(1, 0), Vec2(-2, 0), Vec2(3, 0), Vec2(std::cos(0.5), std::sin(0.5))};
    flat.triangles = {{0, 1, 2}, {0, 2, 3}, {0, 3, 4}};
    flat.vertices.resize(flat.uv.size());
    bool ambiguous = false;
    ASSERT_EQ(angleSumBranches(flat, ambiguous), 1u);
    EXPECT_EQ(flat.branchVertices(), 1u);
  }
  // Fans of many corners near a quarter turn each (each grows the running direction by about
  // sqrt(2)), turning 30 to 80 times: the direction is rescaled along the way and the count
  // stays the angle sum's; and as many corners closing exactly one turn count nothing.
  for (int n : {300, 600, 1200}) {
    const double corner = 0.24 * kPi;
    for (const double total : {n * corner, 2 * kPi}) {
      const bool closed = total == 2 * kPi;
      param::Chart fan = fanChart(n, total, closed, [&] { return uniform(0.5, 2.0); });
      bool ambiguous = false;
      const std::size_t expected = angleSumBranches(fan, ambiguous);
      ASSERT_FALSE(ambiguous);
      EXPECT_EQ(expected, closed ? 0u : 1u);
      EXPECT_EQ(fan.branchVertices(), expected) << n << " corners, " << total / (2 * kPi) << " turns";
    }
  }
  // The cases that matter were there: charts with branch points, fans of more than two turns.
  EXPECT_GT(checked, 400);
  EXPECT_GT(withBranches, 50);
  EXPECT_GT(multiTurn, 10);
}

// branchVertices over some vertices' corners (ARAP's line search asks for the border's only)
// gives each vertex the verdict the count over all gives it: over all vertices the same
// count, and over a split into two sets the two counts add up to it.
TEST(ChartChecks, BranchVerticesAmongSomeVerticesAgree) {
  std::mt19937 gen(20261224);
  auto uniform = [&](double lo, double hi) { return std::uniform_real_distribution<double>(lo, hi)(gen); };
  int withBranches = 0;
  for (int trial = 0; trial < 200; ++trial) {
    const param::Chart g = shakenGrid(7, uniform(0.3, 3.0), uniform);
    const std::size_t all = g.branchVertices();
    std::vector<char> every(g.uv.size(), 1), some(g.uv.size(), 0), rest(g.uv.size(), 0);
    for (std::size_t v = 0; v < some.size(); ++v) (gen() % 2 ? some : rest)[v] = 1;
    EXPECT_EQ(g.branchVertices(g.cornersOf(every)), all) << "trial " << trial;
    EXPECT_EQ(g.branchVertices(g.cornersOf(some)) + g.branchVertices(g.cornersOf(rest)), all) << "trial " << trial;
    const param::Chart::VertexCorners none = g.cornersOf(std::vector<char>(g.uv.size(), 0));
    EXPECT_EQ(g.branchVertices(none), 0u);
    withBranches += all > 0;
  }
  EXPECT_GT(withBranches, 30);
}

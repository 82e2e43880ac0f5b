#include "param/arap.h"

#include <Eigen/Sparse>
#include <Eigen/SparseCholesky>
#include <cmath>
#include <limits>
#include <optional>

#include "core/error.h"
#include "param/distortion.h"
#include "param/ordered_ldlt.h"
#include "param/vertex_order.h"

namespace jz::param {
namespace {

// Hat-function gradients of a triangle in its own plane (see lscm.cpp): g_j =
// perp(q_{j+2} - q_{j+1}) / (2A), so grad u = sum_j u_j g_j.
struct Gradients {
  double area = 0;
  std::array<Vec2, 3> g{};
};

std::vector<Gradients> allGradients(const surface::Mesh& mesh, const Chart& chart) {
  std::vector<Gradients> out(chart.triangles.size());
  for (std::size_t i = 0; i < out.size(); ++i) {
    const auto q = triangleInPlane(chart.facePositions(mesh, i));
    const double twice = cross2(q[1] - q[0], q[2] - q[0]);
    if (!(twice > 0)) continue;  // degenerate: area 0, ignored
    out[i].area = 0.5 * twice;
    for (int j = 0; j < 3; ++j) {
      const Vec2 e = q[(j + 2) % 3] - q[(j + 1) % 3];
      out[i].g[j] = Vec2(-e.y, e.x) / twice;
    }
  }
  return out;
}

// A step is taken only if it makes none of these worse.
struct Quality {
  std::size_t flipped = 0, crossings = 0, branches = 0;
};

// The Jacobian of face i's map into the chart, as its rows grad u and grad v.
Jacobian2 jacobian(const Gradients& g, const Chart& chart, std::size_t i) {
  const auto& t = chart.triangles[i];
  Vec2 gu(0), gv(0);
  for (int j = 0; j < 3; ++j) gu += chart.uv[t[j]].x * g.g[j], gv += chart.uv[t[j]].y * g.g[j];
  return {gu.x, gu.y, gv.x, gv.y};
}

// The line search's checks. The branch-vertex test needs only the vertices on the chart's
// border when the step is known to keep every triangle positively oriented: at an interior
// vertex the corners' angles add up to 2 pi times the number of times its closed fan winds
// around it, so a multiple of 2 pi, and along a path of charts on which no triangle
// degenerates each angle, hence the sum, varies continuously; a continuous multiple of 2 pi
// is constant. The injective step bounds the path old -> old + t delta so that no triangle
// positive at old reaches zero area before t (injectiveStep); with no flipped triangle at old
// every triangle is positive along the whole path, and the interior vertices keep the
// verdicts they had when all vertices were last counted. Their computed sums stay within
// rounding of the same multiple, far inside branchVertices' margin, so the count is the one
// a full branchVertices would give.
struct Checks {
  const std::vector<std::pair<int, int>>& border;
  Chart::VertexCorners borderCorners;  // the corners at border vertices
  std::size_t interiorBranches = 0;    // branch points away from the border, last counted

  Checks(const Chart& c, const std::vector<std::pair<int, int>>& b) : border(b) {
    std::vector<char> onBorder(c.uv.size(), 0);
    for (const auto& [u, v] : border) onBorder[std::size_t(u)] = onBorder[std::size_t(v)] = 1;
    borderCorners = c.cornersOf(onBorder);
  }

  Quality all(const Chart& c) {
    Quality q{c.flippedCount(), c.borderCrossings(border), c.branchVertices()};
    interiorBranches = q.branches - c.branchVertices(borderCorners);
    return q;
  }

  // The chart's quality if it is no worse than `than`, else nothing: the measures from the
  // cheapest up (the border crossings cost the most), stopping at the first that is worse.
  // c lies on the line search's path from the chart whose quality was `than`, inside the
  // injective bound, so with no flip before or after only the border's branch points move.
  std::optional<Quality> noWorseThan(const Chart& c, const Quality& than) {
    Quality q;
    if ((q.flipped = c.flippedCount()) > than.flipped) return std::nullopt;
    const bool borderOnly = than.flipped == 0 && q.flipped == 0;
    if (borderOnly) {
      q.branches = interiorBranches + c.branchVertices(borderCorners);
      if (q.branches > than.branches) return std::nullopt;
    } else {
      const std::size_t b = c.branchVertices();
      if (b > than.branches) return std::nullopt;
      q.branches = b;
    }
    if ((q.crossings = c.borderCrossings(border)) > than.crossings) return std::nullopt;
    if (!borderOnly) interiorBranches = q.branches - c.branchVertices(borderCorners);
    return q;
  }
};

// The closest rotation to J = [[a, b], [c, d]] (Liu et al. 2008, section 4: the U V^T of
// J's signed SVD) maximizes tr(R^T J) = cos t (a + d) + sin t (c - b), so it is the unit
// vector along (a + d, c - b), without a trig call; at h = |(a + d, c - b)| = 0 every
// rotation is as close and the identity is taken. tr(R^T J) = h then gives the energy
// ||J - R||^2 = ||J||^2 - 2 h + 2, which is (sigma1 - 1)^2 + (sigma2 - 1)^2 with signed sigma2
// (sigma1 + sigma2 = h: param/distortion.h's closed form), without the singular values.
struct Rotation {
  double cos = 1, sin = 0;
};

// arapEnergy from the gradients refineArap already has (the Jacobian's rows are grad u and
// grad v): the same sum without re-reading the mesh. Keeps each face's closest rotation in
// rs for the next local step, which needs them on the same chart.
double energyOf(const std::vector<Gradients>& grads, const Chart& chart, std::vector<Rotation>& rs) {
  double e = 0;
  rs.resize(grads.size());
  for (std::size_t i = 0; i < grads.size(); ++i) {
    if (grads[i].area == 0) continue;
    const Jacobian2 j = jacobian(grads[i], chart, i);
    const double x = j.a + j.d, y = j.c - j.b, h = std::sqrt(x * x + y * y);
    rs[i] = h > 0 ? Rotation{x / h, y / h} : Rotation{};
    e += grads[i].area * (j.a * j.a + j.b * j.b + j.c * j.c + j.d * j.d - 2 * h + 2);
  }
  return e;
}

// Vertex 0 stays where it is (the system is singular by a translation otherwise); the
// others are the unknowns, vertex v at v - 1.
constexpr int kPinned = 0;
int freeIndex(int v) { return v - 1; }

// The global step's matrix, the cotangent Laplacian of the free vertices (sum over triangles
// of area * g_a . g_b). A vertex on degenerate faces only has an empty row: it gets a unit
// diagonal and is marked in emptyRow (its right-hand side is then its current position).
Eigen::SparseMatrix<double> stiffness(const std::vector<Gradients>& grads, const Chart& chart, int nFree,
                                      std::vector<char>& emptyRow) {
  std::vector<Eigen::Triplet<double>> triplets;
  triplets.reserve(grads.size() * 9);
  for (std::size_t i = 0; i < grads.size(); ++i) {
    if (grads[i].area == 0) continue;
    const auto& t = chart.triangles[i];
    for (int a = 0; a < 3; ++a) {
      if (t[a] == kPinned) continue;
      for (int b = 0; b < 3; ++b)
        if (t[b] != kPinned)
          triplets.emplace_back(freeIndex(t[a]), freeIndex(t[b]),
                                grads[i].area * glm::dot(grads[i].g[a], grads[i].g[b]));
    }
  }
  Eigen::SparseMatrix<double> K(nFree, nFree);
  K.setFromTriplets(triplets.begin(), triplets.end());
  emptyRow.assign(std::size_t(nFree), 0);
  for (int i = 0; i < nFree; ++i)
    if (!(K.coeff(i, i) > 0)) K.coeffRef(i, i) = 1, emptyRow[std::size_t(i)] = 1;
  return K;
}

// Local step: the rotation closest to each Jacobian of the current chart (rs, from
// energyOf), as the global step's right-hand sides, the columns of b (the pinned vertex
// moved over).
void localStep(const std::vector<Gradients>& grads, const std::vector<Rotation>& rs, const Chart& chart,
               const std::vector<char>& emptyRow, Eigen::MatrixXd& b) {
  b.setZero();
  auto bu = b.col(0), bv = b.col(1);
  const Vec2 p0 = chart.uv[kPinned];
  for (std::size_t i = 0; i < grads.size(); ++i) {
    if (grads[i].area == 0) continue;
    const auto& t = chart.triangles[i];
    const Rotation& r = rs[i];
    const Vec2 r1(r.cos, -r.sin), r2(r.sin, r.cos);
    for (int a = 0; a < 3; ++a) {
      if (t[a] == kPinned) continue;
      const double w = grads[i].area;
      double fu = w * glm::dot(grads[i].g[a], r1), fv = w * glm::dot(grads[i].g[a], r2);
      for (int b = 0; b < 3; ++b)
        if (t[b] == kPinned) {
          const double kab = w * glm::dot(grads[i].g[a], grads[i].g[b]);
          fu -= kab * p0.x;
          fv -= kab * p0.y;
        }
      bu[freeIndex(t[a])] += fu;
      bv[freeIndex(t[a])] += fv;
    }
  }
  for (std::size_t i = 0; i < emptyRow.size(); ++i)
    if (emptyRow[i]) bu[Eigen::Index(i)] = chart.uv[i + 1].x, bv[Eigen::Index(i)] = chart.uv[i + 1].y;
}

// The largest step along delta that flips no triangle positive at old (each signed area is
// quadratic in the step: its first positive root, times 0.9; Smith and Schaefer's injective
// line search, SIGGRAPH 2015), at most 1.
double injectiveStep(const Chart& chart, const std::vector<Vec2>& old, const std::vector<Vec2>& delta) {
  double step = 1;
  for (const auto& t : chart.triangles) {
    const Vec2 e1 = old[t[1]] - old[t[0]], e2 = old[t[2]] - old[t[0]];
    const Vec2 f1 = delta[t[1]] - delta[t[0]], f2 = delta[t[2]] - delta[t[0]];
    const double c = cross2(e1, e2);
    if (!(c > 0)) continue;  // already flipped or flat: the count check guards it
    const double a = cross2(f1, f2), b = cross2(e1, f2) + cross2(f1, e2);
    double root = std::numeric_limits<double>::infinity();
    if (std::abs(a) <= 1e-14 * (std::abs(b) + c)) {
      if (b < 0) root = -c / b;
    } else {
      const double disc = b * b - 4 * a * c;
      if (disc >= 0) {
        const double sq = std::sqrt(disc);
        // Stable roots: q = -(b + sign(b) sq) / 2, roots q / a and c / q.
        const double q = -0.5 * (b + (b >= 0 ? sq : -sq));
        for (double r : {q / a, q != 0 ? c / q : std::numeric_limits<double>::infinity()})
          if (r > 0) root = std::min(root, r);
      }
    }
    step = std::min(step, 0.9 * root);
  }
  return step;
}

}  // namespace

double arapEnergy(const surface::Mesh& mesh, const Chart& chart) {
  double e = 0;
  for (std::size_t i = 0; i < chart.triangles.size(); ++i) {
    const double a = chart.faceArea(mesh, i);
    if (!(a > 0)) continue;
    const SingularValues s = faceSingularValues(mesh, chart, i);
    e += a * ((s.sigma1 - 1) * (s.sigma1 - 1) + (s.sigma2 - 1) * (s.sigma2 - 1));
  }
  return e;
}

ArapStats refineArap(const surface::Mesh& mesh, Chart& chart, const ArapOptions& options) {
  ArapStats stats;
  const int n = int(chart.vertices.size());
  JZ_ASSERT(chart.uv.size() == std::size_t(n), "ARAP needs a chart with uv");
  const std::vector<Gradients> grads = allGradients(mesh, chart);
  std::vector<Rotation> rs;
  stats.energy.push_back(energyOf(grads, chart, rs));
  if (n < 3 || options.iterations <= 0) {
    stats.flipped = chart.flippedCount(), stats.crossings = chart.borderCrossings(),
    stats.branches = chart.branchVertices();
    return stats;
  }
  const std::vector<std::pair<int, int>> border = chart.borderEdges();

  const int nFree = n - 1;
  std::vector<char> emptyRow;
  const Eigen::SparseMatrix<double> K = stiffness(grads, chart, nFree, emptyRow);
  // Eigen's SimplicialLDLT, in the order given (restricted to the free vertices; K's unknowns
  // renumbered by it, so the factorization reorders nothing) or in AMD's: on these systems it
  // factors and solves faster than CHOLMOD's supernodal or simplicial factor in
  // nested-dissection order (bench_arap), whose per-supernode BLAS calls are too small here.
  Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>, Eigen::Lower, Eigen::AMDOrdering<int>> own;
  std::optional<OrderedLdlt<double>> given;
  if (options.vertexOrder) {
    checkVertexOrder(*options.vertexOrder, chart.vertices.size(), "ARAP");
    std::vector<int> unknownOf(static_cast<std::size_t>(n));
    for (int v = 0; v < n; ++v) unknownOf[std::size_t(v)] = v == kPinned ? -1 : freeIndex(v);
    given.emplace(K, restrictOrder(*options.vertexOrder, unknownOf));
  } else {
    own.compute(K);
  }
  if (given ? !given->ok() : own.info() != Eigen::Success)
    throw Error(ErrorCode::SolverFailed, "ARAP: sparse factorization failed");

  Checks checks(chart, border);
  Quality current = checks.all(chart);
  Eigen::MatrixXd b(nFree, 2), x;
  std::vector<Vec2> old(static_cast<std::size_t>(n)), delta(static_cast<std::size_t>(n), Vec2(0));
  for (int round = 0; round < options.iterations; ++round) {
    if (options.cancel && options.cancel->load(std::memory_order_relaxed)) break;
    localStep(grads, rs, chart, emptyRow, b);
    // Global step, both coordinates (the columns of b) through the one factorization.
    if (given) x = given->solve(b);
    else x = own.solve(b);
    if (!x.allFinite()) break;
    // Line search along old -> new: first the largest step that flips no triangle positive
    // now, so tiny triangles of a Tutte start do not stall the descent; then halve until
    // the chart is no worse.
    old = chart.uv;
    for (int v = 1; v < n; ++v) delta[v] = Vec2(x(freeIndex(v), 0), x(freeIndex(v), 1)) - old[v];
    double step = injectiveStep(chart, old, delta);
    bool moved = false;
    for (int h = 0; h <= options.maxHalvings; ++h, step *= 0.5) {
      for (int v = 1; v < n; ++v) {
        chart.uv[v] = old[v] + step * delta[v];
      }
      if (const auto q = checks.noWorseThan(chart, current)) {
        current = *q;
        moved = true;
        break;
      }
      ++stats.halvings;
    }
    if (!moved) {
      chart.uv = old;
      break;
    }
    ++stats.rounds;
    stats.energy.push_back(energyOf(grads, chart, rs));
    const double before = stats.energy[stats.energy.size() - 2];
    if (before - stats.energy.back() <= options.stopBelow * before) break;  // converged or stuck
  }
  stats.flipped = current.flipped, stats.crossings = current.crossings, stats.branches = current.branches;
  return stats;
}

}  // namespace jz::param

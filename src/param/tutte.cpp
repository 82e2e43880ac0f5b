#include "param/tutte.h"

#include <Eigen/Sparse>
#include <Eigen/SparseCholesky>
#include <Eigen/SparseLU>
#include <algorithm>
#include <cmath>

#include "core/error.h"
#include "param/nested_dissection.h"
#include "param/vertex_order.h"

namespace jz::param {

namespace {

// The triangles' directed edges by tail: heads[offsets[v] .. offsets[v + 1]) are the heads of
// the edges out of v. In a consistently oriented manifold region an edge a->b is on the border
// exactly when b->a is no triangle's edge; a vertex has a handful of edges, so the test is a
// short scan (cheaper than hashing every edge).
struct DirectedEdges {
  std::vector<int> offsets, heads;
  DirectedEdges(const std::vector<std::array<int, 3>>& tris, int n) : offsets(std::size_t(n) + 1, 0) {
    for (const auto& t : tris)
      for (int k = 0; k < 3; ++k) ++offsets[std::size_t(t[k]) + 1];
    for (std::size_t i = 1; i < offsets.size(); ++i) offsets[i] += offsets[i - 1];
    heads.resize(std::size_t(offsets.back()));
    std::vector<int> fill(offsets.begin(), offsets.end() - 1);
    for (const auto& t : tris)
      for (int k = 0; k < 3; ++k) heads[std::size_t(fill[std::size_t(t[k])]++)] = t[(k + 1) % 3];
  }
  [[nodiscard]] int find(int a, int b) const {  // the slot of a->b, or -1
    for (int i = offsets[std::size_t(a)]; i < offsets[std::size_t(a) + 1]; ++i)
      if (heads[std::size_t(i)] == b) return i;
    return -1;
  }
  [[nodiscard]] bool has(int a, int b) const { return find(a, b) >= 0; }
};

}  // namespace

std::vector<std::vector<int>> borderLoops(const Chart& chart) {
  const DirectedEdges edges(chart.triangles, int(chart.vertices.size()));
  // A border edge a->b keeps the direction it has in its triangle: the interior is on its left.
  std::vector<int> next(chart.vertices.size(), -1);
  std::vector<int> starts;
  for (const auto& t : chart.triangles)
    for (int k = 0; k < 3; ++k) {
      const int a = t[k], b = t[(k + 1) % 3];
      if (edges.has(b, a)) continue;
      next[a] = b;
      starts.push_back(a);
    }
  std::vector<char> done(chart.vertices.size(), 0);
  std::vector<std::vector<int>> loops;
  for (int s : starts) {
    if (done[s]) continue;
    std::vector<int> loop;
    for (int v = s; v >= 0 && !done[v]; v = next[v]) {
      done[v] = 1;
      loop.push_back(v);
    }
    loops.push_back(std::move(loop));
  }
  return loops;
}

namespace {

// Floater's mean-value weight of the corner at t[k] on its two edges: the angle theta there
// adds tan(theta/2)/|x_j - x_i| to w_ij for each of the two other vertices j. Angles lie in
// (0, pi), so every weight is positive (floored for degenerate triangles, which would give
// zero). Calls add(j, w) for j = t[k+1] and t[k+2].
template <typename Add>
void meanValueCorner(const std::vector<Vec3>& pos, const std::array<int, 3>& t, int k, double floorLen, Add&& add) {
  const int i = t[k];
  const Vec3 a = pos[t[(k + 1) % 3]] - pos[i], b = pos[t[(k + 2) % 3]] - pos[i];
  const double la = glm::length(a), lb = glm::length(b);
  // tan(theta/2) = |a x b| / (|a||b| + a.b)
  const double tanHalf = std::max(glm::length(glm::cross(a, b)) / std::max(la * lb + glm::dot(a, b), 1e-300), 1e-8);
  add(t[(k + 1) % 3], tanHalf / std::max(la, floorLen));
  add(t[(k + 2) % 3], tanHalf / std::max(lb, floorLen));
}

// The non-symmetric mean-value system, row i: sum_j w_ij (u_i - u_j) = 0 with the circle's
// vertices moved to the right; Eigen's SparseLU with COLAMD.
void solveMeanValue(const std::vector<Vec3>& pos, const std::vector<std::array<int, 3>>& tris,
                    const std::vector<int>& index, int unknowns, double radius, std::vector<Vec2>& uv) {
  std::vector<Eigen::Triplet<double>> triplets;
  triplets.reserve(tris.size() * 6);
  Eigen::VectorXd bu = Eigen::VectorXd::Zero(unknowns), bv = Eigen::VectorXd::Zero(unknowns);
  std::vector<double> diag(std::size_t(unknowns), 0.0);
  const double floorLen = 1e-12 * radius;
  for (const auto& t : tris)
    for (int k = 0; k < 3; ++k) {
      const int i = index[std::size_t(t[k])];
      if (i < 0) continue;
      meanValueCorner(pos, t, k, floorLen, [&](int j, double w) {
        diag[std::size_t(i)] += w;
        if (index[std::size_t(j)] >= 0) {
          triplets.emplace_back(i, index[std::size_t(j)], -w);
        } else {
          bu[i] += w * uv[std::size_t(j)].x;
          bv[i] += w * uv[std::size_t(j)].y;
        }
      });
    }
  for (int i = 0; i < unknowns; ++i) triplets.emplace_back(i, i, diag[std::size_t(i)]);
  Eigen::SparseMatrix<double> A(unknowns, unknowns);
  A.setFromTriplets(triplets.begin(), triplets.end());
  Eigen::SparseLU<Eigen::SparseMatrix<double>, Eigen::COLAMDOrdering<int>> lu;
  lu.compute(A);
  if (lu.info() != Eigen::Success) throw Error(ErrorCode::SolverFailed, "Tutte's embedding: sparse LU failed");
  const Eigen::VectorXd xu = lu.solve(bu), xv = lu.solve(bv);
  if (lu.info() != Eigen::Success || !xu.allFinite() || !xv.allFinite())
    throw Error(ErrorCode::SolverFailed, "Tutte's embedding: solve failed");
  for (std::size_t v = 0; v < index.size(); ++v)
    if (index[v] >= 0) uv[v] = Vec2(xu[index[v]], xv[index[v]]);
}

// The symmetric system's lower triangle in compressed columns, its unknowns numbered in
// elimination order: index (vertex -> unknown) is renumbered to the unknown's rank.
struct LowerPattern {
  std::vector<int> colStart, rows;
};
LowerPattern symmetricPattern(const std::vector<Vec3>& pos, const std::vector<std::array<int, 3>>& tris,
                              const std::vector<int>* chartOrder, std::vector<int>& index, int unknowns,
                              int firstCentre) {
  // The unknowns' graph (each edge of the triangles both ways; repeats kept), then their order.
  const std::size_t n = std::size_t(unknowns);
  const std::size_t real = n - (index.size() - std::size_t(firstCentre));  // unknowns but the centres
  std::vector<int> offsets(n + 1, 0), neighbours;
  auto bothUnknown = [&](const std::array<int, 3>& t, int k) {
    return index[std::size_t(t[k])] >= 0 && index[std::size_t(t[(k + 1) % 3])] >= 0;
  };
  for (const auto& t : tris)
    for (int k = 0; k < 3; ++k)
      if (bothUnknown(t, k)) ++offsets[std::size_t(index[std::size_t(t[k])]) + 1], ++offsets[std::size_t(index[std::size_t(t[(k + 1) % 3])]) + 1];
  for (std::size_t i = 1; i < offsets.size(); ++i) offsets[i] += offsets[i - 1];
  neighbours.resize(std::size_t(offsets.back()));
  {
    std::vector<int> fill(offsets.begin(), offsets.end() - 1);
    for (const auto& t : tris)
      for (int k = 0; k < 3; ++k)
        if (bothUnknown(t, k)) {
          const int a = index[std::size_t(t[k])], b = index[std::size_t(t[(k + 1) % 3])];
          neighbours[std::size_t(fill[std::size_t(a)]++)] = b;
          neighbours[std::size_t(fill[std::size_t(b)]++)] = a;
        }
  }
  // The order given restricted to the other unknowns, or without one nested dissection of
  // them (the graph without the centres' edges); then the centres.
  std::vector<int> order;
  if (chartOrder) {
    order = restrictOrder(*chartOrder, index);
  } else {
    std::vector<Vec3> points(real);
    for (std::size_t v = 0; v < std::size_t(firstCentre); ++v)
      if (index[v] >= 0) points[std::size_t(index[v])] = pos[v];
    std::vector<int> realOffsets(real + 1, 0), realNeighbours;
    realNeighbours.reserve(neighbours.size());
    for (std::size_t v = 0; v < real; ++v) {
      for (int i = offsets[v]; i < offsets[v + 1]; ++i)
        if (std::size_t(neighbours[std::size_t(i)]) < real) realNeighbours.push_back(neighbours[std::size_t(i)]);
      realOffsets[v + 1] = int(realNeighbours.size());
    }
    order = nestedDissectionOrder(points, realOffsets, realNeighbours);
  }
  for (std::size_t c = real; c < n; ++c) order.push_back(int(c));
  std::vector<int> rank(n);
  for (std::size_t k = 0; k < n; ++k) rank[std::size_t(order[k])] = int(k);

  // The lower triangle's pattern in compressed columns, by rank: column c holds c, then the
  // ranks above c of its neighbours, sorted.
  LowerPattern out;
  std::vector<int>& colStart = out.colStart;
  std::vector<int>& rows = out.rows;
  colStart.assign(n + 1, 0);
  rows.reserve(n + neighbours.size() / 2);
  for (std::size_t c = 0; c < n; ++c) {
    const int v = order[c];  // the unknown of rank c
    colStart[c] = int(rows.size());
    rows.push_back(int(c));
    const std::size_t first = rows.size();
    for (int i = offsets[std::size_t(v)]; i < offsets[std::size_t(v) + 1]; ++i)
      if (const int r = rank[std::size_t(neighbours[std::size_t(i)])]; r > int(c)) rows.push_back(r);
    std::sort(rows.begin() + std::ptrdiff_t(first), rows.end());
    rows.erase(std::unique(rows.begin() + std::ptrdiff_t(first), rows.end()), rows.end());
  }
  colStart[n] = int(rows.size());
  for (int& i : index)
    if (i >= 0) i = rank[std::size_t(i)];

  return out;
}

// The symmetric system: W_ij = sqrt(m_ij m_ji) on every edge (m_ij summed over the edge's two
// triangles), row i: sum_j W_ij (u_i - u_j) = 0. The geometric mean, because m_ij grows without
// bound where the angle at i is nearly flat (a sliver) and where the edge is short: the sum
// m_ij + m_ji pulls a sliver's far vertices onto its flat corner (down to triangles too small
// for the solve's rounding), Floater's normalized coordinates summed blow a hole of tiny
// edges up far beyond its size (fuzz_regressions' crescent bars over earlier tiny holes);
// the geometric mean keeps short edges strong (both sides are large) and a sliver's pull
// moderate, and of the symmetric weightings tried it kept most cuts of the outcome corpus
// (bench/README.md, "Tutte's embedding"). The matrix (the interior block of a weighted graph
// Laplacian whose every component touches the circle) is a symmetric M-matrix, hence
// positive definite: LDL^T without pivoting, in the order given (TutteOptions::vertexOrder,
// restricted to the unknowns) or in nested-dissection order (separators of about sqrt(n)
// vertices keep the fill low), with the fan centres last (a centre is next to its whole
// loop: eliminated earlier it would fill the loop's block densely), the unknowns numbered in
// that order so that the factorization reorders nothing. The fan centres are the vertices
// from firstCentre on, all of them unknowns, numbered after the others.
void solveSymmetric(const std::vector<Vec3>& pos, const std::vector<std::array<int, 3>>& tris,
                    const std::vector<int>* chartOrder, std::vector<int> index, int unknowns, int firstCentre,
                    double radius, std::vector<Vec2>& uv) {
  const LowerPattern pattern = symmetricPattern(pos, tris, chartOrder, index, unknowns, firstCentre);
  const std::vector<int>& colStart = pattern.colStart;
  const std::vector<int>& rows = pattern.rows;
  // Values: w on edge a-b goes to both of its rows.
  std::vector<double> values(rows.size(), 0.0);
  Eigen::MatrixXd rhs = Eigen::MatrixXd::Zero(unknowns, 2);
  auto add = [&](int a, int b, double w) {  // w on edge a-b
    const int ia = index[std::size_t(a)], ib = index[std::size_t(b)];
    if (ia >= 0) values[std::size_t(colStart[std::size_t(ia)])] += w;
    if (ib >= 0) values[std::size_t(colStart[std::size_t(ib)])] += w;
    if (ia >= 0 && ib >= 0) {
      const int c = std::min(ia, ib), r = std::max(ia, ib);
      int i = colStart[std::size_t(c)] + 1;
      while (rows[std::size_t(i)] != r) ++i;
      values[std::size_t(i)] -= w;
    } else if (ia >= 0) {
      rhs(ia, 0) += w * uv[std::size_t(b)].x;
      rhs(ia, 1) += w * uv[std::size_t(b)].y;
    } else if (ib >= 0) {
      rhs(ib, 0) += w * uv[std::size_t(a)].x;
      rhs(ib, 1) += w * uv[std::size_t(a)].y;
    }
  };
  // m_ij and m_ji of each edge (each side's sum over the edge's two triangles), kept by the
  // slot of the edge's direction in its triangle, then their geometric mean to both of its
  // rows (a product of two huge weights could overflow; the product of the roots cannot).
  const double floorLen = 1e-12 * radius;
  const DirectedEdges edges(tris, int(index.size()));
  std::vector<double> fromTail(edges.heads.size(), 0.0), fromHead(edges.heads.size(), 0.0);
  for (const auto& t : tris)
    for (int k = 0; k < 3; ++k) {
      const int i = t[std::size_t(k)], j = t[std::size_t((k + 1) % 3)], l = t[std::size_t((k + 2) % 3)];
      const int ij = edges.find(i, j), li = edges.find(l, i);
      int e = 0;
      meanValueCorner(pos, t, k, floorLen, [&](int, double w) { (e++ == 0 ? fromTail[std::size_t(ij)] : fromHead[std::size_t(li)]) += w; });
    }
  for (int a = 0; a < int(index.size()); ++a)
    for (int e = edges.offsets[std::size_t(a)]; e < edges.offsets[std::size_t(a) + 1]; ++e) {
      const int b = edges.heads[std::size_t(e)];
      const int r = edges.find(b, a);
      if (r >= 0 && b < a) continue;  // each edge once
      const double mab = fromTail[std::size_t(e)] + (r >= 0 ? fromHead[std::size_t(r)] : 0.0);
      const double mba = fromHead[std::size_t(e)] + (r >= 0 ? fromTail[std::size_t(r)] : 0.0);
      add(a, b, std::sqrt(mab) * std::sqrt(mba));
    }

  using Matrix = Eigen::SparseMatrix<double>;
  const Eigen::Map<const Matrix> A(unknowns, unknowns, Eigen::Index(rows.size()), colStart.data(), rows.data(),
                                   values.data());
  Eigen::SimplicialLDLT<Matrix, Eigen::Lower, Eigen::NaturalOrdering<int>> ldlt;
  ldlt.compute(A);
  if (ldlt.info() != Eigen::Success) throw Error(ErrorCode::SolverFailed, "Tutte's embedding: sparse factorization failed");
  const Eigen::MatrixXd x = ldlt.solve(rhs);
  if (ldlt.info() != Eigen::Success || !x.allFinite()) throw Error(ErrorCode::SolverFailed, "Tutte's embedding: solve failed");
  for (std::size_t v = 0; v < index.size(); ++v)
    if (index[v] >= 0) uv[v] = Vec2(x(index[v], 0), x(index[v], 1));
}

}  // namespace

Chart computeTutte(const surface::Mesh& mesh, const std::vector<surface::FaceId>& faces,
                   const TutteOptions& options) {
  Chart chart = Chart::fromFaces(mesh, faces);
  const int n = int(chart.vertices.size());
  JZ_ASSERT(n >= 3, "Tutte's embedding needs at least one triangle");
  if (options.vertexOrder) checkVertexOrder(*options.vertexOrder, chart.vertices.size(), "Tutte's embedding");
  std::vector<Vec3> pos = chart.positions;  // the fan centres are appended below

  std::vector<std::vector<int>> loops = borderLoops(chart);
  if (loops.empty()) throw Error(ErrorCode::NotADisk, "Tutte's embedding: the region has no border");
  auto loopLength = [&](const std::vector<int>& l) {
    double s = 0;
    for (std::size_t i = 0; i < l.size(); ++i) s += glm::length(pos[l[(i + 1) % l.size()]] - pos[l[i]]);
    return s;
  };
  std::size_t outer = 0;
  for (std::size_t i = 1; i < loops.size(); ++i)
    if (loopLength(loops[i]) > loopLength(loops[outer])) outer = i;

  // Triangles of the solve: the chart's, plus a fan closing each inner loop around a virtual
  // vertex at its centroid (oriented like the region, so the fan continues it).
  std::vector<std::array<int, 3>> tris = chart.triangles;
  for (std::size_t l = 0; l < loops.size(); ++l) {
    if (l == outer) continue;
    Vec3 c(0);
    for (int v : loops[l]) c += pos[v];
    pos.push_back(c / double(loops[l].size()));
    const int centre = int(pos.size()) - 1;
    for (std::size_t i = 0; i < loops[l].size(); ++i)
      tris.push_back({loops[l][(i + 1) % loops[l].size()], loops[l][i], centre});
  }
  const int total = int(pos.size());

  // Outer loop on a circle of its 3D perimeter, by arc length, counter-clockwise (the region's
  // orientation), so the result needs no mirror.
  const std::vector<int>& ring = loops[outer];
  const double perimeter = loopLength(ring);
  const double radius = perimeter / (2 * kPi);
  std::vector<Vec2> uv(total, Vec2(0));
  std::vector<int> index(total, -1);  // unknown index, or -1 on the circle
  {
    // Zero-length border edges would put two vertices on one point: give each edge at least
    // a small share of the perimeter.
    std::vector<double> len(ring.size());
    double sum = 0;
    for (std::size_t i = 0; i < ring.size(); ++i) {
      len[i] = std::max(glm::length(pos[ring[(i + 1) % ring.size()]] - pos[ring[i]]),
                        1e-6 * perimeter / double(ring.size()));
      sum += len[i];
    }
    double s = 0;
    for (std::size_t i = 0; i < ring.size(); ++i) {
      const double angle = 2 * kPi * s / sum;
      uv[ring[i]] = radius * Vec2(std::cos(angle), std::sin(angle));
      s += len[i];
    }
  }
  std::vector<char> onCircle(total, 0);
  for (int v : ring) onCircle[v] = 1;
  int unknowns = 0;
  for (int v = 0; v < total; ++v)
    if (!onCircle[v]) index[v] = unknowns++;

  if (unknowns > 0) {
    if (options.weights == TutteWeights::MeanValue) {
      solveMeanValue(pos, tris, index, unknowns, radius, uv);
    } else {
      solveSymmetric(pos, tris, options.vertexOrder, index, unknowns, n, radius, uv);
      // The theorem holds in exact arithmetic; where rounding has folded a triangle of the
      // solve (the fans' included) anyway, Floater's own system, whose LU pivots, instead.
      auto folded = [&](const std::array<int, 3>& t) {
        return !(cross2(uv[std::size_t(t[1])] - uv[std::size_t(t[0])], uv[std::size_t(t[2])] - uv[std::size_t(t[0])]) > 0);
      };
      if (std::any_of(tris.begin(), tris.end(), folded)) solveMeanValue(pos, tris, index, unknowns, radius, uv);
    }
  }
  uv.resize(n);  // drop the virtual fan centres
  chart.uv = std::move(uv);
  return chart;
}

}  // namespace jz::param

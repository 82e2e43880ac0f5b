#include "param/tutte.h"

#include <Eigen/Sparse>
#include <Eigen/SparseLU>
#include <algorithm>
#include <cmath>
#include <cstdint>

#include "core/error.h"

namespace jz::param {

std::vector<std::vector<int>> borderLoops(const Chart& chart) {
  // Uses of each undirected edge in an open-addressing table (as Chart::borderEdges).
  std::size_t capacity = 64;
  while (capacity < 4 * chart.triangles.size()) capacity *= 2;
  const std::size_t mask = capacity - 1;
  constexpr std::uint64_t kEmpty = ~std::uint64_t(0);
  std::vector<std::uint64_t> keys(capacity, kEmpty);
  std::vector<std::uint32_t> counts(capacity, 0);
  auto slot = [&](int a, int b) {
    const std::uint64_t key = (std::uint64_t(std::uint32_t(std::min(a, b))) << 32) | std::uint32_t(std::max(a, b));
    std::size_t i = std::size_t((key * 0x9E3779B97F4A7C15ull) >> 32) & mask;
    while (keys[i] != kEmpty && keys[i] != key) i = (i + 1) & mask;
    keys[i] = key;
    return i;
  };
  for (const auto& t : chart.triangles)
    for (int k = 0; k < 3; ++k) ++counts[slot(t[k], t[(k + 1) % 3])];
  auto uses = [&](int a, int b) { return counts[slot(a, b)]; };
  // A border edge a->b keeps the direction it has in its triangle: the interior is on its left.
  std::vector<int> next(chart.vertices.size(), -1);
  std::vector<int> starts;
  for (const auto& t : chart.triangles)
    for (int k = 0; k < 3; ++k) {
      const int a = t[k], b = t[(k + 1) % 3];
      if (uses(a, b) != 1) continue;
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

Chart computeTutte(const surface::Mesh& mesh, const std::vector<surface::FaceId>& faces) {
  Chart chart = Chart::fromFaces(mesh, faces);
  const int n = int(chart.vertices.size());
  JZ_ASSERT(n >= 3, "Tutte's embedding needs at least one triangle");
  std::vector<Vec3> pos(n);
  for (int v = 0; v < n; ++v) pos[v] = mesh.position(chart.vertices[v]);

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

  // Mean-value weights: triangle (i, j, k) with angle theta at i adds tan(theta/2)/|x_j - x_i|
  // to w_ij and tan(theta/2)/|x_k - x_i| to w_ik. Angles lie in (0, pi), so every weight is
  // positive (floored for degenerate triangles, which would give zero).
  std::vector<Eigen::Triplet<double>> triplets;
  triplets.reserve(tris.size() * 6);
  Eigen::VectorXd bu = Eigen::VectorXd::Zero(unknowns), bv = Eigen::VectorXd::Zero(unknowns);
  std::vector<double> diag(unknowns, 0.0);
  for (const auto& t : tris) {
    for (int k = 0; k < 3; ++k) {
      const int i = t[k];
      if (index[i] < 0) continue;
      const Vec3 a = pos[t[(k + 1) % 3]] - pos[i], b = pos[t[(k + 2) % 3]] - pos[i];
      const double la = glm::length(a), lb = glm::length(b);
      // tan(theta/2) = |a x b| / (|a||b| + a.b)
      const double tanHalf = std::max(glm::length(glm::cross(a, b)) / std::max(la * lb + glm::dot(a, b), 1e-300), 1e-8);
      const double floorLen = 1e-12 * radius;
      for (int m : {1, 2}) {
        const int j = t[(k + m) % 3];
        const double w = tanHalf / std::max(m == 1 ? la : lb, floorLen);
        diag[index[i]] += w;
        if (index[j] >= 0) {
          triplets.emplace_back(index[i], index[j], -w);
        } else {
          bu[index[i]] += w * uv[j].x;
          bv[index[i]] += w * uv[j].y;
        }
      }
    }
  }
  for (int i = 0; i < unknowns; ++i) triplets.emplace_back(i, i, diag[i]);
  if (unknowns > 0) {
    Eigen::SparseMatrix<double> A(unknowns, unknowns);
    A.setFromTriplets(triplets.begin(), triplets.end());
    Eigen::SparseLU<Eigen::SparseMatrix<double>, Eigen::COLAMDOrdering<int>> lu;
    lu.compute(A);
    if (lu.info() != Eigen::Success)
      throw Error(ErrorCode::SolverFailed, "Tutte's embedding: sparse LU failed");
    const Eigen::VectorXd xu = lu.solve(bu), xv = lu.solve(bv);
    if (lu.info() != Eigen::Success || !xu.allFinite() || !xv.allFinite())
      throw Error(ErrorCode::SolverFailed, "Tutte's embedding: solve failed");
    for (int v = 0; v < total; ++v)
      if (index[v] >= 0) uv[v] = Vec2(xu[index[v]], xv[index[v]]);
  }
  uv.resize(n);  // drop the virtual fan centres
  chart.uv = std::move(uv);
  return chart;
}

}  // namespace jz::param

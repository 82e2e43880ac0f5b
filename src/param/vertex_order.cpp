#include "param/vertex_order.h"

#include <algorithm>
#include <string>

#include <Eigen/OrderingMethods>
#include <Eigen/Sparse>

#include "core/error.h"
#include "param/nested_dissection.h"

namespace jz::param {
namespace {

// Approximate minimum degree (Eigen's AMDOrdering) on the graph's symmetric pattern: the
// lower triangle with its diagonal (Eigen's minimum degree needs the diagonal entries),
// repeats merged.
std::vector<int> minimumDegreeOrder(const std::vector<int>& offsets, const std::vector<int>& neighbours) {
  const std::size_t n = offsets.size() - 1;
  std::vector<int> colStart(n + 1, 0), rows;
  rows.reserve(n + neighbours.size() / 2);
  std::vector<int> mark(n, -1);
  for (std::size_t c = 0; c < n; ++c) {
    colStart[c] = int(rows.size());
    rows.push_back(int(c));
    const std::size_t first = rows.size();
    for (int k = offsets[c]; k < offsets[c + 1]; ++k)
      if (const int r = neighbours[std::size_t(k)]; r > int(c) && mark[std::size_t(r)] != int(c)) {
        mark[std::size_t(r)] = int(c);
        rows.push_back(r);
      }
    std::sort(rows.begin() + std::ptrdiff_t(first), rows.end());
  }
  colStart[n] = int(rows.size());
  const std::vector<double> values(rows.size(), 1.0);
  const auto size = static_cast<Eigen::Index>(n);
  const Eigen::Map<const Eigen::SparseMatrix<double>> lower(size, size, static_cast<Eigen::Index>(rows.size()),
                                                           colStart.data(), rows.data(), values.data());
  Eigen::PermutationMatrix<Eigen::Dynamic, Eigen::Dynamic, int> p;
  Eigen::AMDOrdering<int>()(lower.selfadjointView<Eigen::Lower>(), p);
  // p's k-th index is the vertex eliminated k-th (Eigen's orderings give the inverse permutation).
  return std::vector<int>(p.indices().data(), p.indices().data() + n);
}

}  // namespace

std::vector<int> chartVertexOrder(const Chart& chart) {
  JZ_ASSERT(chart.positions.size() == chart.vertices.size(), "chartVertexOrder needs the chart's positions");
  const std::size_t n = chart.vertices.size();
  // Each triangle's edges both ways (an interior edge twice: repeats are fine).
  std::vector<int> offsets(n + 1, 0), neighbours(6 * chart.triangles.size());
  for (const auto& t : chart.triangles)
    for (int k = 0; k < 3; ++k) offsets[std::size_t(t[k]) + 1] += 2;
  for (std::size_t i = 1; i <= n; ++i) offsets[i] += offsets[i - 1];
  std::vector<int> fill(offsets.begin(), offsets.end() - 1);
  for (const auto& t : chart.triangles)
    for (int k = 0; k < 3; ++k) {
      const std::size_t v = std::size_t(t[k]);
      neighbours[std::size_t(fill[v]++)] = t[(k + 1) % 3];
      neighbours[std::size_t(fill[v]++)] = t[(k + 2) % 3];
    }
  if (n < std::size_t(kMinimumDegreeBelow)) return minimumDegreeOrder(offsets, neighbours);
  return nestedDissectionOrder(chart.positions, offsets, neighbours);
}

std::vector<int> restrictOrder(const std::vector<int>& order, const std::vector<int>& unknownOf) {
  std::vector<int> out;
  out.reserve(order.size());
  for (int v : order)
    if (const int u = unknownOf[std::size_t(v)]; u >= 0) out.push_back(u);
  return out;
}

void checkVertexOrder(const std::vector<int>& order, std::size_t n, const char* who) {
  if (order.size() != n)
    throw Error(ErrorCode::InvalidArgument, std::string(who) + ": the vertex order has " + std::to_string(order.size()) +
                                                " entries for a chart of " + std::to_string(n) + " vertices");
  std::vector<char> seen(n, 0);
  for (int v : order) {
    if (v < 0 || std::size_t(v) >= n || seen[std::size_t(v)])
      throw Error(ErrorCode::InvalidArgument, std::string(who) + ": the vertex order is not a permutation of the chart's " +
                                                  std::to_string(n) + " vertices (vertex " + std::to_string(v) +
                                                  (v >= 0 && std::size_t(v) < n ? " twice)" : " out of range)"));
    seen[std::size_t(v)] = 1;
  }
}

}  // namespace jz::param

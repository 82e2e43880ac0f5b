#include "param/nested_dissection.h"

#include <algorithm>
#include <numeric>
#include <string>

#include "core/error.h"

namespace jz::param {
namespace {

// Parts at most this big are numbered as they are: below it a separator is no longer much
// smaller than the part it splits.
constexpr int kLeaf = 8;

}  // namespace

std::vector<int> nestedDissectionOrder(const std::vector<Vec3>& points, const std::vector<int>& offsets,
                                       const std::vector<int>& neighbours) {
  const int n = int(points.size());
  std::vector<int> order;
  order.reserve(std::size_t(n));
  std::vector<int> verts(static_cast<std::size_t>(n));
  std::iota(verts.begin(), verts.end(), 0);
  std::vector<int> part(static_cast<std::size_t>(n), 0);  // the part each vertex is in at the current level
  // Scratch, allocated once: the median's keys and the stable partition's separator.
  struct Keyed {
    double key;
    int v;
  };
  std::vector<Keyed> keyed;
  keyed.reserve(std::size_t(n));
  std::vector<int> separator;
  separator.reserve(std::size_t(n));
  int labels = 1;
  // verts[lo, hi) is one part (all labelled alike): order it, appending to order.
  auto dissect = [&](auto&& self, int lo, int hi) -> void {
    if (hi - lo <= kLeaf) {
      order.insert(order.end(), verts.begin() + lo, verts.begin() + hi);
      return;
    }
    Vec3 a(std::numeric_limits<double>::max()), b(std::numeric_limits<double>::lowest());
    for (int i = lo; i < hi; ++i) a = glm::min(a, points[std::size_t(verts[std::size_t(i)])]), b = glm::max(b, points[std::size_t(verts[std::size_t(i)])]);
    const Vec3 ext = b - a;
    const int axis = ext.x >= ext.y && ext.x >= ext.z ? 0 : (ext.y >= ext.z ? 1 : 2);
    const int mid = lo + (hi - lo) / 2;
    // The median by (coordinate, index), on the keys copied next to their vertices: the same
    // comparisons in the same order as on verts itself (so the same arrangement), without a
    // lookup into points per comparison.
    keyed.clear();
    for (int i = lo; i < hi; ++i) keyed.push_back({points[std::size_t(verts[std::size_t(i)])][axis], verts[std::size_t(i)]});
    std::nth_element(keyed.begin(), keyed.begin() + (mid - lo), keyed.end(), [](const Keyed& u, const Keyed& v) {
      return u.key != v.key ? u.key < v.key : u.v < v.v;
    });
    for (int i = lo; i < hi; ++i) verts[std::size_t(i)] = keyed[std::size_t(i - lo)].v;
    const int lower = labels++, upper = labels++;
    for (int i = lo; i < mid; ++i) part[std::size_t(verts[std::size_t(i)])] = lower;
    for (int i = mid; i < hi; ++i) part[std::size_t(verts[std::size_t(i)])] = upper;
    // The separator: upper vertices next to the lower half, moved to the end of the range.
    auto touchesLower = [&](int v) {
      for (int k = offsets[std::size_t(v)]; k < offsets[std::size_t(v) + 1]; ++k)
        if (part[std::size_t(neighbours[std::size_t(k)])] == lower) return true;
      return false;
    };
    // (A stable partition by hand: std::stable_partition allocates a buffer on every call.)
    separator.clear();
    int sep = mid;
    for (int i = mid; i < hi; ++i) {
      const int v = verts[std::size_t(i)];
      if (touchesLower(v)) separator.push_back(v);
      else verts[std::size_t(sep++)] = v;
    }
    std::copy(separator.begin(), separator.end(), verts.begin() + sep);
    // The separator's vertices leave the upper part before it is dissected further.
    for (int i = sep; i < hi; ++i) part[std::size_t(verts[std::size_t(i)])] = 0;
    self(self, lo, mid);
    self(self, mid, sep);
    order.insert(order.end(), verts.begin() + sep, verts.begin() + hi);
  };
  dissect(dissect, 0, n);
  return order;
}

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

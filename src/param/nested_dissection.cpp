#include "param/nested_dissection.h"

#include <algorithm>
#include <numeric>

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

}  // namespace jz::param

#include "param/nested_dissection.h"

#include <algorithm>
#include <functional>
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
  int labels = 1;
  // verts[lo, hi) is one part (all labelled alike): order it, appending to order.
  std::function<void(int, int)> dissect = [&](int lo, int hi) {
    if (hi - lo <= kLeaf) {
      order.insert(order.end(), verts.begin() + lo, verts.begin() + hi);
      return;
    }
    Vec3 a(std::numeric_limits<double>::max()), b(std::numeric_limits<double>::lowest());
    for (int i = lo; i < hi; ++i) a = glm::min(a, points[std::size_t(verts[std::size_t(i)])]), b = glm::max(b, points[std::size_t(verts[std::size_t(i)])]);
    const Vec3 ext = b - a;
    const int axis = ext.x >= ext.y && ext.x >= ext.z ? 0 : (ext.y >= ext.z ? 1 : 2);
    const int mid = lo + (hi - lo) / 2;
    std::nth_element(verts.begin() + lo, verts.begin() + mid, verts.begin() + hi, [&](int u, int v) {
      const double pu = points[std::size_t(u)][axis], pv = points[std::size_t(v)][axis];
      return pu != pv ? pu < pv : u < v;
    });
    const int lower = labels++, upper = labels++;
    for (int i = lo; i < mid; ++i) part[std::size_t(verts[std::size_t(i)])] = lower;
    for (int i = mid; i < hi; ++i) part[std::size_t(verts[std::size_t(i)])] = upper;
    // The separator: upper vertices next to the lower half, moved to the end of the range.
    auto touchesLower = [&](int v) {
      for (int k = offsets[std::size_t(v)]; k < offsets[std::size_t(v) + 1]; ++k)
        if (part[std::size_t(neighbours[std::size_t(k)])] == lower) return true;
      return false;
    };
    const int sep = int(std::stable_partition(verts.begin() + mid, verts.begin() + hi,
                                              [&](int v) { return !touchesLower(v); }) -
                        verts.begin());
    // The separator's vertices leave the upper part before it is dissected further.
    for (int i = sep; i < hi; ++i) part[std::size_t(verts[std::size_t(i)])] = 0;
    dissect(lo, mid);
    dissect(mid, sep);
    order.insert(order.end(), verts.begin() + sep, verts.begin() + hi);
  };
  dissect(0, n);
  return order;
}

}  // namespace jz::param

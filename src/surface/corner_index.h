#pragma once
// The corners around each vertex of a TriangleSoup, in compressed rows (counting sort, no
// hashing): what crease normals and boundary edges use to find the faces across an edge.
// A corner is 3 f + k: corner k of triangle f.
#include <cstdint>
#include <vector>

#include "core/triangle_soup.h"

namespace jz::surface {

class CornerIndex {
 public:
  /// Indices must be valid (< soup.positions.size()).
  explicit CornerIndex(const TriangleSoup& soup) : tris_(soup.triangles) {
    const std::size_t nv = soup.positions.size();
    start_.assign(nv + 1, 0);
    for (const glm::uvec3& t : tris_)
      for (int k = 0; k < 3; ++k) ++start_[t[k] + 1];
    for (std::size_t v = 0; v < nv; ++v) start_[v + 1] += start_[v];
    corners_.resize(tris_.size() * 3);
    std::vector<std::uint32_t> fill(start_.begin(), start_.end() - 1);
    for (std::size_t f = 0; f < tris_.size(); ++f)
      for (int k = 0; k < 3; ++k) corners_[fill[tris_[f][k]]++] = std::uint32_t(3 * f + k);
  }

  /// Over the corners at vertex v: fn(corner).
  template <class Fn>
  void forCorners(std::uint32_t v, Fn&& fn) const {
    for (std::uint32_t i = start_[v]; i < start_[v + 1]; ++i) fn(corners_[i]);
  }

  /// Faces using the directed edge a -> b (as an edge of their own winding).
  [[nodiscard]] int directedCount(std::uint32_t a, std::uint32_t b) const {
    int n = 0;
    forCorners(a, [&](std::uint32_t c) { n += next(c) == b; });
    return n;
  }

  /// The corner of a face with directed edge a -> b (starting at a), or ~0u; the first one.
  [[nodiscard]] std::uint32_t findDirected(std::uint32_t a, std::uint32_t b) const {
    std::uint32_t found = ~0u;
    forCorners(a, [&](std::uint32_t c) {
      if (found == ~0u && next(c) == b) found = c;
    });
    return found;
  }

  /// The vertex after corner c in its triangle.
  [[nodiscard]] std::uint32_t next(std::uint32_t c) const { return tris_[c / 3][(c % 3 + 1) % 3]; }

 private:
  const std::vector<glm::uvec3>& tris_;
  std::vector<std::uint32_t> start_;
  std::vector<std::uint32_t> corners_;
};

}  // namespace jz::surface

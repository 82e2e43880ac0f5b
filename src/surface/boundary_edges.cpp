#include "surface/boundary_edges.h"

#include <algorithm>
#include <unordered_map>

namespace jz::surface {

std::vector<BoundaryEdge> boundaryEdges(const TriangleSoup& soup) {
  std::unordered_map<std::uint64_t, int> count;
  count.reserve(soup.triangles.size() * 3);
  auto key = [](std::uint32_t a, std::uint32_t b) {
    return (std::uint64_t(std::min(a, b)) << 32) | std::max(a, b);
  };
  for (const glm::uvec3& t : soup.triangles)
    for (int k = 0; k < 3; ++k) ++count[key(t[k], t[(k + 1) % 3])];
  std::vector<BoundaryEdge> out;
  for (std::size_t f = 0; f < soup.triangles.size(); ++f) {
    const glm::uvec3& t = soup.triangles[f];
    for (int k = 0; k < 3; ++k) {
      const std::uint32_t a = t[k], b = t[(k + 1) % 3];
      if (a != b && count[key(a, b)] == 1) out.push_back({a, b, std::uint32_t(f)});
    }
  }
  return out;
}

}  // namespace jz::surface

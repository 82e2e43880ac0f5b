#include "surface/boundary_edges.h"

#include "core/error.h"
#include "surface/corner_index.h"

namespace jz::surface {

std::vector<BoundaryEdge> boundaryEdges(const TriangleSoup& soup) {
  std::vector<BoundaryEdge> out;
  for (const glm::uvec3& t : soup.triangles)
    for (int k = 0; k < 3; ++k)
      if (t[k] >= soup.positions.size())
        throw Error(ErrorCode::InvalidArgument, "boundary edges: a triangle refers to a missing vertex");
  const CornerIndex index(soup);
  for (std::size_t f = 0; f < soup.triangles.size(); ++f) {
    const glm::uvec3& t = soup.triangles[f];
    for (int k = 0; k < 3; ++k) {
      const std::uint32_t a = t[k], b = t[(k + 1) % 3];
      if (a != b && index.directedCount(a, b) + index.directedCount(b, a) == 1)
        out.push_back({a, b, std::uint32_t(f)});
    }
  }
  return out;
}

}  // namespace jz::surface

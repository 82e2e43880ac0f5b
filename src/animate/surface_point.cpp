#include "animate/surface_point.h"

#include <limits>
#include <unordered_set>

#include "surface/triangle_geometry.h"

namespace jz::animate {

Vec3 anchorPoint(const surface::Mesh& mesh, const scene::SurfaceAnchor& a) {
  return mesh.pointAt(a.face, a.bary);
}

scene::SurfaceAnchor closestSurfacePoint(const surface::Mesh& mesh, const Vec3& p,
                                         const std::vector<surface::FaceId>& seeds, double radius) {
  scene::SurfaceAnchor best;
  double bestDist = std::numeric_limits<double>::infinity();
  std::unordered_set<surface::FaceId> seen;
  std::vector<surface::FaceId> stack;
  for (surface::FaceId f : seeds)
    if (seen.insert(f).second) stack.push_back(f);
  // Faces of a closed ball around p: grow across edges while the neighbour enters the ball.
  const double limit = radius * (1 + 1e-9) + 1e-12;
  while (!stack.empty()) {
    const surface::FaceId f = stack.back();
    stack.pop_back();
    const auto q = mesh.facePositions(f);
    Vec3 bary;
    const Vec3 c = surface::closestPointOnTriangle(p, q[0], q[1], q[2], &bary);
    const double d = glm::length(c - p);
    if (d < bestDist || (d == bestDist && f < best.face)) {
      bestDist = d;
      best = {f, bary};
    }
    if (d > limit) continue;  // a seed outside the ball is kept as a candidate, not grown
    for (surface::FaceId g : mesh.faceNeighbors(f))
      if (g != surface::kInvalid && seen.insert(g).second) stack.push_back(g);
  }
  return best;
}

}  // namespace jz::animate

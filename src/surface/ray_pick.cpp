#include "surface/ray_pick.h"

#include "surface/triangle_geometry.h"

namespace jz::surface {

std::optional<PickHit> pickRay(const TriangleSoup& soup, const Ray& ray) {
  std::optional<PickHit> best;
  for (std::size_t f = 0; f < soup.triangles.size(); ++f) {
    const glm::uvec3 tri = soup.triangles[f];
    const auto hit = intersectRayTriangle(ray.origin, ray.direction, Vec3(soup.positions[tri.x]),
                                          Vec3(soup.positions[tri.y]),
                                          Vec3(soup.positions[tri.z]));
    // Strict < over increasing f keeps the smallest index on equal t.
    if (hit && (!best || hit->t < best->t))
      best = PickHit{std::uint32_t(f), hit->t, ray.origin + hit->t * ray.direction};
  }
  return best;
}

}  // namespace jz::surface

#include "surface/face_distance.h"

#include "surface/triangle_geometry.h"

namespace jz::surface {

std::vector<float> faceDistances(const TriangleSoup& soup, const Vec3& p) {
  std::vector<float> out(soup.triangles.size());
  for (std::size_t f = 0; f < soup.triangles.size(); ++f) {
    const glm::uvec3 tri = soup.triangles[f];
    out[f] = float(pointTriangleDistance(p, Vec3(soup.positions[tri.x]),
                                         Vec3(soup.positions[tri.y]),
                                         Vec3(soup.positions[tri.z])));
  }
  return out;
}

}  // namespace jz::surface

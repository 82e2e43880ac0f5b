#include "param/chart.h"

namespace jz::param {

Chart Chart::fromFaces(const surface::Mesh& mesh, const std::vector<surface::FaceId>& faces) {
  Chart c;
  c.faces = faces;
  c.triangles.reserve(faces.size());
  for (surface::FaceId f : faces) {
    std::array<int, 3> t{};
    const auto fv = mesh.faceVertices(f);
    for (int k = 0; k < 3; ++k) {
      auto [it, inserted] = c.local.emplace(fv[k], int(c.vertices.size()));
      if (inserted) c.vertices.push_back(fv[k]);
      t[k] = it->second;
    }
    c.triangles.push_back(t);
  }
  return c;
}

double Chart::signedArea(std::size_t i) const {
  const auto& t = triangles[i];
  return 0.5 * cross2(uv[t[1]] - uv[t[0]], uv[t[2]] - uv[t[0]]);
}

std::size_t Chart::flippedCount() const {
  std::size_t n = 0;
  for (std::size_t i = 0; i < triangles.size(); ++i)
    if (!(signedArea(i) > 0)) ++n;
  return n;
}

Vec2 Chart::pointAt(std::size_t i, const Vec3& b) const {
  const auto& t = triangles[i];
  return b.x * uv[t[0]] + b.y * uv[t[1]] + b.z * uv[t[2]];
}

}  // namespace jz::param

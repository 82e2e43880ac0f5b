#include "surface/paper_shell.h"

#include <algorithm>
#include <cmath>
#include <string>
#include <unordered_map>

#include "core/error.h"

namespace jz::surface {

surface::Mesh paperShell(const surface::Mesh& mesh, const ShellOptions& options) {
  const double t = options.thickness;
  if (!(t > 0) || !std::isfinite(t))
    throw Error(ErrorCode::InvalidArgument,
                "paper thickness must be a finite number > 0, got " + std::to_string(t));
  const std::vector<Vec3> pos = mesh.positions();
  std::vector<std::array<int, 3>> tris;
  tris.reserve(mesh.liveFaceCount());
  for (std::size_t f = 0; f < mesh.faceCount(); ++f)
    if (!mesh.isDeleted(surface::FaceId(f))) tris.push_back(mesh.faceVertices(surface::FaceId(f)));

  // Angle-weighted vertex normals (one per vertex: the layers must stay in step).
  const std::size_t nv = pos.size();
  std::vector<Vec3> normal(nv, Vec3(0));
  for (const auto& tri : tris) {
    const Vec3 n = glm::cross(pos[tri[1]] - pos[tri[0]], pos[tri[2]] - pos[tri[0]]);
    const double len = glm::length(n);
    if (!(len > 0)) continue;
    for (int k = 0; k < 3; ++k) {
      const Vec3 a = pos[tri[(k + 1) % 3]] - pos[tri[k]], b = pos[tri[(k + 2) % 3]] - pos[tri[k]];
      const double c = glm::dot(a, b) / (glm::length(a) * glm::length(b));
      normal[tri[k]] += std::acos(std::clamp(c, -1.0, 1.0)) * (n / len);
    }
  }
  std::vector<Vec3> out(pos);
  out.reserve(2 * nv);
  for (std::size_t v = 0; v < nv; ++v) {
    const double len = glm::length(normal[v]);
    out.push_back(len > 0 ? pos[v] - t * normal[v] / len : pos[v]);
  }
  const int inner = int(nv);

  // Boundary half-edges: directed edges whose reverse no face uses.
  std::unordered_map<std::uint64_t, int> directed;
  auto key = [](int a, int b) { return (std::uint64_t(std::uint32_t(a)) << 32) | std::uint32_t(b); };
  for (const auto& tri : tris)
    for (int k = 0; k < 3; ++k) ++directed[key(tri[k], tri[(k + 1) % 3])];

  std::vector<std::array<int, 3>> faces;
  faces.reserve(2 * tris.size());
  for (const auto& tri : tris) faces.push_back(tri);
  for (const auto& tri : tris) faces.push_back({tri[0] + inner, tri[2] + inner, tri[1] + inner});
  for (const auto& tri : tris)
    for (int k = 0; k < 3; ++k) {
      const int a = tri[k], b = tri[(k + 1) % 3];
      if (directed.count(key(b, a))) continue;
      // Outer face runs a -> b, inner face b' -> a'; the wall takes the opposite of both.
      faces.push_back({b, a, a + inner});
      faces.push_back({b, a + inner, b + inner});
    }
  std::size_t skipped = 0;
  surface::Mesh shell = surface::Mesh::fromTriangles(out, faces, &skipped);
  if (skipped > 0)
    throw Error(ErrorCode::InvalidArgument,
                "paper thickness: the cut mesh is not a consistently oriented manifold (" +
                    std::to_string(skipped) + " shell faces could not be joined)");
  return shell;
}

}  // namespace jz::surface

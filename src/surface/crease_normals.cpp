#include "surface/crease_normals.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>
#include <numeric>
#include <string>

#include "core/error.h"
#include "surface/corner_index.h"

namespace jz::surface {
namespace {

struct UnionFind {
  std::vector<std::uint32_t> parent;
  explicit UnionFind(std::size_t n) : parent(n) { std::iota(parent.begin(), parent.end(), 0u); }
  std::uint32_t find(std::uint32_t x) {
    while (parent[x] != x) x = parent[x] = parent[parent[x]];
    return x;
  }
  void unite(std::uint32_t a, std::uint32_t b) { parent[find(a)] = find(b); }
};

}  // namespace

CreaseNormals creaseNormals(const TriangleSoup& soup, double creaseDeg) {
  if (!(creaseDeg >= 0 && creaseDeg <= 180))
    throw Error(ErrorCode::InvalidArgument,
                "crease angle must be in [0, 180] degrees, got " + std::to_string(creaseDeg));
  const std::size_t nf = soup.triangles.size();
  for (std::size_t f = 0; f < nf; ++f)
    for (int k = 0; k < 3; ++k)
      if (soup.triangles[f][k] >= soup.positions.size())
        throw Error(ErrorCode::InvalidArgument,
                    "triangle " + std::to_string(f) + " refers to a missing vertex");

  // Face normals in double (unit or zero) and the corner angles used as weights.
  std::vector<Vec3> faceN(nf, Vec3(0));
  std::vector<std::array<double, 3>> angle(nf, {0, 0, 0});
  for (std::size_t f = 0; f < nf; ++f) {
    Vec3 p[3];
    for (int k = 0; k < 3; ++k) p[k] = Vec3(soup.positions[soup.triangles[f][k]]);
    const Vec3 n = glm::cross(p[1] - p[0], p[2] - p[0]);
    const double len = glm::length(n);
    if (len > 0 && std::isfinite(len)) faceN[f] = n / len;
    for (int k = 0; k < 3; ++k) {
      const Vec3 a = p[(k + 1) % 3] - p[k], b = p[(k + 2) % 3] - p[k];
      const double la = glm::length(a), lb = glm::length(b);
      if (la > 0 && lb > 0) angle[f][k] = std::acos(std::clamp(glm::dot(a, b) / (la * lb), -1.0, 1.0));
    }
  }

  // Corners that share a vertex across a smooth edge are one output vertex. An edge a -> b
  // joins its two faces only if exactly one face runs a -> b and exactly one b -> a.
  const double cosCrease = std::cos(creaseDeg * std::numbers::pi / 180.0);
  const CornerIndex index(soup);
  UnionFind uf(3 * nf);
  for (std::uint32_t corner = 0; corner < 3 * nf; ++corner) {
    const std::uint32_t a = soup.triangles[corner / 3][corner % 3], b = index.next(corner);
    if (a >= b) continue;  // each undirected edge once
    if (index.directedCount(a, b) != 1 || index.directedCount(b, a) != 1) continue;
    const std::uint32_t twin = index.findDirected(b, a);
    const std::uint32_t f = corner / 3, g = twin / 3;
    const int kf = int(corner % 3), kg = int(twin % 3);
    if (f == g) continue;
    // A degenerate face stays apart: joining it could bridge a crease through it.
    if (faceN[f] == Vec3(0) || faceN[g] == Vec3(0)) continue;
    if (glm::dot(faceN[f], faceN[g]) < cosCrease - 1e-12) continue;
    // Face f runs a -> b at corner kf; face g runs b -> a at corner kg.
    uf.unite(3 * f + kf, 3 * g + (kg + 1) % 3);            // vertex a
    uf.unite(3 * f + (kf + 1) % 3, 3 * g + kg);            // vertex b
  }

  CreaseNormals out;
  out.soup.triangles.resize(nf);
  std::vector<std::uint32_t> vertexOfRoot(3 * nf, ~0u);
  std::vector<Vec3> sum;
  for (std::size_t c = 0; c < 3 * nf; ++c) {
    const std::uint32_t root = uf.find(std::uint32_t(c));
    std::uint32_t& v = vertexOfRoot[root];
    const std::uint32_t src = soup.triangles[c / 3][c % 3];
    if (v == ~0u) {
      v = std::uint32_t(out.soup.positions.size());
      out.soup.positions.push_back(soup.positions[src]);
      out.sourceVertex.push_back(src);
      sum.emplace_back(0);
    }
    out.soup.triangles[c / 3][c % 3] = v;
    sum[v] += angle[c / 3][c % 3] * faceN[c / 3];
  }
  out.normals.resize(sum.size());
  for (std::size_t v = 0; v < sum.size(); ++v) {
    const double len = glm::length(sum[v]);
    out.normals[v] = len > 1e-300 && std::isfinite(len) ? glm::vec3(sum[v] / len) : glm::vec3(0, 0, 1);
    // Re-normalize in float: exporters (glTF) require unit length to float precision.
    out.normals[v] = glm::normalize(out.normals[v]);
  }
  return out;
}

}  // namespace jz::surface

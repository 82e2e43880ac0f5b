#include "surface/primitives.h"

#include <cmath>
#include <algorithm>
#include <array>
#include <map>
#include <vector>

namespace jz::surface {

Mesh makeGrid(int n, double size, double jitter) {
  std::vector<Vec3> pos;
  std::vector<std::array<VertexId, 3>> tris;
  const double h = size / n;
  std::uint32_t state = 12345u;
  auto rnd = [&]() {  // xorshift: deterministic across platforms
    state ^= state << 13;
    state ^= state >> 17;
    state ^= state << 5;
    return double(state) / 4294967296.0 * 2.0 - 1.0;
  };
  for (int j = 0; j <= n; ++j)
    for (int i = 0; i <= n; ++i) {
      Vec3 p(-size / 2 + i * h, -size / 2 + j * h, 0);
      if (jitter > 0 && i > 0 && j > 0 && i < n && j < n) {
        p.x += jitter * h * rnd();
        p.y += jitter * h * rnd();
      }
      pos.push_back(p);
    }
  auto id = [&](int i, int j) { return j * (n + 1) + i; };
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      // Alternate the diagonal so the grid has no preferred direction.
      if ((i + j) % 2 == 0) {
        tris.push_back({id(i, j), id(i + 1, j), id(i + 1, j + 1)});
        tris.push_back({id(i, j), id(i + 1, j + 1), id(i, j + 1)});
      } else {
        tris.push_back({id(i, j), id(i + 1, j), id(i, j + 1)});
        tris.push_back({id(i + 1, j), id(i + 1, j + 1), id(i, j + 1)});
      }
    }
  return Mesh::fromTriangles(pos, tris);
}

Mesh makeTorus(double R, double r, int n, int m) {
  std::vector<Vec3> pos;
  std::vector<std::array<VertexId, 3>> tris;
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < m; ++j) {
      const double u = 2 * kPi * i / n, v = 2 * kPi * j / m;
      pos.emplace_back((R + r * std::cos(v)) * std::cos(u), (R + r * std::cos(v)) * std::sin(u), r * std::sin(v));
    }
  auto id = [&](int i, int j) { return ((i + n) % n) * m + (j + m) % m; };
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < m; ++j) {
      // Counter-clockwise seen from outside: u runs around z, v around the tube.
      tris.push_back({id(i, j), id(i + 1, j), id(i + 1, j + 1)});
      tris.push_back({id(i, j), id(i + 1, j + 1), id(i, j + 1)});
    }
  return Mesh::fromTriangles(pos, tris);
}

Mesh makeIcosphere(int level, double radius) {
  const double t = (1.0 + std::sqrt(5.0)) / 2.0;
  std::vector<Vec3> pos = {{-1, t, 0}, {1, t, 0}, {-1, -t, 0}, {1, -t, 0}, {0, -1, t}, {0, 1, t},
                           {0, -1, -t}, {0, 1, -t}, {t, 0, -1}, {t, 0, 1}, {-t, 0, -1}, {-t, 0, 1}};
  for (Vec3& p : pos) p = glm::normalize(p);
  std::vector<std::array<VertexId, 3>> tris = {
      {0, 11, 5}, {0, 5, 1}, {0, 1, 7}, {0, 7, 10}, {0, 10, 11}, {1, 5, 9}, {5, 11, 4},
      {11, 10, 2}, {10, 7, 6}, {7, 1, 8}, {3, 9, 4}, {3, 4, 2}, {3, 2, 6}, {3, 6, 8},
      {3, 8, 9}, {4, 9, 5}, {2, 4, 11}, {6, 2, 10}, {8, 6, 7}, {9, 8, 1}};
  for (int l = 0; l < level; ++l) {
    std::map<std::pair<int, int>, int> mid;
    auto midpoint = [&](int a, int b) {
      const auto key = std::make_pair(std::min(a, b), std::max(a, b));
      auto it = mid.find(key);
      if (it != mid.end()) return it->second;
      pos.push_back(glm::normalize(pos[a] + pos[b]));
      mid[key] = int(pos.size()) - 1;
      return int(pos.size()) - 1;
    };
    std::vector<std::array<VertexId, 3>> next;
    next.reserve(tris.size() * 4);
    for (const auto& f : tris) {
      const int a = midpoint(f[0], f[1]), b = midpoint(f[1], f[2]), c = midpoint(f[2], f[0]);
      next.push_back({f[0], a, c});
      next.push_back({f[1], b, a});
      next.push_back({f[2], c, b});
      next.push_back({a, b, c});
    }
    tris.swap(next);
  }
  for (Vec3& p : pos) p *= radius;
  return Mesh::fromTriangles(pos, tris);
}

Mesh makeGeodesicSphere(int frequency, double radius) {
  const int n = std::max(frequency, 1);
  const double t = (1.0 + std::sqrt(5.0)) / 2.0;
  const Vec3 ico[12] = {{-1, t, 0}, {1, t, 0}, {-1, -t, 0}, {1, -t, 0}, {0, -1, t}, {0, 1, t},
                        {0, -1, -t}, {0, 1, -t}, {t, 0, -1}, {t, 0, 1}, {-t, 0, -1}, {-t, 0, 1}};
  const int faces[20][3] = {{0, 11, 5}, {0, 5, 1},  {0, 1, 7},   {0, 7, 10}, {0, 10, 11},
                            {1, 5, 9},  {5, 11, 4}, {11, 10, 2}, {10, 7, 6}, {7, 1, 8},
                            {3, 9, 4},  {3, 4, 2},  {3, 2, 6},   {3, 6, 8},  {3, 8, 9},
                            {4, 9, 5},  {2, 4, 11}, {6, 2, 10},  {8, 6, 7},  {9, 8, 1}};
  std::vector<Vec3> pos;
  std::vector<std::array<VertexId, 3>> tris;
  // A grid point is a weighted sum of icosahedron corners, summed in corner order, so the
  // same point computed from two faces has the same bits and welds exactly.
  std::map<std::array<double, 3>, VertexId> index;
  auto vertex = [&](std::array<std::pair<int, int>, 3> w) {
    std::sort(w.begin(), w.end());
    Vec3 p(0);
    for (auto [corner, weight] : w)
      if (weight) p += double(weight) * ico[corner];
    p = glm::normalize(p) * radius;
    const std::array<double, 3> key{p.x, p.y, p.z};
    auto [it, fresh] = index.try_emplace(key, VertexId(pos.size()));
    if (fresh) pos.push_back(p);
    return it->second;
  };
  for (const auto& f : faces) {
    int a = f[0], b = f[1], c = f[2];
    const Vec3 centroid = ico[a] + ico[b] + ico[c];
    if (glm::dot(glm::cross(ico[b] - ico[a], ico[c] - ico[a]), centroid) < 0) std::swap(b, c);
    std::vector<VertexId> grid(std::size_t((n + 1) * (n + 1)));
    for (int i = 0; i <= n; ++i)
      for (int j = 0; i + j <= n; ++j) grid[std::size_t(i * (n + 1) + j)] = vertex({{{a, n - i - j}, {b, i}, {c, j}}});
    auto at = [&](int i, int j) { return grid[std::size_t(i * (n + 1) + j)]; };
    for (int i = 0; i < n; ++i)
      for (int j = 0; i + j < n; ++j) {
        tris.push_back({at(i, j), at(i + 1, j), at(i, j + 1)});
        if (i + j < n - 1) tris.push_back({at(i + 1, j), at(i + 1, j + 1), at(i, j + 1)});
      }
  }
  return Mesh::fromTriangles(pos, tris);
}

}  // namespace jz::surface

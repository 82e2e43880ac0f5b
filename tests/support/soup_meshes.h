#pragma once
// Test and benchmark meshes as TriangleSoup, header-only so tests (which compile only
// test_support.cpp from this folder) and bench/bench_meshes.cpp share one implementation:
// a geodesic icosphere of 20 n^2 faces and a tiny OBJ reader (v and f lines only).
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "core/error.h"
#include "core/triangle_soup.h"

namespace jz::test {

/// Unit sphere (times radius) from an icosahedron whose edges are cut into frequency parts:
/// 20 * frequency^2 faces, counter-clockwise seen from outside, vertices shared (welded).
inline TriangleSoup icosphere(int frequency, double radius = 1.0) {
  const int n = std::max(frequency, 1);
  const double t = (1.0 + std::sqrt(5.0)) / 2.0;
  const Vec3 ico[12] = {{-1, t, 0}, {1, t, 0}, {-1, -t, 0}, {1, -t, 0}, {0, -1, t}, {0, 1, t},
                        {0, -1, -t}, {0, 1, -t}, {t, 0, -1}, {t, 0, 1}, {-t, 0, -1}, {-t, 0, 1}};
  const int faces[20][3] = {{0, 11, 5}, {0, 5, 1},  {0, 1, 7},   {0, 7, 10}, {0, 10, 11},
                            {1, 5, 9},  {5, 11, 4}, {11, 10, 2}, {10, 7, 6}, {7, 1, 8},
                            {3, 9, 4},  {3, 4, 2},  {3, 2, 6},   {3, 6, 8},  {3, 8, 9},
                            {4, 9, 5},  {2, 4, 11}, {6, 2, 10},  {8, 6, 7},  {9, 8, 1}};
  TriangleSoup soup;
  // A grid point is a weighted sum of icosahedron corners, summed in corner order, so the
  // same point computed from two faces has the same bits and welds exactly.
  std::map<std::array<double, 3>, std::uint32_t> index;
  auto vertex = [&](std::array<std::pair<int, int>, 3> w) {
    std::sort(w.begin(), w.end());
    Vec3 p(0);
    for (auto [corner, weight] : w)
      if (weight) p += double(weight) * ico[corner];
    p = glm::normalize(p) * radius;
    const std::array<double, 3> key{p.x, p.y, p.z};
    auto [it, fresh] = index.try_emplace(key, std::uint32_t(soup.positions.size()));
    if (fresh) soup.positions.emplace_back(p);
    return it->second;
  };
  for (const auto& f : faces) {
    int a = f[0], b = f[1], c = f[2];
    const Vec3 centroid = ico[a] + ico[b] + ico[c];
    if (glm::dot(glm::cross(ico[b] - ico[a], ico[c] - ico[a]), centroid) < 0) std::swap(b, c);
    std::vector<std::uint32_t> grid((n + 1) * (n + 1));
    for (int i = 0; i <= n; ++i)
      for (int j = 0; i + j <= n; ++j)
        grid[i * (n + 1) + j] = vertex({{{a, n - i - j}, {b, i}, {c, j}}});
    auto at = [&](int i, int j) { return grid[i * (n + 1) + j]; };
    for (int i = 0; i < n; ++i)
      for (int j = 0; i + j < n; ++j) {
        soup.triangles.emplace_back(at(i, j), at(i + 1, j), at(i, j + 1));
        if (i + j < n - 1)
          soup.triangles.emplace_back(at(i + 1, j), at(i + 1, j + 1), at(i, j + 1));
      }
  }
  return soup;
}

/// An icosphere with about faces faces (the nearest 20 n^2).
inline TriangleSoup icosphereWithFaces(std::size_t faces, double radius = 1.0) {
  const int n = std::max(1, int(std::lround(std::sqrt(double(faces) / 20.0))));
  return icosphere(n, radius);
}

/// Reads the v and f lines of an OBJ (f: 1-based or negative indices, v/vt/vn forms,
/// polygons fanned into triangles); everything else is ignored.
/// Throws jz::Error(IoError) if the file cannot be opened, ParseError for bad lines.
inline TriangleSoup loadObjSoup(const std::filesystem::path& path) {
  std::ifstream in(path);
  if (!in) throw Error(ErrorCode::IoError, path.string() + ": cannot open");
  TriangleSoup soup;
  std::string line;
  int lineNo = 0;
  auto fail = [&](const std::string& why) {
    throw Error(ErrorCode::ParseError, path.string() + ":" + std::to_string(lineNo) + ": " + why);
  };
  while (std::getline(in, line)) {
    ++lineNo;
    std::istringstream ss(line);
    std::string tag;
    ss >> tag;
    if (tag == "v") {
      glm::vec3 p;
      if (!(ss >> p.x >> p.y >> p.z)) fail("vertex needs three coordinates");
      soup.positions.push_back(p);
    } else if (tag == "f") {
      std::vector<std::uint32_t> poly;
      std::string tok;
      while (ss >> tok) {
        long i = 0;
        try {
          i = std::stol(tok.substr(0, tok.find('/')));
        } catch (const std::exception&) {
          fail("bad face index '" + tok + "'");
        }
        const long count = long(soup.positions.size());
        const long k = i < 0 ? count + i : i - 1;
        if (i == 0 || k < 0 || k >= count) fail("face index out of range");
        poly.push_back(std::uint32_t(k));
      }
      if (poly.size() < 3) fail("face needs three vertices");
      for (std::size_t k = 1; k + 1 < poly.size(); ++k)
        soup.triangles.emplace_back(poly[0], poly[k], poly[k + 1]);
    }
  }
  return soup;
}

/// Bounding box of the soup's vertices.
inline Box3 bounds(const TriangleSoup& soup) {
  Box3 box;
  for (const glm::vec3& p : soup.positions) box.extend(Vec3(p));
  return box;
}

}  // namespace jz::test

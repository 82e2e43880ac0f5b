#pragma once
// Test and benchmark meshes as TriangleSoup, header-only so tests (which compile only
// test_support.cpp from this folder) and bench/bench_meshes.cpp share one implementation:
// a geodesic icosphere of 20 n^2 faces, and mesh files through the library's reader.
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
#include "io/mesh_io.h"
#include "surface/primitives.h"

namespace jz::test {

/// surface::makeGeodesicSphere as a soup: 20 * frequency^2 faces.
inline TriangleSoup icosphere(int frequency, double radius = 1.0) {
  return surface::makeGeodesicSphere(frequency, radius).toSoup();
}

/// An icosphere with about faces faces (the nearest 20 n^2).
inline TriangleSoup icosphereWithFaces(std::size_t faces, double radius = 1.0) {
  const int n = std::max(1, int(std::lround(std::sqrt(double(faces) / 20.0))));
  return icosphere(n, radius);
}

/// A mesh file read by the library's strict reader (io/mesh_io.h), as a soup: tests and
/// benchmarks read meshes the way the product does.
inline TriangleSoup loadObjSoup(const std::filesystem::path& path) { return io::readMesh(path).toSoup(); }

/// Bounding box of the soup's vertices.
inline Box3 bounds(const TriangleSoup& soup) {
  Box3 box;
  for (const glm::vec3& p : soup.positions) box.extend(Vec3(p));
  return box;
}

}  // namespace jz::test

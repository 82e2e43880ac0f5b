#pragma once
// Independent checks used by the cutting tests: face sets compared by exact positions.
#include <algorithm>
#include <array>
#include <vector>

#include "surface/mesh.h"

namespace jz::test {

using FaceKey = std::array<double, 9>;

/// The face whose centroid is nearest to p (a linear scan: for tests).
inline surface::FaceId nearestFace(const surface::Mesh& m, const Vec3& p) {
  surface::FaceId best = 0;
  double bd = 1e300;
  for (std::size_t f = 0; f < m.faceCount(); ++f) {
    const auto q = m.facePositions(surface::FaceId(f));
    const double d = glm::length((q[0] + q[1] + q[2]) / 3.0 - p);
    if (d < bd) bd = d, best = surface::FaceId(f);
  }
  return best;
}

/// A face as its three positions, rotated so the smallest vertex comes first (orientation
/// kept): two meshes with the same face in different vertex numbering give the same key.
inline FaceKey faceKey(const surface::Mesh& m, surface::FaceId f) {
  const auto p = m.facePositions(f);
  int first = 0;
  auto less = [](const Vec3& a, const Vec3& b) {
    return std::tie(a.x, a.y, a.z) < std::tie(b.x, b.y, b.z);
  };
  for (int k = 1; k < 3; ++k)
    if (less(p[k], p[first])) first = k;
  FaceKey key{};
  for (int k = 0; k < 3; ++k) {
    const Vec3& q = p[(first + k) % 3];
    key[3 * k] = q.x;
    key[3 * k + 1] = q.y;
    key[3 * k + 2] = q.z;
  }
  return key;
}

inline std::vector<FaceKey> faceKeys(const surface::Mesh& m) {
  std::vector<FaceKey> keys;
  for (std::size_t f = 0; f < m.faceCount(); ++f) keys.push_back(faceKey(m, surface::FaceId(f)));
  std::sort(keys.begin(), keys.end());
  return keys;
}

inline double totalArea(const surface::Mesh& m) {
  double a = 0;
  for (std::size_t f = 0; f < m.faceCount(); ++f) a += m.faceArea(surface::FaceId(f));
  return a;
}

}  // namespace jz::test

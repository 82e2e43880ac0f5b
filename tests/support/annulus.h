#pragma once
// A flat sheet with a circular hole (an annulus in z = 0, seen counter-clockwise from +z):
// the simplest cut paper, with known rims (the look and shell tests use it).
#include <cmath>
#include <numbers>

#include "core/triangle_soup.h"

namespace jz::test {

/// Rings of `segments` vertices at radii from inner to outer (rings + 1 circles); the inner
/// circle is the hole's rim, the outer one the sheet's border.
inline TriangleSoup annulus(double inner, double outer, int segments = 64, int rings = 6) {
  TriangleSoup s;
  for (int r = 0; r <= rings; ++r) {
    const double rad = inner + (outer - inner) * r / rings;
    for (int k = 0; k < segments; ++k) {
      const double a = 2 * std::numbers::pi * k / segments;
      s.positions.emplace_back(rad * std::cos(a), rad * std::sin(a), 0.0);
    }
  }
  auto at = [&](int r, int k) { return std::uint32_t(r * segments + (k % segments)); };
  for (int r = 0; r < rings; ++r)
    for (int k = 0; k < segments; ++k) {
      // Outwards then around: counter-clockwise seen from +z.
      s.triangles.emplace_back(at(r, k), at(r + 1, k + 1), at(r, k + 1));
      s.triangles.emplace_back(at(r, k), at(r + 1, k), at(r + 1, k + 1));
    }
  return s;
}

}  // namespace jz::test

#pragma once
// A sheet whose two halves are mirror images in shape (even in x) but not in their faces (the
// right half's inner vertices jittered): the test of a mirror partner that must cut its
// original's layout reflected, not a layout of its own region.
#include <array>
#include <cmath>
#include <vector>

#include "cow_strokes.h"
#include "mesh_checks.h"
#include "scene/scene.h"
#include "surface/mesh.h"
#include "test_support.h"

namespace jz::test {

inline constexpr int kN = 30, kM = 18;
inline constexpr double kH = 1.0 / kN;

// Even in x, with a bump on each side where the patterns go (charts of a curved region
// depend on which faces the region holds).
inline double height(double x, double y) {
  const double bx = std::abs(x) - 0.5, by = y - 0.05;
  return 0.3 * x * x + 0.15 * y + 0.2 * y * y * y + 0.08 * std::exp(-(bx * bx + by * by) / 0.06);
}

// The surface z = height(x, y) (even in x) over [-1, 1] x [-0.6, 0.6]; right of x = 0 every
// inner vertex is moved by up to 0.35 of a cell in x and y (a fixed pseudo-random sequence),
// on the surface: the two halves are mirror images in shape but not in their faces.
inline surface::Mesh unevenSheet() {
  std::vector<Vec3> pos;
  auto vid = [&](int i, int j) { return (i + kN) * (2 * kM + 1) + (j + kM); };
  unsigned seed = 12345;
  auto jitter = [&] {
    seed = seed * 1103515245u + 12345u;
    return 0.35 * kH * (double((seed >> 8) % 2001) / 1000.0 - 1.0);
  };
  for (int i = -kN; i <= kN; ++i)
    for (int j = -kM; j <= kM; ++j) {
      double x = i * kH, y = j * kH;
      if (i > 0 && i < kN && std::abs(j) < kM) x += jitter(), y += jitter();
      pos.push_back({x, y, height(x, y)});
    }
  std::vector<std::array<int, 3>> tris;
  for (int i = -kN; i < kN; ++i)
    for (int j = -kM; j < kM; ++j) {
      const int a = vid(i, j), b = vid(i + 1, j), c = vid(i + 1, j + 1), d = vid(i, j + 1);
      tris.push_back({a, b, c});
      tris.push_back({a, c, d});
    }
  return surface::Mesh::fromTriangles(pos, tris);
}

inline scene::Anchor onSheet(const surface::Mesh& m, double x, double y) {
  return test::nearestAnchor(m, {x, y, height(x, y)});
}

// A crescent-region filling a drawn boundary on the left half.
inline scene::Placement filledRegion(const surface::Mesh& m) {
  scene::Placement p;
  p.pattern = "crescent-region";
  p.params = {{"d_s", 0.06}, {"l_cs", 0.08}, {"l_w", 0.022}, {"gap", 0.018}, {"camber", 0.3}};
  p.region.mode = scene::RegionMode::Boundary;
  for (int k = 0; k < 9; ++k) {
    const double t = 2 * M_PI * k / 9;
    p.region.boundary.push_back(onSheet(m, -0.5 + 0.3 * std::cos(t), 0.1 + 0.25 * std::sin(t)));
  }
  p.anchor = onSheet(m, -0.5, 0.1);
  return p;
}

// The mirror plane x = 0, given.
inline scene::MirrorSpec planeX() {
  scene::MirrorSpec s;
  s.plane = scene::MirrorPlaneKind::Given;
  s.normal = {1, 0, 0};
  return s;
}

}  // namespace jz::test

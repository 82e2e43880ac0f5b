#pragma once
// Curves drawn on the cow (tests/data/cgal_cow.obj; y up, head towards +x), as surface points:
// what the drawn-region tests (strip, boundary: paper §4.2) place their curves with. The 3D
// points were found by casting rays at the model; each becomes the nearest surface point.
#include <limits>
#include <vector>

#include "scene/scene.h"
#include "surface/mesh.h"
#include "surface/triangle_geometry.h"

namespace jz::test {

/// The surface point of mesh nearest to p (every face: O(mesh)), as a scene anchor (face +
/// barycentric in the mesh's canonical corner order).
inline scene::Anchor nearestAnchor(const surface::Mesh& m, const Vec3& p) {
  scene::SurfaceAnchor best;
  double bd = std::numeric_limits<double>::max();
  for (std::size_t f = 0; f < m.faceCount(); ++f) {
    const auto q = m.facePositions(int(f));
    Vec3 bary;
    const double d = glm::length(surface::closestPointOnTriangle(p, q[0], q[1], q[2], &bary) - p);
    if (d < bd) bd = d, best = {int(f), bary};
  }
  scene::Anchor a;
  a.surface = best;
  return a;
}

inline std::vector<scene::Anchor> nearestAnchors(const surface::Mesh& m, const std::vector<Vec3>& pts) {
  std::vector<scene::Anchor> out;
  for (const Vec3& p : pts) out.push_back(nearestAnchor(m, p));
  return out;
}

/// Along the cow's back, tail to neck.
inline std::vector<scene::Anchor> cowBack(const surface::Mesh& m) {
  return nearestAnchors(m, {{-0.25, 0.2148, 0.01}, {-0.12, 0.2055, 0.012}, {0.0, 0.2043, 0.01}, {0.12, 0.2097, 0.011}});
}
/// A closed loop on the left flank (a seed inside it: cowFlankSeed).
inline std::vector<scene::Anchor> cowFlankLoop(const surface::Mesh& m) {
  return nearestAnchors(m, {{0.07, 0.07, 0.1148}, {0.0286, 0.113, 0.0981}, {-0.0645, 0.1236, 0.1006},
                            {-0.1391, 0.0939, 0.1301}, {-0.1391, 0.0461, 0.1547}, {-0.0645, 0.0164, 0.1456},
                            {0.0286, 0.027, 0.1213}});
}
inline scene::Anchor cowFlankSeed(const surface::Mesh& m) { return nearestAnchor(m, {-0.04, 0.07, 0.127}); }
/// Down the front left leg.
inline std::vector<scene::Anchor> cowLeg(const surface::Mesh& m) {
  return nearestAnchors(m, {{0.1, -0.05, 0.1151}, {0.1, -0.1, 0.1069}, {0.1, -0.15, 0.096}, {0.1, -0.2, 0.0892}});
}

}  // namespace jz::test

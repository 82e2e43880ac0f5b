#include "placements.h"

#include "mesh_checks.h"

namespace jz::test {

scene::Placement placementOf(const std::string& pattern, double scale) {
  scene::Placement p;
  p.pattern = pattern;
  p.scale = scale;
  return p;
}

scene::SurfaceAnchor anchorToward(const surface::Mesh& sphere, const Vec3& dir) {
  return {nearestFace(sphere, glm::normalize(dir)), Vec3(1.0 / 3)};
}

scene::Placement randomPlacement(std::mt19937& rng, double diag, double minScale, double scaleSpan) {
  static const char* patterns[] = {"eye1", "circular", "flower", "nose", "mouth", "eye2"};
  std::uniform_real_distribution<double> u(0, 1);
  scene::Placement p;
  p.pattern = patterns[rng() % 6];
  p.scale = diag * (minScale + scaleSpan * u(rng));
  p.rotationDeg = 360 * u(rng);
  return p;
}

}  // namespace jz::test

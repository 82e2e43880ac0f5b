#include "pattern/triangle_motif.h"

#include "core/error.h"

namespace jz::pattern {

geom2::Loop triangleMotif(double baseWidth, double height) {
  JZ_ASSERT(baseWidth > 0 && height > 0, "triangle needs w_t > 0 and h_t > 0");
  return {Vec2(-0.5 * baseWidth, 0), Vec2(0.5 * baseWidth, 0), Vec2(0, height)};
}

geom2::Loop triangleAt(const Vec2& base, const Vec2& up, double baseWidth, double height) {
  JZ_ASSERT(baseWidth > 0 && height > 0, "triangle needs w_t > 0 and h_t > 0");
  const Vec2 side(up.y, -up.x);  // up rotated clockwise: the base runs left -> right
  return {base - 0.5 * baseWidth * side, base + 0.5 * baseWidth * side, base + height * up};
}

}  // namespace jz::pattern

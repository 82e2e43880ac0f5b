#pragma once
// Math aliases shared by every module. Geometry is double precision (GLM); GPU-facing data is
// float. Eigen is used for linear algebra (param/), GLM for small fixed-size vectors.
#include <glm/glm.hpp>
#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/type_ptr.hpp>

#include <cstdint>
#include <numbers>

namespace jz {

using Vec2 = glm::dvec2;
using Vec3 = glm::dvec3;
using Vec4 = glm::dvec4;
using Mat3 = glm::dmat3;
using Mat4 = glm::dmat4;
using Vec3f = glm::vec3;

inline constexpr double kPi = std::numbers::pi;

/// z-component of the 2D cross product a x b (twice the signed area of (0, a, b)).
inline double cross2(const Vec2& a, const Vec2& b) { return a.x * b.y - a.y * b.x; }

/// Rotate v by angle (radians) counter-clockwise.
inline Vec2 rotate2(const Vec2& v, double angle) {
  const double c = std::cos(angle), s = std::sin(angle);
  return {c * v.x - s * v.y, s * v.x + c * v.y};
}

/// Axis-aligned bounding box in 3D.
struct Box3 {
  Vec3 lo{std::numeric_limits<double>::max()};
  Vec3 hi{std::numeric_limits<double>::lowest()};
  void extend(const Vec3& p) {
    lo = glm::min(lo, p);
    hi = glm::max(hi, p);
  }
  [[nodiscard]] bool empty() const { return lo.x > hi.x; }
  [[nodiscard]] Vec3 center() const { return 0.5 * (lo + hi); }
  [[nodiscard]] double diagonal() const { return empty() ? 0.0 : glm::length(hi - lo); }
};

}  // namespace jz

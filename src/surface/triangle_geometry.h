#pragma once
// Exact per-triangle primitives shared by the CPU twins of the compute kernels (picking,
// distances) and by region growing. compute/*.comp implement the same formulas in GLSL.
#include <optional>

#include "core/math.h"

namespace jz::surface {

/// Closest point on triangle (a, b, c) to p (Ericson, Real-Time Collision Detection §5.1.5).
/// Returns the point; bary receives its barycentric coordinates (sum 1, all >= 0).
Vec3 closestPointOnTriangle(const Vec3& p, const Vec3& a, const Vec3& b, const Vec3& c,
                            Vec3* bary = nullptr);

/// Distance from p to triangle (a, b, c).
inline double pointTriangleDistance(const Vec3& p, const Vec3& a, const Vec3& b,
                                    const Vec3& c) {
  return glm::length(p - closestPointOnTriangle(p, a, b, c));
}

/// Area of triangle (a, b, c); Mesh::faceArea is this of facePositions.
inline double triangleArea(const Vec3& a, const Vec3& b, const Vec3& c) {
  return 0.5 * glm::length(glm::cross(b - a, c - a));
}

struct RayHit {
  double t = 0;  // ray parameter (distance along a unit direction)
  double u = 0;  // barycentric weight of b
  double v = 0;  // barycentric weight of c
};

/// Möller–Trumbore ray/triangle intersection, both sides (the paper is two-sided).
std::optional<RayHit> intersectRayTriangle(const Vec3& origin, const Vec3& dir, const Vec3& a,
                                           const Vec3& b, const Vec3& c);

}  // namespace jz::surface

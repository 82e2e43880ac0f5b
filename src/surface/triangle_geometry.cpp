#include "surface/triangle_geometry.h"

#include <cmath>

namespace jz::surface {

Vec3 closestPointOnTriangle(const Vec3& p, const Vec3& a, const Vec3& b, const Vec3& c,
                            Vec3* bary) {
  // Voronoi-region walk of Ericson §5.1.5; each early return is one feature of the triangle.
  const Vec3 ab = b - a, ac = c - a, ap = p - a;
  const double d1 = glm::dot(ab, ap), d2 = glm::dot(ac, ap);
  auto out = [&](double wa, double wb, double wc) {
    if (bary) *bary = Vec3(wa, wb, wc);
    return wa * a + wb * b + wc * c;
  };
  if (d1 <= 0 && d2 <= 0) return out(1, 0, 0);
  const Vec3 bp = p - b;
  const double d3 = glm::dot(ab, bp), d4 = glm::dot(ac, bp);
  if (d3 >= 0 && d4 <= d3) return out(0, 1, 0);
  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0 && d1 >= 0 && d3 <= 0) {
    const double v = d1 / (d1 - d3);
    return out(1 - v, v, 0);
  }
  const Vec3 cp = p - c;
  const double d5 = glm::dot(ab, cp), d6 = glm::dot(ac, cp);
  if (d6 >= 0 && d5 <= d6) return out(0, 0, 1);
  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0 && d2 >= 0 && d6 <= 0) {
    const double w = d2 / (d2 - d6);
    return out(1 - w, 0, w);
  }
  const double va = d3 * d6 - d5 * d4;
  if (va <= 0 && (d4 - d3) >= 0 && (d5 - d6) >= 0) {
    const double w = (d4 - d3) / ((d4 - d3) + (d5 - d6));
    return out(0, 1 - w, w);
  }
  const double sum = va + vb + vc;
  if (!(sum > 0)) return out(1, 0, 0);  // degenerate triangle: fall back to a vertex
  const double denom = 1.0 / sum;
  const double v = vb * denom, w = vc * denom;
  return out(1 - v - w, v, w);
}

std::optional<RayHit> intersectRayTriangle(const Vec3& origin, const Vec3& dir, const Vec3& a,
                                           const Vec3& b, const Vec3& c) {
  const Vec3 e1 = b - a, e2 = c - a;
  const Vec3 pv = glm::cross(dir, e2);
  const double det = glm::dot(e1, pv);
  const double scale = glm::length(e1) * glm::length(e2);
  if (std::abs(det) <= 1e-14 * scale) return std::nullopt;  // parallel or degenerate
  const double inv = 1.0 / det;
  const Vec3 tv = origin - a;
  const double u = glm::dot(tv, pv) * inv;
  if (u < 0 || u > 1) return std::nullopt;
  const Vec3 qv = glm::cross(tv, e1);
  const double v = glm::dot(dir, qv) * inv;
  if (v < 0 || u + v > 1) return std::nullopt;
  const double t = glm::dot(e2, qv) * inv;
  if (t <= 0) return std::nullopt;
  return RayHit{t, u, v};
}

}  // namespace jz::surface

#include "view/camera.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <tuple>

namespace jz {

Vec3 Camera::unproject(double col, double row, double depth) const {
  const Vec2 ndc = pixelToNdc(col, row);
  const Vec4 h = glm::inverse(viewProjection()) * Vec4(ndc.x, ndc.y, depth, 1.0);
  return Vec3(h) / h.w;
}

Ray Camera::rayThroughPixel(double col, double row) const {
  const Vec3 p = unproject(col, row, 0.5);
  return {eye, glm::normalize(p - eye)};
}

Vec3 Camera::project(const Vec3& world) const {
  const Vec4 h = viewProjection() * Vec4(world, 1.0);
  const Vec3 ndc = Vec3(h) / h.w;
  return {(ndc.x + 1.0) * 0.5 * width - 0.5, (ndc.y + 1.0) * 0.5 * height - 0.5, ndc.z};
}

Vec3 Camera::screenUp() const {
  const Vec3 f = forward();
  const Vec3 right = glm::normalize(glm::cross(f, up));
  return glm::normalize(glm::cross(right, f));
}

Camera Camera::framing(const Box3& box, const Vec3& dir, int width, int height,
                       double fovYDeg, const Vec3& up) {
  Camera c;
  c.width = width;
  c.height = height;
  c.fovYDeg = fovYDeg;
  c.up = up;
  const double radius = 0.5 * box.diagonal();
  const double halfFov = glm::radians(fovYDeg) * 0.5;
  const double halfFovX = std::atan(std::tan(halfFov) * double(width) / double(height));
  const double dist = radius / std::sin(std::min(halfFov, halfFovX)) * 1.02;
  c.target = box.center();
  c.eye = c.target + glm::normalize(dir) * dist;
  std::tie(c.nearPlane, c.farPlane) = holdingPlanes(dist, box.diagonal());
  return c;
}

std::pair<double, double> Camera::holdingPlanes(double dist, double diag) {
  // A D32 depth buffer resolves about z^2 / near * 2^-24 at depth z: near = diag / 100 keeps
  // that below 1e-5 of the diagonal at the framing distance (picking reads depth), and grows
  // with the distance for eyes far away.
  const double scale = std::max(diag, 1e-12);
  const double nearPlane = 0.01 * scale * std::max(1.0, dist / (4 * scale));
  const double farPlane = 4 * (dist + scale);
  return {nearPlane, farPlane};
}

Camera Camera::withPlanesFitting(const Box3& box) const {
  Camera c = *this;
  if (box.empty()) return c;
  const Vec3 f = forward();
  double lo = std::numeric_limits<double>::max(), hi = 0;
  for (int i = 0; i < 8; ++i) {
    const Vec3 corner((i & 1) ? box.hi.x : box.lo.x, (i & 2) ? box.hi.y : box.lo.y, (i & 4) ? box.hi.z : box.lo.z);
    const double z = glm::dot(corner - eye, f);
    lo = std::min(lo, z);
    hi = std::max(hi, z);
  }
  const double diag = std::max(box.diagonal(), 1e-12);
  c.nearPlane = std::max(0.9 * lo, 0.01 * diag);
  c.farPlane = std::max(1.1 * hi, c.nearPlane + diag);
  return c;
}

}  // namespace jz

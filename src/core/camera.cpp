#include "core/camera.h"

#include <algorithm>
#include <cmath>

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
  c.nearPlane = std::max(dist - radius * 1.5, dist * 1e-3);
  c.farPlane = dist + radius * 1.5;
  return c;
}

}  // namespace jz

#include "app/view_camera.h"

#include <algorithm>
#include <cmath>

#include "core/error.h"

namespace jz::app {

ViewCamera::ViewCamera(const Camera& camera, const Box3& modelBounds)
    : camera_(camera), bounds_(modelBounds) {
  // The turntable axis: the document camera's up, made unit (usually +y).
  if (glm::length(camera.up) > 0) worldUp_ = glm::normalize(camera.up);
}

void ViewCamera::resize(int width, int height) {
  camera_.width = std::max(1, width);
  camera_.height = std::max(1, height);
}

void ViewCamera::set(const Camera& camera) {
  const int w = camera_.width, h = camera_.height;
  camera_ = camera;
  resize(w, h);
}

void ViewCamera::fitClipPlanes() {
  // Near and far around the model, so depth precision follows the zoom.
  const double diag = std::max(bounds_.diagonal(), 1e-9);
  const double d = glm::length(camera_.eye - bounds_.center());
  camera_.nearPlane = std::max(1e-4 * diag, d - diag);
  camera_.farPlane = d + 2 * diag;
}

void ViewCamera::orbit(double dx, double dy) {
  const double perPixel = glm::radians(0.4);
  Vec3 offset = camera_.eye - camera_.target;
  const double dist = glm::length(offset);
  if (dist <= 0) return;
  // Yaw around the world up axis (Rodrigues).
  auto rotate = [](const Vec3& v, const Vec3& axis, double a) {
    return v * std::cos(a) + glm::cross(axis, v) * std::sin(a) +
           axis * glm::dot(axis, v) * (1 - std::cos(a));
  };
  offset = rotate(offset, worldUp_, -dx * perPixel);
  // Pitch around the screen right axis, stopping 1 degree short of the poles.
  const Vec3 dir = glm::normalize(offset);
  const double elevation = std::asin(std::clamp(glm::dot(dir, worldUp_), -1.0, 1.0));
  const double limit = glm::radians(89.0);
  const double pitch = std::clamp(elevation + dy * perPixel, -limit, limit) - elevation;
  Vec3 right = glm::cross(worldUp_, dir);
  if (glm::length(right) < 1e-9) right = glm::cross(camera_.up, dir);
  right = glm::normalize(right);
  offset = rotate(offset, right, -pitch);
  camera_.eye = camera_.target + offset;
  camera_.up = worldUp_;
  fitClipPlanes();
}

void ViewCamera::pan(double dx, double dy) {
  const Vec3 f = camera_.forward();
  const Vec3 right = glm::normalize(glm::cross(f, camera_.up));
  const Vec3 up = glm::cross(right, f);
  const double dist = glm::length(camera_.target - camera_.eye);
  const double perPixel = 2 * dist * std::tan(glm::radians(camera_.fovYDeg) / 2) / camera_.height;
  const Vec3 move = (-dx * right + dy * up) * perPixel;
  camera_.eye += move;
  camera_.target += move;
  fitClipPlanes();
}

void ViewCamera::zoom(double steps, const std::optional<Vec3>& pivot) {
  const double factor = std::pow(0.85, steps);
  const Vec3 p = pivot ? *pivot : camera_.target;
  // A homothety about p keeps p's image where it is and the view direction unchanged.
  const Vec3 eye = p + (camera_.eye - p) * factor;
  const Vec3 target = p + (camera_.target - p) * factor;
  const double diag = std::max(bounds_.diagonal(), 1e-9);
  const double d = glm::length(target - eye);
  if (d < 1e-4 * diag || d > 50 * diag) return;  // stop instead of passing through or away
  camera_.eye = eye;
  camera_.target = target;
  fitClipPlanes();
}

void ViewCamera::frameAll() {
  Vec3 dir = camera_.eye - camera_.target;
  if (glm::length(dir) <= 0) dir = {0, 0, 1};
  const int w = camera_.width, h = camera_.height;
  const double fov = camera_.fovYDeg;
  camera_ = Camera::framing(bounds_, glm::normalize(dir), w, h, fov, worldUp_);
  fitClipPlanes();
}

void ViewCamera::setNamedView(const std::string& name) {
  Vec3 dir;
  Vec3 up = worldUp_;
  if (name == "front") dir = {0, 0, 1};
  else if (name == "back") dir = {0, 0, -1};
  else if (name == "right") dir = {1, 0, 0};
  else if (name == "left") dir = {-1, 0, 0};
  else if (name == "top") dir = {0, 1, 0}, up = {0, 0, -1};
  else if (name == "bottom") dir = {0, -1, 0}, up = {0, 0, 1};
  else
    throw Error(ErrorCode::InvalidArgument, "unknown view '" + name +
                                                "' (known: front, back, left, right, top, bottom)");
  const int w = camera_.width, h = camera_.height;
  camera_ = Camera::framing(bounds_, dir, w, h, camera_.fovYDeg, up);
  fitClipPlanes();
}

}  // namespace jz::app

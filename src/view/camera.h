#pragma once
// Pinhole camera with Vulkan conventions: depth in [0, 1] (GLM_FORCE_DEPTH_ZERO_TO_ONE),
// projection Y flipped so row 0 is the top of the image, pixel centres at (col+0.5, row+0.5).
// These conventions are tested by unprojecting rendered depth (test_gpu_render) and shared by
// the renderer, the GPU picking kernel and the CPU twins, so a pixel means the same everywhere.
#include <utility>

#include "core/math.h"

namespace jz {

struct Ray {
  Vec3 origin;
  Vec3 direction;  // unit length
};

struct Camera {
  Vec3 eye{0, 0, 3};
  Vec3 target{0, 0, 0};
  Vec3 up{0, 1, 0};
  double fovYDeg = 35.0;  // vertical field of view, degrees
  int width = 1280;       // viewport the pixel anchors refer to, pixels
  int height = 720;
  double nearPlane = 0.01;
  double farPlane = 100.0;
  /// The planes were not given (a scene file without camera.near and camera.far): where the
  /// model is drawn they are fitted to it from the eye of the moment (withPlanesFitting).
  bool fitPlanes = false;
  bool operator==(const Camera&) const = default;

  [[nodiscard]] double aspect() const { return double(width) / double(height); }
  [[nodiscard]] Mat4 view() const { return glm::lookAt(eye, target, up); }
  /// Perspective projection, depth 0..1, Y flipped for Vulkan's top-left origin.
  [[nodiscard]] Mat4 projection() const {
    Mat4 p = glm::perspective(glm::radians(fovYDeg), aspect(), nearPlane, farPlane);
    p[1][1] *= -1.0;
    return p;
  }
  [[nodiscard]] Mat4 viewProjection() const { return projection() * view(); }

  /// Normalized device coordinates of the centre of pixel (col, row).
  [[nodiscard]] Vec2 pixelToNdc(double col, double row) const {
    return {(col + 0.5) / width * 2.0 - 1.0, (row + 0.5) / height * 2.0 - 1.0};
  }
  /// World point at pixel centre (col, row) with depth-buffer value depth in [0, 1].
  [[nodiscard]] Vec3 unproject(double col, double row, double depth) const;
  /// Ray from the eye through the centre of pixel (col, row).
  [[nodiscard]] Ray rayThroughPixel(double col, double row) const;
  /// Inverse of unproject: (col, row, depth) of a world point; integer col/row = pixel centre.
  [[nodiscard]] Vec3 project(const Vec3& world) const;
  /// Unit vector of the screen's up direction in world space.
  [[nodiscard]] Vec3 screenUp() const;
  /// Unit vector from the eye towards the target.
  [[nodiscard]] Vec3 forward() const { return glm::normalize(target - eye); }

  /// This camera with near and far fitted to box from its eye: near just short of the box's
  /// nearest point (a hundredth of the diagonal when the eye is inside the box), far past its
  /// farthest corner.
  [[nodiscard]] Camera withPlanesFitting(const Box3& box) const;

  /// Near and far planes for a camera at distance dist from the centre of a model of
  /// bounding-box diagonal diag that hold the model from any eye between a hundredth of the
  /// diagonal off its surface and several times dist: from the model's size, not the
  /// current distance, so that an eye moved closer (a camera track) does not clip it.
  static std::pair<double, double> holdingPlanes(double dist, double diag);

  /// A camera looking at a box from direction dir (world), framing it in the viewport; its
  /// planes are holdingPlanes.
  static Camera framing(const Box3& box, const Vec3& dir, int width, int height,
                        double fovYDeg = 35.0, const Vec3& up = {0, 1, 0});
};

}  // namespace jz

#pragma once
// The view camera of the viewer, moved like Blender's and MeshLab's: turntable orbit about
// the target around the world up axis, pan in the screen plane, zoom towards the point under
// the cursor, frame all, named views. It is not the document's camera (scene::Scene::camera),
// which orients the patterns: orbiting must never re-orient a placement.
#include <optional>
#include <string>

#include "core/math.h"
#include "view/camera.h"

namespace jz::app {

class ViewCamera {
 public:
  /// Starts at camera (the document's camera, so the first frame equals `jianzhi render`).
  ViewCamera(const Camera& camera, const Box3& modelBounds);

  [[nodiscard]] const Camera& camera() const { return camera_; }
  /// The viewport size in pixels (framebuffer size on HiDPI screens).
  void resize(int width, int height);

  /// Turntable: dx pixels turn around the world up axis, dy pixels tilt (clamped short of
  /// the poles). 0.4 degrees per pixel.
  void orbit(double dx, double dy);
  /// Moves eye and target so the point at the target depth follows the cursor by (dx, dy).
  void pan(double dx, double dy);
  /// steps > 0 zooms in (x0.85 per step) towards pivot, which keeps its place on screen;
  /// without a pivot, towards the target.
  void zoom(double steps, const std::optional<Vec3>& pivot);
  /// Frames the whole model from the current direction.
  void frameAll();
  /// Named views: "front" (-z looking +z... eye on +z), "back", "left", "right", "top",
  /// "bottom". Throws jz::Error(InvalidArgument) for another name.
  void setNamedView(const std::string& name);
  /// Back to a given camera (e.g. the document's), keeping the viewport size.
  void set(const Camera& camera);

 private:
  void fitClipPlanes();

  Camera camera_;
  Box3 bounds_;
  Vec3 worldUp_{0, 1, 0};
};

}  // namespace jz::app

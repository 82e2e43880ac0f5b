#pragma once
// Camera options shared by `render` and `pick`: a scene file's camera, or a view direction
// that frames the mesh, optionally overridden eye/target/up/fov, and the viewport size.
#include <CLI/CLI.hpp>
#include <string>

#include "surface/mesh.h"
#include "view/camera.h"

namespace jz::cli {

struct CameraOptions {
  std::string camera;            // path of a scene file whose camera to use
  std::string view = "front";    // front|back|left|right|top|bottom or "x,y,z" (eye direction)
  std::string size = "1280x720";
  std::string eye, target, up;   // "x,y,z"
  double fov = 35;

  void add(CLI::App& cmd);
  /// Whether any camera option was given on cmd's command line (then it replaces a scene's camera).
  [[nodiscard]] static bool given(const CLI::App& cmd);
  /// The camera for mesh; throws jz::Error(InvalidArgument) naming the bad option.
  [[nodiscard]] Camera resolve(const surface::Mesh& mesh) const;
};

/// Parses "x,y,z" (option names the flag in errors).
Vec3 parseVec3(const std::string& text, const std::string& option);

}  // namespace jz::cli

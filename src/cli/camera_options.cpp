#include "cli/camera_options.h"

#include <sstream>
#include <tuple>

#include "cli/choice_option.h"
#include "core/error.h"
#include "io/scene_json.h"

namespace jz::cli {

Vec3 parseVec3(const std::string& text, const std::string& option) {
  std::istringstream is(text);
  Vec3 v;
  char c1 = 0, c2 = 0;
  if (!(is >> v.x >> c1 >> v.y >> c2 >> v.z) || c1 != ',' || c2 != ',' || !is.eof() ||
      !std::isfinite(v.x + v.y + v.z))
    throw Error(ErrorCode::InvalidArgument, option + ": expected x,y,z, got '" + text + "'");
  return v;
}

void CameraOptions::add(CLI::App& cmd) {
  cmd.add_option("--camera", camera, "Use the camera of this scene file");
  cmd.add_option("--view", view, "Direction of the eye from the model: front|back|left|right|top|bottom or x,y,z")
      ->capture_default_str();
  cmd.add_option("--size", size, "Viewport WIDTHxHEIGHT in pixels")->capture_default_str();
  cmd.add_option("--eye", eye, "Camera position x,y,z (overrides --view)");
  cmd.add_option("--target", target, "Point looked at x,y,z (default: model centre)");
  cmd.add_option("--up", up, "Up direction x,y,z (default 0,1,0)");
  cmd.add_option("--fov", fov, "Vertical field of view in degrees")->capture_default_str();
}

bool CameraOptions::given(const CLI::App& cmd) {
  for (const char* opt : {"--camera", "--view", "--size", "--eye", "--target", "--up", "--fov"})
    if (cmd.count(opt) > 0) return true;
  return false;
}

Camera CameraOptions::resolve(const surface::Mesh& mesh) const {
  if (!camera.empty()) return io::readScene(camera).camera;
  int w = 0, h = 0;
  char x = 0;
  std::istringstream is(size);
  if (!(is >> w >> x >> h) || x != 'x' || !is.eof() || w < 16 || h < 16 || w > 16384 || h > 16384)
    throw Error(ErrorCode::InvalidArgument, "--size: expected WIDTHxHEIGHT within 16..16384, got '" + size + "'");
  if (!(fov > 1 && fov < 170)) throw Error(ErrorCode::InvalidArgument, "--fov: must be in (1, 170)");
  Vec3 dir;
  if (view == "front") dir = {0, 0, 1};
  else if (view == "back") dir = {0, 0, -1};
  else if (view == "left") dir = {-1, 0, 0};
  else if (view == "right") dir = {1, 0, 0};
  else if (view == "top") dir = {0, 1, 1e-3};
  else if (view == "bottom") dir = {0, -1, 1e-3};
  else if (view.find(',') != std::string::npos) dir = parseVec3(view, "--view");
  else
    throw Error(ErrorCode::InvalidArgument,
                notOneOf("--view", view, {"front", "back", "left", "right", "top", "bottom"}) +
                    "; or the eye's direction as x,y,z");
  if (glm::length(dir) == 0) throw Error(ErrorCode::InvalidArgument, "--view: direction must not be zero");
  const Vec3 upV = up.empty() ? Vec3(0, 1, 0) : parseVec3(up, "--up");
  Camera c = Camera::framing(mesh.bounds(), dir, w, h, fov, upV);
  if (!target.empty()) c.target = parseVec3(target, "--target");
  if (!eye.empty()) {
    c.eye = parseVec3(eye, "--eye");
    std::tie(c.nearPlane, c.farPlane) =
        Camera::holdingPlanes(glm::length(c.eye - mesh.bounds().center()), mesh.bounds().diagonal());
  }
  if (glm::length(glm::cross(c.target - c.eye, c.up)) <= 1e-9 * glm::length(c.target - c.eye))
    throw Error(ErrorCode::InvalidArgument, "--up: must not be parallel to the view direction");
  return c;
}

}  // namespace jz::cli

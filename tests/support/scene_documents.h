#pragma once
// Scene documents as the scene-file tests build them, and the error a document is refused with.
#include <nlohmann/json.hpp>
#include <optional>
#include <string>

#include "core/error.h"
#include "io/scene_json.h"

namespace jz::test {

/// A scene document without placements: version 1, the mesh file, and a 640 x 480 camera at
/// (0, 0, 3) looking at the origin (up +y, 30 degrees).
inline nlohmann::json sceneSkeleton(const std::string& mesh) {
  return {{"version", 1},
          {"mesh", mesh},
          {"camera", {{"eye", {0, 0, 3}}, {"target", {0, 0, 0}}, {"up", {0, 1, 0}}, {"fov_deg", 30},
                      {"width", 640}, {"height", 480}}}};
}

/// The error io::sceneFromJson(j, origin) refuses j with; none where it reads j.
inline std::optional<Error> sceneError(const nlohmann::json& j, const std::string& origin) {
  try {
    io::sceneFromJson(j, origin);
  } catch (const Error& e) {
    return e;
  }
  return std::nullopt;
}

}  // namespace jz::test

#pragma once
// Scene files (JSON). Strict: an unknown key, a wrong type or an out-of-range value is an
// error naming the file and the key path, e.g. "demo.scene.json: placements[1].scale: must
// be > 0". Saving is atomic and never touches the mesh file.
#include <filesystem>
#include <string>

#include <nlohmann/json.hpp>

#include "scene/scene.h"

namespace jz::io {

/// Parses JSON text; origin names the source in error messages.
scene::Scene sceneFromJson(const nlohmann::json& j, const std::string& origin);
nlohmann::json sceneToJson(const scene::Scene& s);
/// The "camera" object of a scene file (what `jianzhi render` prints, paste-ready).
nlohmann::json cameraToJson(const Camera& c);
/// A surface anchor as scene JSON: {"face": f, "barycentric": [a, b, c]} (`jianzhi pick`).
nlohmann::json surfaceAnchorToJson(const scene::SurfaceAnchor& a);

/// Reads a scene file; the mesh path is kept as written (see resolveMeshPath).
scene::Scene readScene(const std::filesystem::path& path);
void writeScene(const std::filesystem::path& path, const scene::Scene& s);

/// The mesh path of a scene read from sceneFile, resolved against the scene's folder.
std::filesystem::path resolveMeshPath(const std::filesystem::path& sceneFile,
                                      const scene::Scene& s);

}  // namespace jz::io

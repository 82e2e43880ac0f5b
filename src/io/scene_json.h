#pragma once
// Scene files (JSON). Strict: an unknown key, a wrong type or an out-of-range value is an
// error naming the file and the key path, e.g. "demo.scene.json: placements[1].scale: must
// be > 0, got 0" (both as fields of the error: ErrorContext::origin and the key below
// ErrorContext::placement). The reader checks the file's shape; the values are scene::validate's
// (the checks a scene built in code passes too). Saving is atomic and never touches the mesh file.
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
/// Throws jz::Error: ParseError "FILE:LINE: ..." for invalid JSON (a number that overflows a
/// double names its key), InvalidArgument naming the key for a bad value, and for a mesh file
/// given where a scene is expected.
scene::Scene readScene(const std::filesystem::path& path);
/// The same from text in memory; name is what errors call the file (for fuzzing and tests).
scene::Scene parseScene(const std::string& text, const std::string& name);
void writeScene(const std::filesystem::path& path, const scene::Scene& s);

/// Reads the SVG design of every placement that names one ("svg": path relative to
/// sceneDir) into Placement::svgDesign (readScene does this). Errors name origin and the key.
void loadSvgDesigns(scene::Scene& s, const std::filesystem::path& sceneDir, const std::string& origin);

/// resolveMeshPath, checked: a mesh that is not there is an error naming the scene file, its
/// "mesh" key as written, the path tried and the nearest mesh file in that folder (IoError).
std::filesystem::path existingMeshPath(const std::filesystem::path& sceneFile, const scene::Scene& s);

/// The mesh path of a scene read from sceneFile, resolved against the scene's folder.
std::filesystem::path resolveMeshPath(const std::filesystem::path& sceneFile,
                                      const scene::Scene& s);
/// The look of a scene read from sceneFile, its background resolved against the scene's
/// folder (what render, apply and animate draw with).
Look resolveLook(const std::filesystem::path& sceneFile, const scene::Scene& s);

}  // namespace jz::io

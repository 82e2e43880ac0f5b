#pragma once
// A scene as Python gives it: the path of a scene file, or a dict in the scene file's format
// whose "mesh" is a path or {"vertices": V, "faces": F} (numpy arrays). A dict goes through
// JSON and the scene file's reader (io/scene_json.h), so it gets the file's validation and key
// paths; only the arrays are read here, with the checks the mesh readers make.
#include <filesystem>
#include <optional>
#include <string>

#include <pybind11/pybind11.h>

#include "scene/scene.h"
#include "surface/mesh.h"

namespace jz::python {

struct SceneInput {
  scene::Scene doc;
  /// What messages call the scene: the file's path, or "scene" for a dict.
  std::string origin;
  /// Relative paths of the scene (mesh, SVG designs, the look's background) resolve against
  /// this file's folder: the scene file, or the current folder for a dict.
  std::filesystem::path sceneFile;
  /// The mesh as the scene names it: a file (resolved) or arrays (meshFromArrays).
  std::optional<std::filesystem::path> meshFile;
  bool meshArrays = false;
  bool hasMesh = false;  // false: a dict without "mesh" (Session.update keeps the session's)
};

/// Reads scene (str / os.PathLike: a scene file; dict: the document). meshRequired: a dict
/// must name its mesh. Throws jz::Error naming origin and the key.
SceneInput readSceneInput(const pybind11::handle& scene, bool meshRequired);

/// The base mesh of in: the file read (io::readMesh) or the arrays of scene["mesh"] built the
/// way a file's are (surface::buildInputMesh), so both give the same mesh.
surface::Mesh loadBaseMesh(const SceneInput& in, const pybind11::handle& scene);

/// {"vertices": V, "faces": F} as a mesh: V n x 3 numbers, F m x 3 integers in [0, n).
/// Throws jz::Error(InvalidArgument) naming origin and "mesh.vertices" / "mesh.faces".
surface::Mesh meshFromArrays(const pybind11::handle& mesh, const std::string& origin);

/// The JSON text of a Python value (json.dumps; numpy scalars and arrays as numbers and lists).
std::string toJsonText(const pybind11::handle& value);

}  // namespace jz::python

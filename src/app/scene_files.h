#pragma once
// The viewer's files: where the scene is saved (its own file once it has one), the base mesh
// it must never overwrite, and the paths the Open / Save as / Export prompts suggest. Saving
// writes the mesh path relative to the scene file's folder when the scene was read from one,
// and absolute paths (mesh, look background) when it is saved elsewhere, so it still finds
// them. Failures go to the status line: the document stays as it was.
#include <filesystem>
#include <string>

#include "app/edit_session.h"
#include "app/file_browser.h"
#include "io/repaired_anchors.h"

namespace jz::app {


/// mesh written to path by its extension as `jianzhi apply -o` writes it: .obj/.ply
/// (io/mesh_io.h), .gltf/.glb (io/gltf_writer.h, look.creaseDeg), the paper shell of
/// look.thickness when > 0.
void writeCutMeshFile(const std::filesystem::path& path, const surface::Mesh& mesh, const Look& look);

class SceneFiles {
 public:
  /// scenePath: the scene file the document was read from (empty: a mesh opened alone, whose
  /// doc.meshPath is then the mesh file).
  SceneFiles(std::filesystem::path scenePath, const scene::Scene& doc);

  [[nodiscard]] const std::filesystem::path& scenePath() const { return scenePath_; }
  [[nodiscard]] const std::filesystem::path& meshFile() const { return meshFile_; }

  /// Writes the document to path (atomically); the first save names the scene's file.
  /// false (and the status line says why) when it could not.
  bool save(EditSession& session, const std::filesystem::path& path);
  /// Writes the document's cut mesh (.obj, .ply, .gltf or .glb; the paper shell when the look
  /// has a thickness) as `jianzhi apply` writes the saved document: the same bytes
  /// (EditSession::documentMesh). Never over the base mesh.
  void exportMesh(EditSession& session, const std::filesystem::path& path);
  /// A scene opened from path, whose mesh was read from meshFile; or (path empty) a mesh
  /// opened alone, the first save naming the scene's file.
  void opened(const std::filesystem::path& path, const std::filesystem::path& meshFile);
  /// With --repair: how the document's anchors go back to the mesh file's faces on save (null:
  /// the mesh is the file's).
  void setRenumbering(std::shared_ptr<const io::FaceRenumbering> r) { renumbering_ = std::move(r); }
  /// What a path prompt suggests.
  [[nodiscard]] std::string suggestedPath(PathPrompt prompt) const;

 private:
  std::filesystem::path scenePath_;  // where Save writes (empty: ask)
  std::filesystem::path meshFile_;   // the base mesh on disk: never written
  std::shared_ptr<const io::FaceRenumbering> renumbering_;
};

}  // namespace jz::app

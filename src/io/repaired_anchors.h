#pragma once
// Surface anchors (face + barycentric) of a scene name the faces of the mesh file as it is,
// so a scene means the same cut with or without --repair. Repair (surface/mesh_repair.h)
// drops, adds and reorients faces; this maps anchors from the file's faces to the repaired
// mesh's when a scene is read with repair, and back when one is saved.
#include <filesystem>
#include <memory>
#include <vector>

#include "scene/scene.h"
#include "surface/mesh.h"

namespace jz::io {

class FaceRenumbering {
 public:
  /// fileMesh: the file read without repair; repaired: the repaired mesh; faceOrigin: for each
  /// face of repaired, the file's face it is (surface::MeshRepairReport::faceOrigin; -1 new).
  FaceRenumbering(surface::Mesh fileMesh, surface::Mesh repaired, std::vector<int> faceOrigin);

  /// The same point of the surface on the repaired mesh: the file face's image with its
  /// barycentric weights re-ordered to the image's vertices, or (a face repair removed) the
  /// closest point of the repaired mesh. Faces out of the file's range are left as they are.
  [[nodiscard]] scene::SurfaceAnchor toRepaired(const scene::SurfaceAnchor& a) const;
  /// The inverse: a repaired face's file face, or the closest point of the file's mesh.
  [[nodiscard]] scene::SurfaceAnchor toFile(const scene::SurfaceAnchor& a) const;

  /// Every surface anchor of doc: placements' anchors, their curves and boundaries, anchor
  /// tracks' keys.
  void toRepaired(scene::Scene& doc) const;
  void toFile(scene::Scene& doc) const;

 private:
  surface::Mesh file_, repaired_;
  std::vector<int> origin_, image_;  // repaired face -> file face, file face -> repaired face
};

/// The mesh of a scene, read as io::readMesh does (with repair if asked). With repair, doc's
/// surface anchors are moved onto the repaired mesh's faces; *renumbering (if given) receives
/// the map to save doc back in the file's numbers (null when nothing was repaired).
surface::Mesh readSceneMesh(const std::filesystem::path& meshPath, scene::Scene& doc, bool repair,
                            std::shared_ptr<const FaceRenumbering>* renumbering = nullptr);

}  // namespace jz::io

#pragma once
// Editing a mesh in place without compaction: deleted faces stay as holes in the id range
// (Mesh::isDeleted), vertices are never deleted (a vertex no face uses is simply unused), so
// every id stays valid for the life of the mesh. This is what keeps scene::Engine's edits
// local: no garbage collection, and a face can always be found again from its three vertex
// ids (findFace), whatever id it was re-added with.
#include <array>
#include <functional>
#include <vector>

#include "surface/mesh.h"

namespace jz::surface {

class MeshEditor {
 public:
  explicit MeshEditor(Mesh& mesh);

  VertexId addVertex(const Vec3& p);
  /// Adds the face (counter-clockwise a, b, c); kInvalid if it would make the mesh
  /// non-manifold (nothing changes then).
  FaceId addFace(VertexId a, VertexId b, VertexId c);
  /// Deletes the face; its vertices stay (possibly unused).
  void deleteFace(FaceId f);
  /// The live face with these vertices in this cyclic order, or kInvalid. O(valence of a).
  [[nodiscard]] FaceId findFace(VertexId a, VertexId b, VertexId c) const;

 private:
  Mesh& mesh_;
};

/// A compact copy of mesh: deleted faces dropped, and vertices no face uses dropped unless
/// keepUnused(v) says so. perFace (indexed by face id of mesh) is carried to the copy's faces
/// in *perFaceOut. O(mesh).
Mesh compactedCopy(const Mesh& mesh, const std::vector<int>& perFace, std::vector<int>* perFaceOut,
                   const std::function<bool(VertexId)>& keepUnused = {});

}  // namespace jz::surface

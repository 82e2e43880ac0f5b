#pragma once
// The mesh type: a triangle mesh held in OpenMesh's half-edge structure (TriMesh with double
// positions). OpenMesh stays behind this header (pimpl): other modules see vertex/face ids
// and adjacency queries only, so they compile without OpenMesh's headers.
#include <array>
#include <memory>
#include <vector>

#include "core/math.h"
#include "core/triangle_soup.h"

namespace jz::surface {

using VertexId = int;
using FaceId = int;
inline constexpr int kInvalid = -1;

class Mesh {
 public:
  Mesh();
  ~Mesh();
  Mesh(const Mesh& other);
  Mesh& operator=(const Mesh& other);
  Mesh(Mesh&&) noexcept;
  Mesh& operator=(Mesh&&) noexcept;

  /// Build from positions and triangles (vertex indices, counter-clockwise from outside).
  /// Faces OpenMesh rejects (complex edges, repeated vertices) are skipped and counted in
  /// *skipped (if given); the face order of the accepted faces is the input order.
  static Mesh fromTriangles(const std::vector<Vec3>& positions,
                            const std::vector<std::array<VertexId, 3>>& triangles,
                            std::size_t* skipped = nullptr);

  [[nodiscard]] std::size_t vertexCount() const;
  /// Face ids run 0 .. faceCount() - 1. A mesh edited in place (scene::Engine's live mesh)
  /// keeps deleted faces in that range until compact(): skip them with isDeleted(f).
  [[nodiscard]] std::size_t faceCount() const;
  [[nodiscard]] bool isDeleted(FaceId f) const;
  [[nodiscard]] std::size_t liveFaceCount() const;
  [[nodiscard]] Vec3 position(VertexId v) const;
  /// The face's vertices counter-clockwise, starting at the one with the smallest position
  /// (lexicographic): a canonical rotation, so results computed from a face do not depend on
  /// how it was added (see mesh.cpp).
  [[nodiscard]] std::array<VertexId, 3> faceVertices(FaceId f) const;
  [[nodiscard]] std::array<Vec3, 3> facePositions(FaceId f) const;
  /// The point of face f with barycentric coordinates bary (weights of facePositions(f)).
  [[nodiscard]] Vec3 pointAt(FaceId f, const Vec3& bary) const;
  /// The faces across each of f's three edges, in the order (v0v1, v1v2, v2v0); kInvalid on
  /// a boundary edge.
  [[nodiscard]] std::array<FaceId, 3> faceNeighbors(FaceId f) const;
  [[nodiscard]] double faceArea(FaceId f) const;
  /// Unit normal (zero for a degenerate face).
  [[nodiscard]] Vec3 faceNormal(FaceId f) const;
  [[nodiscard]] Box3 bounds() const;
  /// Longest edge over the whole mesh (region tests use it as the growth slack).
  [[nodiscard]] double longestEdge() const;

  /// The vertex of the input file this vertex came from (meshes built by surface::buildInputMesh,
  /// which io::readMesh uses): split copies of a non-manifold vertex share it. kInvalid for
  /// vertices made by cuts and for meshes built otherwise. Survives copies and compaction.
  [[nodiscard]] VertexId inputVertex(VertexId v) const;
  /// True if v lies on a defect of the input (non-manifold edge or pinch vertex, degenerate,
  /// duplicate or zero-area face; surface/mesh_defects.h). A region must not cut there.
  [[nodiscard]] bool isDefectVertex(VertexId v) const;
  /// True if any vertex of face f is a defect vertex.
  [[nodiscard]] bool touchesDefect(FaceId f) const;

  /// Reserves room for extraFaces more faces (and matching vertices/edges), so in-place edits
  /// (surface/face_replacement.h) append without reallocating the mesh's arrays.
  void reserveForEdits(std::size_t extraFaces);

  [[nodiscard]] std::vector<Vec3> positions() const;
  [[nodiscard]] std::vector<std::array<VertexId, 3>> triangles() const;
  /// Float arrays for the GPU, deleted faces skipped. Triangle i of the soup is face i of the
  /// mesh when nothing is deleted; faceOfTriangle (if given) receives the face of each.
  [[nodiscard]] TriangleSoup toSoup(std::vector<FaceId>* faceOfTriangle = nullptr) const;

  struct Impl;
  Impl& impl() { return *impl_; }
  [[nodiscard]] const Impl& impl() const { return *impl_; }

 private:
  std::unique_ptr<Impl> impl_;
};

}  // namespace jz::surface

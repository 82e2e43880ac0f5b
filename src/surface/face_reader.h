#pragma once
// Per-face reads of a Mesh from its canonical halfedge (mesh.cpp, computeCanonicalHalfedge):
// what Mesh::faceVertices and faceNeighbors return (they read through it), inline for
// surface/'s inner loops (region growing, hole filling, topology, canonical order), with the
// rotation array looked up once and a face's vertices and neighbours from one walk. Only for
// surface/ sources (it sees mesh_impl.h); valid while the mesh gains no face.
#include <array>
#include <cstdint>

#include "surface/mesh_impl.h"

namespace jz::surface {

class FaceReader {
 public:
  explicit FaceReader(const Mesh& mesh)
      : om_(mesh.impl().om), canon_(om_.property(mesh.impl().canon).data_vector().data()) {}

  /// Mesh::faceVertices: counter-clockwise from the canonical first vertex.
  [[nodiscard]] std::array<VertexId, 3> vertices(FaceId f) const {
    const auto h0 = canonical(f);
    const auto h1 = om_.next_halfedge_handle(h0);
    return {om_.from_vertex_handle(h0).idx(), om_.to_vertex_handle(h0).idx(), om_.to_vertex_handle(h1).idx()};
  }
  /// Mesh::faceNeighbors: across (v0v1, v1v2, v2v0), kInvalid on a boundary edge.
  [[nodiscard]] std::array<FaceId, 3> neighbors(FaceId f) const {
    auto h = canonical(f);
    std::array<FaceId, 3> out{};
    for (int k = 0; k < 3; ++k) {
      out[std::size_t(k)] = across(h);
      h = om_.next_halfedge_handle(h);
    }
    return out;
  }
  /// Both of the above from one walk around the face.
  void verticesAndNeighbors(FaceId f, std::array<VertexId, 3>& v, std::array<FaceId, 3>& n) const {
    auto h = canonical(f);
    v[0] = om_.from_vertex_handle(h).idx();
    for (int k = 0; k < 3; ++k) {
      n[std::size_t(k)] = across(h);
      if (k < 2) v[std::size_t(k + 1)] = om_.to_vertex_handle(h).idx();
      h = om_.next_halfedge_handle(h);
    }
  }
  [[nodiscard]] Vec3 position(VertexId v) const { return toVec3(om_.point(OmMesh::VertexHandle(v))); }
  /// Mesh::facePositions.
  [[nodiscard]] std::array<Vec3, 3> positions(FaceId f) const {
    const auto v = vertices(f);
    return {position(v[0]), position(v[1]), position(v[2])};
  }

  /// The halfedge of f whose from-vertex comes first in the canonical order.
  [[nodiscard]] OmMesh::HalfedgeHandle canonical(FaceId f) const {
    auto h = om_.halfedge_handle(OmMesh::FaceHandle(f));
    for (std::uint8_t k = canon_[f]; k > 0; --k) h = om_.next_halfedge_handle(h);
    return h;
  }

 private:
  [[nodiscard]] FaceId across(OmMesh::HalfedgeHandle h) const {
    const auto opp = om_.opposite_halfedge_handle(h);
    return om_.is_boundary(opp) ? kInvalid : om_.face_handle(opp).idx();
  }

  const OmMesh& om_;
  const std::uint8_t* canon_;
};

}  // namespace jz::surface

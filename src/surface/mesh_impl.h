#pragma once
// OpenMesh side of surface::Mesh; included only by surface/ and io/ sources.
#include <cstdint>

#include <OpenMesh/Core/Mesh/TriMesh_ArrayKernelT.hh>

#include "surface/mesh.h"

namespace jz::surface {

struct MeshTraits : public OpenMesh::DefaultTraits {
  using Point = OpenMesh::Vec3d;
  using Normal = OpenMesh::Vec3d;
  VertexAttributes(OpenMesh::Attributes::None);
  FaceAttributes(OpenMesh::Attributes::None);
  EdgeAttributes(OpenMesh::Attributes::None);
  HalfedgeAttributes(OpenMesh::Attributes::PrevHalfedge);
};
using OmMesh = OpenMesh::TriMesh_ArrayKernelT<MeshTraits>;

/// The halfedge of f whose from-vertex starts f's canonical rotation (mesh.cpp), computed from
/// the positions.
OmMesh::HalfedgeHandle computeCanonicalHalfedge(const OmMesh& om, OmMesh::FaceHandle f);

struct Mesh::Impl {
  Impl() { om.add_property(canon, "jz:canon"); }

  OmMesh om;
  // Per face, the steps from om.halfedge_handle(f) to its canonical halfedge, stored when the
  // face is added (addFace) so the per-face accessors need not compare positions. A face
  // property: garbage collection moves it with its face (which keeps its halfedge handle),
  // copies of om carry it, and OpenMesh never changes an existing face's halfedge handle in
  // add_face or delete_face, the only edits made here. No vertex moves after it is added.
  OpenMesh::FPropHandleT<std::uint8_t> canon;
  // Capacity reserved in om's arrays; in-place edits grow it geometrically so that adding a
  // patch does not reallocate (and copy) every array of a large mesh each time.
  std::size_t reservedVertices = 0, reservedEdges = 0, reservedFaces = 0;

  /// om.add_face with the canonical rotation stored; every face of a Mesh is added here.
  OmMesh::FaceHandle addFace(OmMesh::VertexHandle a, OmMesh::VertexHandle b, OmMesh::VertexHandle c) {
    const OmMesh::FaceHandle f = om.add_face(a, b, c);
    if (f.is_valid()) {
      const auto want = computeCanonicalHalfedge(om, f);
      std::uint8_t steps = 0;
      for (auto h = om.halfedge_handle(f); h != want; h = om.next_halfedge_handle(h)) ++steps;
      om.property(canon, f) = steps;
    }
    return f;
  }
};

/// The live faces of mesh whose stored canonical rotation differs from the one its positions
/// give now: zero unless a path that adds or moves faces bypassed Mesh::Impl::addFace. A
/// consistency check for tests, O(faces).
std::size_t staleRotations(const Mesh& mesh);

/// Vertex properties of meshes built by buildInputMesh (surface/input_mesh.h): the input
/// vertex (index + 1, 0 = none) and the defect flag (1 = on a defect).
inline constexpr const char* kInputVertexProperty = "jz:input";
inline constexpr const char* kDefectProperty = "jz:defect";

inline Vec3 toVec3(const OmMesh::Point& p) { return {p[0], p[1], p[2]}; }
inline OmMesh::Point toPoint(const Vec3& p) { return {p.x, p.y, p.z}; }

}  // namespace jz::surface

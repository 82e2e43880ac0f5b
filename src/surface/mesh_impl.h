#pragma once
// OpenMesh side of surface::Mesh; included only by surface/ and io/ sources.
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

struct Mesh::Impl {
  OmMesh om;
  // Capacity reserved in om's arrays; in-place edits grow it geometrically so that adding a
  // patch does not reallocate (and copy) every array of a large mesh each time.
  std::size_t reservedVertices = 0, reservedEdges = 0, reservedFaces = 0;
};

inline Vec3 toVec3(const OmMesh::Point& p) { return {p[0], p[1], p[2]}; }
inline OmMesh::Point toPoint(const Vec3& p) { return {p.x, p.y, p.z}; }

}  // namespace jz::surface

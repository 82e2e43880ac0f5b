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
};

inline Vec3 toVec3(const OmMesh::Point& p) { return {p[0], p[1], p[2]}; }
inline OmMesh::Point toPoint(const Vec3& p) { return {p.x, p.y, p.z}; }

}  // namespace jz::surface

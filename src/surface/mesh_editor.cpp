#include "surface/mesh_editor.h"

#include "core/error.h"
#include "surface/mesh_impl.h"
#include "surface/om_messages.h"

namespace jz::surface {

MeshEditor::MeshEditor(Mesh& mesh) : mesh_(mesh) {
  OmMesh& om = mesh_.impl().om;
  // Status flags stay allocated once requested (deletion needs them).
  if (!om.has_face_status()) om.request_face_status();
  if (!om.has_edge_status()) om.request_edge_status();
  if (!om.has_vertex_status()) om.request_vertex_status();
  if (!om.has_halfedge_status()) om.request_halfedge_status();
}

VertexId MeshEditor::addVertex(const Vec3& p) { return mesh_.impl().om.add_vertex(toPoint(p)).idx(); }

FaceId MeshEditor::addFace(VertexId a, VertexId b, VertexId c) {
  CaptureOmErr quiet;  // a refused face is reported by the caller, not on stderr
  const auto f = mesh_.impl().addFace(OmMesh::VertexHandle(a), OmMesh::VertexHandle(b), OmMesh::VertexHandle(c));
  return f.is_valid() ? f.idx() : kInvalid;
}

void MeshEditor::deleteFace(FaceId f) {
  OmMesh& om = mesh_.impl().om;
  JZ_ASSERT(f >= 0 && std::size_t(f) < om.n_faces() && !om.status(OmMesh::FaceHandle(f)).deleted(),
            "deleteFace: not a live face");
  om.delete_face(OmMesh::FaceHandle(f), /*delete_isolated_vertices=*/false);
}

FaceId MeshEditor::findFace(VertexId a, VertexId b, VertexId c) const {
  const OmMesh& om = mesh_.impl().om;
  const OmMesh::VertexHandle va(a), vb(b), vc(c);
  if (!om.halfedge_handle(va).is_valid()) return kInvalid;  // unused vertex
  for (auto h : om.voh_range(va)) {
    if (om.to_vertex_handle(h) != vb) continue;
    const auto f = om.face_handle(h);
    if (!f.is_valid()) return kInvalid;
    return om.to_vertex_handle(om.next_halfedge_handle(h)) == vc ? f.idx() : kInvalid;
  }
  return kInvalid;
}

Mesh compactedCopy(const Mesh& mesh, const std::vector<int>& perFace, std::vector<int>* perFaceOut,
                   const std::function<bool(VertexId)>& keepUnused) {
  Mesh out = mesh;
  OmMesh& om = out.impl().om;
  if (!om.has_face_status()) om.request_face_status();
  if (!om.has_edge_status()) om.request_edge_status();
  if (!om.has_vertex_status()) om.request_vertex_status();
  if (!om.has_halfedge_status()) om.request_halfedge_status();
  OpenMesh::FPropHandleT<int> data;
  om.add_property(data);
  for (auto f : om.faces()) om.property(data, f) = f.idx() < int(perFace.size()) ? perFace[f.idx()] : -1;
  for (auto v : om.vertices())
    if (om.is_isolated(v) && !(keepUnused && keepUnused(v.idx()))) om.delete_vertex(v, false);
  om.garbage_collection();
  if (perFaceOut) {
    perFaceOut->assign(om.n_faces(), -1);
    for (auto f : om.faces()) (*perFaceOut)[f.idx()] = om.property(data, f);
  }
  om.remove_property(data);
  return out;
}

}  // namespace jz::surface

#include "surface/face_replacement.h"

#include "core/error.h"
#include "surface/mesh_impl.h"
#include "surface/om_messages.h"

namespace jz::surface {

std::vector<FaceId> replaceFaces(Mesh& mesh, const FaceReplacement& r) {
  JZ_ASSERT(r.newFaces.size() == r.newFaceSource.size(), "one source per new face");
  Mesh::Impl& impl = mesh.impl();
  OmMesh& om = impl.om;
  // Status flags (needed for deletion) stay allocated once requested: requesting them per
  // edit would allocate arrays of the whole mesh every time.
  if (!om.has_face_status()) om.request_face_status();
  if (!om.has_edge_status()) om.request_edge_status();
  if (!om.has_vertex_status()) om.request_vertex_status();
  const std::size_t needV = om.n_vertices() + r.newVertices.size();
  const std::size_t needF = om.n_faces() + r.newFaces.size();
  const std::size_t needE = om.n_edges() + 2 * r.newFaces.size();
  if (needV > impl.reservedVertices || needF > impl.reservedFaces || needE > impl.reservedEdges) {
    impl.reservedVertices = std::max(needV, impl.reservedVertices) * 5 / 4;
    impl.reservedEdges = std::max(needE, impl.reservedEdges) * 5 / 4;
    impl.reservedFaces = std::max(needF, impl.reservedFaces) * 5 / 4;
    om.reserve(impl.reservedVertices, impl.reservedEdges, impl.reservedFaces);
  }
  // Face sources ride along as a face property, which garbage collection (it fills holes
  // from the end, so order is not kept) moves with each face. Numbering every face is a
  // linear pass over a plain int array, negligible beside the rest.
  OpenMesh::FPropHandleT<int> source;
  if (!om.get_property_handle(source, "jz:source")) om.add_property(source, "jz:source");
  for (auto f : om.faces()) om.property(source, f) = f.idx();

  const int base = int(om.n_vertices());
  std::vector<OmMesh::VertexHandle> touched;
  for (FaceId f : r.remove) {
    for (auto v : om.fv_range(OmMesh::FaceHandle(f))) touched.push_back(v);
    om.delete_face(OmMesh::FaceHandle(f), /*delete_isolated_vertices=*/false);
  }
  std::vector<OmMesh::VertexHandle> added;
  added.reserve(r.newVertices.size());
  for (const Vec3& p : r.newVertices) added.push_back(om.add_vertex(toPoint(p)));
  auto handle = [&](VertexId v) {
    return v >= base ? added[std::size_t(v - base)] : OmMesh::VertexHandle(v);
  };
  std::size_t failed = 0;
  CaptureOmErr capture;  // add_face's complaints become part of our error, not stderr noise
  for (std::size_t i = 0; i < r.newFaces.size(); ++i) {
    const auto& t = r.newFaces[i];
    const auto fh = impl.addFace(handle(t[0]), handle(t[1]), handle(t[2]));
    if (!fh.is_valid()) {
      ++failed;
      continue;
    }
    om.property(source, fh) = r.newFaceSource[i];
  }
  if (failed) {
    throw Error(ErrorCode::Internal, "replaceFaces: " + std::to_string(failed) +
                                         " faces could not be stitched back (non-manifold; OpenMesh: " +
                                         capture.text() + ")");
  }
  // Region vertices inside the pattern, and any new vertex no face uses, go.
  for (auto v : touched)
    if (!om.status(v).deleted() && om.is_isolated(v)) om.delete_vertex(v, false);
  for (auto v : added)
    if (!om.status(v).deleted() && om.is_isolated(v)) om.delete_vertex(v, false);
  om.garbage_collection();
  std::vector<FaceId> out(om.n_faces());
  for (auto f : om.faces()) out[f.idx()] = om.property(source, f);
  return out;
}

}  // namespace jz::surface

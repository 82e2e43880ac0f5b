#include "surface/input_mesh.h"

#include <algorithm>

#include "core/error.h"
#include "surface/mesh_impl.h"
#include "surface/om_messages.h"

namespace jz::surface {
namespace {

// Vertex properties. OpenMesh fills the slot of every vertex added later (by a cut) with T(),
// so both are stored such that 0 means "none": the input index as index + 1, the defect flag
// as 1.
constexpr const char* kInputProp = kInputVertexProperty;
constexpr const char* kDefectProp = kDefectProperty;

}  // namespace

VertexId Mesh::inputVertex(VertexId v) const {
  OpenMesh::VPropHandleT<int> h;
  if (!impl_->om.get_property_handle(h, kInputProp)) return kInvalid;
  return impl_->om.property(h, OmMesh::VertexHandle(v)) - 1;
}

bool Mesh::isDefectVertex(VertexId v) const {
  OpenMesh::VPropHandleT<unsigned char> h;
  if (!impl_->om.get_property_handle(h, kDefectProp)) return false;
  return impl_->om.property(h, OmMesh::VertexHandle(v)) != 0;
}

bool Mesh::touchesDefect(FaceId f) const {
  OpenMesh::VPropHandleT<unsigned char> h;
  const OmMesh& om = impl_->om;
  if (!om.get_property_handle(h, kDefectProp)) return false;
  for (auto v : om.fv_range(OmMesh::FaceHandle(f)))
    if (om.property(h, v)) return true;
  return false;
}

Mesh buildInputMesh(const std::vector<Vec3>& positions, const std::vector<std::array<int, 3>>& triangles,
                    InputMeshReport* report) {
  Mesh m;
  Mesh::Impl& impl = m.impl();
  OmMesh& om = impl.om;
  om.reserve(positions.size(), triangles.size() * 3 / 2, triangles.size());
  OpenMesh::VPropHandleT<int> input;
  OpenMesh::VPropHandleT<unsigned char> defect;
  om.add_property(input, kInputProp);
  om.add_property(defect, kDefectProp);
  for (std::size_t i = 0; i < positions.size(); ++i)
    om.property(input, om.add_vertex(toPoint(positions[i]))) = int(i) + 1;
  std::vector<char> split(positions.size(), 0);
  std::size_t copies = 0;
  CaptureOmErr quiet;  // add_face's complaints are expected here: the face is split instead
  for (const auto& t : triangles) {
    for (int k = 0; k < 3; ++k)
      JZ_ASSERT(t[k] >= 0 && std::size_t(t[k]) < positions.size(), "vertex index out of range");
    const bool repeated = t[0] == t[1] || t[1] == t[2] || t[0] == t[2];
    if (!repeated && impl.addFace(OmMesh::VertexHandle(t[0]), OmMesh::VertexHandle(t[1]),
                                   OmMesh::VertexHandle(t[2])).is_valid())
      continue;
    // The half-edge mesh cannot take this face as it is: give it vertices of its own, which
    // remember the input vertex so the writer welds them back.
    std::array<OmMesh::VertexHandle, 3> vh;
    for (int k = 0; k < 3; ++k) {
      vh[std::size_t(k)] = om.add_vertex(toPoint(positions[std::size_t(t[k])]));
      om.property(input, vh[std::size_t(k)]) = t[k] + 1;
      split[std::size_t(t[k])] = 1;
    }
    copies += 3;
    JZ_ASSERT(impl.addFace(vh[0], vh[1], vh[2]).is_valid(), "a face of fresh vertices is always addable");
  }
  InputMeshReport local;
  InputMeshReport& r = report ? *report : local;
  r.defects = findMeshDefects(positions, triangles);
  r.splitVertices = copies;
  std::vector<char> bad(positions.size(), 0);
  for (int v : r.defects.defectVertices(triangles)) bad[std::size_t(v)] = 1;
  for (std::size_t v = 0; v < positions.size(); ++v) bad[v] |= split[v];
  for (auto v : om.vertices()) om.property(defect, v) = bad[std::size_t(om.property(input, v) - 1)];
  return m;
}

void weldedGeometry(const Mesh& mesh, std::vector<Vec3>& positions,
                    std::vector<std::array<int, 3>>& triangles, bool keepUnusedInput) {
  const OmMesh& om = mesh.impl().om;
  // Order: input vertices by input index, then the others by id.
  std::vector<std::pair<long, int>> order;  // (sort key, mesh vertex)
  order.reserve(om.n_vertices());
  const long edited = 1L << 40;  // above every input index
  for (auto v : om.vertices()) {
    const VertexId in = mesh.inputVertex(v.idx());
    if (in == kInvalid && om.is_isolated(v)) continue;
    if (in != kInvalid && om.is_isolated(v) && !keepUnusedInput) continue;
    order.emplace_back(in != kInvalid ? long(in) : edited + v.idx(), v.idx());
  }
  std::sort(order.begin(), order.end());
  std::vector<int> out(om.n_vertices(), -1);
  positions.clear();
  long lastKey = -1;
  for (const auto& [k, v] : order) {
    const bool fromInput = k < edited;
    if (!(fromInput && k == lastKey)) positions.push_back(toVec3(om.point(OmMesh::VertexHandle(v))));
    out[std::size_t(v)] = int(positions.size()) - 1;
    lastKey = k;
  }
  triangles.clear();
  triangles.reserve(om.n_faces());
  for (auto f : om.faces()) {
    std::array<int, 3> t{};
    int k = 0;
    for (auto v : om.fv_range(f)) t[std::size_t(k++)] = out[std::size_t(v.idx())];
    triangles.push_back(t);
  }
}

}  // namespace jz::surface

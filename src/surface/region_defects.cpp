#include "surface/region_defects.h"

#include <algorithm>

#include "surface/face_reader.h"

namespace jz::surface {

std::optional<VertexId> firstDefectVertex(const Mesh& mesh, const Region& region) {
  // The lowest-numbered one, not the first met: the region's face order follows face ids,
  // which differ between the engine's edited mesh and a fresh one (its message must not).
  const OmMesh& om = mesh.impl().om;
  OpenMesh::VPropHandleT<unsigned char> flag;
  if (!om.get_property_handle(flag, kDefectProperty)) return std::nullopt;  // not an input mesh
  const auto& isDefect = om.property(flag).data_vector();  // Mesh::isDefectVertex, by vertex id
  const FaceReader read(mesh);
  std::optional<VertexId> best;
  auto before = [&](VertexId a, VertexId b) {
    const VertexId ia = mesh.inputVertex(a), ib = mesh.inputVertex(b);
    return ia != ib ? ia < ib : a < b;
  };
  for (FaceId f : region.faces)
    for (VertexId v : read.vertices(f))
      if (isDefect[std::size_t(v)] && (!best || before(v, *best))) best = v;
  return best;
}

bool hasDefectVertex(const Mesh& mesh) {
  const OmMesh& om = mesh.impl().om;
  OpenMesh::VPropHandleT<unsigned char> flag;
  if (!om.get_property_handle(flag, kDefectProperty)) return false;
  const auto& isDefect = om.property(flag).data_vector();
  return std::any_of(isDefect.begin(), isDefect.end(), [](unsigned char d) { return d != 0; });
}

}  // namespace jz::surface

#include "surface/region_defects.h"

namespace jz::surface {

std::optional<VertexId> firstDefectVertex(const Mesh& mesh, const Region& region) {
  // The lowest-numbered one, not the first met: the region's face order follows face ids,
  // which differ between the engine's edited mesh and a fresh one (its message must not).
  std::optional<VertexId> best;
  auto before = [&](VertexId a, VertexId b) {
    const VertexId ia = mesh.inputVertex(a), ib = mesh.inputVertex(b);
    return ia != ib ? ia < ib : a < b;
  };
  for (FaceId f : region.faces) {
    if (!mesh.touchesDefect(f)) continue;
    for (VertexId v : mesh.faceVertices(f))
      if (mesh.isDefectVertex(v) && (!best || before(v, *best))) best = v;
  }
  return best;
}

}  // namespace jz::surface

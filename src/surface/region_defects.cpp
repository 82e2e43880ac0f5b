#include "surface/region_defects.h"

namespace jz::surface {

std::optional<VertexId> firstDefectVertex(const Mesh& mesh, const Region& region) {
  for (FaceId f : region.faces) {
    if (!mesh.touchesDefect(f)) continue;
    for (VertexId v : mesh.faceVertices(f))
      if (mesh.isDefectVertex(v)) return v;
  }
  return std::nullopt;
}

}  // namespace jz::surface

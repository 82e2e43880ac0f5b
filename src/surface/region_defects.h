#pragma once
// Whether a region reaches a defect of the input mesh (surface/mesh_defects.h). A cut there
// would have to stitch faces into a non-manifold neighbourhood, or chart a face with no area;
// placement refuses such a region with a message naming the vertex.
#include <optional>

#include "surface/mesh_defects.h"  // kRepairHint, for the refusal
#include "surface/region.h"

namespace jz::surface {

/// The vertex of region's faces that lies on an input defect (Mesh::isDefectVertex) with the
/// lowest input number (then id), or nothing: the same whatever order the faces come in.
/// Cost: the region's faces.
std::optional<VertexId> firstDefectVertex(const Mesh& mesh, const Region& region);

/// Whether any vertex of mesh lies on an input defect (Mesh::isDefectVertex; deleted vertices
/// count): when none does, firstDefectVertex finds nothing in any region. Cost: one byte per
/// vertex.
bool hasDefectVertex(const Mesh& mesh);

}  // namespace jz::surface

#pragma once
// Replacing a patch of faces in place: the cost is the patch's, not the mesh's (a local cut
// should cost what its region costs), apart from OpenMesh's garbage collection, a linear
// compaction of arrays.
#include <array>
#include <vector>

#include "surface/mesh.h"

namespace jz::surface {

struct FaceReplacement {
  std::vector<FaceId> remove;          // faces to delete
  std::vector<Vec3> newVertices;       // appended; referenced as vertexCount() + i
  std::vector<std::array<VertexId, 3>> newFaces;  // existing ids or vertexCount() + i
  std::vector<FaceId> newFaceSource;   // per new face, the (old) face it came from
};

/// Applies r to mesh. Vertices left without faces are deleted. Returns, for each face of the
/// result, the face of the input it lies in (itself for untouched faces). Face and vertex
/// ids are compacted afterwards (OpenMesh garbage collection), so ids of untouched elements
/// may change; positions do not. Throws jz::Error(Internal) if a new face cannot be added
/// (it would make the mesh non-manifold); the mesh is then broken, so callers edit a working
/// copy (trim::cutPattern takes a const mesh; scene::recompute owns its result mesh).
std::vector<FaceId> replaceFaces(Mesh& mesh, const FaceReplacement& r);

}  // namespace jz::surface

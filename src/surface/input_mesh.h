#pragma once
// The mesh of an input file, every face kept. OpenMesh's half-edges cannot hold a
// non-manifold edge or a pinch vertex; where a face cannot be added as it is, its vertices
// are split (copied), as OpenMesh's own importer does. Each mesh vertex remembers the input
// vertex it came from (Mesh::inputVertex), so io::writeMesh welds the copies back and a file
// comes back with the same vertices shared by the same faces; vertices on a defect are
// flagged (Mesh::isDefectVertex) so that regions refuse to cut there.
#include <array>
#include <vector>

#include "surface/mesh.h"
#include "surface/mesh_defects.h"

namespace jz::surface {

struct InputMeshReport {
  MeshDefects defects;
  std::size_t splitVertices = 0;  // copies made to hold faces the half-edge mesh could not
};

/// Every triangle becomes a face, in input order (face i is triangle i); vertex i < positions.size()
/// is input vertex i, copies follow. Indices must be in range (JZ_ASSERT: readers check them).
Mesh buildInputMesh(const std::vector<Vec3>& positions, const std::vector<std::array<int, 3>>& triangles,
                    InputMeshReport* report = nullptr);

/// Positions and triangles of mesh's live faces with split copies welded to their input
/// vertex: vertices that came from the input first, in input order, then the ones made by
/// edits. Vertices no live face uses are dropped unless they came from the input and
/// keepUnusedInput is set (a file's lone vertices survive a zero-placement round trip).
void weldedGeometry(const Mesh& mesh, std::vector<Vec3>& positions,
                    std::vector<std::array<int, 3>>& triangles, bool keepUnusedInput = true);

}  // namespace jz::surface

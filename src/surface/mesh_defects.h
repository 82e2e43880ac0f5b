#pragma once
// Defects of a mesh as read, found from its face list (indices of the input file): what
// OpenMesh's half-edge structure cannot hold as it is (non-manifold edges, pinch vertices)
// and what makes a cut ill-posed (faces repeated, faces with no area). Loading reports them;
// regions refuse to touch them (surface::Mesh::touchesDefect).
#include <array>
#include <string>
#include <vector>

#include "core/math.h"

namespace jz::surface {

struct MeshDefects {
  std::vector<std::array<int, 2>> nonManifoldEdges;  // vertex pairs (a < b): > 2 faces, or two faces in the same direction
  std::vector<int> nonManifoldVertices;  // pinch vertices: their faces form more than one fan
  std::vector<int> degenerateFaces;      // a vertex index repeated in the face
  std::vector<int> duplicateFaces;       // faces with the vertex set of an earlier face
  std::vector<int> zeroAreaFaces;        // distinct vertices, (numerically) no area
  [[nodiscard]] bool empty() const {
    return nonManifoldEdges.empty() && nonManifoldVertices.empty() && degenerateFaces.empty() &&
           duplicateFaces.empty() && zeroAreaFaces.empty();
  }
  /// Input vertices lying on any defect, sorted, each once.
  [[nodiscard]] std::vector<int> defectVertices(const std::vector<std::array<int, 3>>& triangles) const;
  /// "2 non-manifold edges, 1 pinch vertex, ..." (only the non-zero counts); "none" if empty.
  [[nodiscard]] std::string summary() const;
  /// One line per defect (vertex and face numbers 1-based, as in OBJ), at most limit per kind.
  [[nodiscard]] std::string listing(std::size_t limit = 50) const;
};

/// What a refusal for a defect tells the user to do (surface/mesh_repair.h, docs/repair.md).
inline constexpr const char* kRepairHint =
    "repair the mesh (--repair on apply, animate, render and view, or `jianzhi repair MESH -o OUT`)";

/// A face counts as zero-area when twice its area is at most 1e-12 times its longest edge
/// squared (a needle or a collapsed triangle: its normal is noise).
bool isZeroAreaTriangle(const Vec3& a, const Vec3& b, const Vec3& c);

MeshDefects findMeshDefects(const std::vector<Vec3>& positions,
                            const std::vector<std::array<int, 3>>& triangles);

}  // namespace jz::surface

#pragma once
// A flat chart of a surface region: local vertex numbering, 2D coordinates per vertex.
#include <array>
#include <utility>
#include <vector>

#include "core/math.h"
#include "surface/mesh.h"

namespace jz::param {

struct Chart {
  std::vector<surface::FaceId> faces;                 // region faces (mesh ids)
  std::vector<surface::VertexId> vertices;            // local index -> mesh vertex id
  std::vector<std::array<int, 3>> triangles;          // per face, local indices (mesh order)
  std::vector<Vec2> uv;                               // per local vertex
  /// Per local vertex, its 3D position (fromFaces gathers them once, so the per-face loops of
  /// the solvers and checks read an array instead of the mesh's half-edges); a chart built
  /// by hand may leave it empty, and facePositions then asks the mesh.
  std::vector<Vec3> positions;

  /// Build the local numbering of a region (uv left empty).
  static Chart fromFaces(const surface::Mesh& mesh, const std::vector<surface::FaceId>& faces);

  /// The local index of mesh vertex v, or -1: a linear search (charts are copied and built
  /// several times per placement, so they keep no map from mesh ids; the solvers and checks
  /// work in local indices).
  [[nodiscard]] int localIndex(surface::VertexId v) const;

  /// Face i's 3D corners in the order of triangles[i] (mesh.facePositions(faces[i])).
  [[nodiscard]] std::array<Vec3, 3> facePositions(const surface::Mesh& mesh, std::size_t i) const {
    if (positions.size() != vertices.size()) return mesh.facePositions(faces[i]);
    const auto& t = triangles[i];
    return {positions[std::size_t(t[0])], positions[std::size_t(t[1])], positions[std::size_t(t[2])]};
  }
  /// Face i's 3D area (mesh.faceArea(faces[i]), the same formula).
  [[nodiscard]] double faceArea(const surface::Mesh& mesh, std::size_t i) const {
    const auto p = facePositions(mesh, i);
    return 0.5 * glm::length(glm::cross(p[1] - p[0], p[2] - p[0]));
  }

  /// Signed area of face i in the chart (positive = same orientation as on the surface).
  [[nodiscard]] double signedArea(std::size_t i) const;
  /// Number of faces with non-positive signed area (folds).
  [[nodiscard]] std::size_t flippedCount() const;
  /// Edges used by one triangle only (local vertex indices, smaller first), sorted.
  [[nodiscard]] std::vector<std::pair<int, int>> borderEdges() const;
  /// Number of pairs of chart border edges that cross or touch away from a shared vertex.
  /// With no flipped triangles and no crossings the chart is an embedding (a flat,
  /// non-overlapping copy of the region); LSCM can otherwise wrap a region over itself.
  [[nodiscard]] std::size_t borderCrossings() const;
  /// The same for a chart whose borderEdges() are known (they depend on the triangles only:
  /// ARAP's line search checks the same border at every step).
  [[nodiscard]] std::size_t borderCrossings(const std::vector<std::pair<int, int>>& border) const;
  /// Number of vertices around which the chart's triangles turn by more than a full turn
  /// (angle sum > 2 pi): LSCM can make such branch points with every triangle positively
  /// oriented, and the chart then covers itself twice there.
  [[nodiscard]] std::size_t branchVertices() const;
  /// The corners of some vertices, grouped by vertex: vertex k's corners are
  /// corners[offsets[k] .. offsets[k + 1]), each 3 * triangle + position in it, in the
  /// triangles' order (the order branchVertices turns through them).
  struct VertexCorners {
    std::vector<int> offsets{0}, corners;
  };
  /// The corners of the vertices flagged in `of` (one flag per local vertex).
  [[nodiscard]] VertexCorners cornersOf(const std::vector<char>& of) const;
  /// branchVertices counted over the vertices of `among` only: for each of them the same
  /// turns in the same order, so the same verdict as branchVertices gives it.
  [[nodiscard]] std::size_t branchVertices(const VertexCorners& among) const;
  /// The chart point of barycentric coordinates bary in face i.
  [[nodiscard]] Vec2 pointAt(std::size_t i, const Vec3& bary) const;
};

}  // namespace jz::param

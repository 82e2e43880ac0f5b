#pragma once
// Repair of a mesh as read (positions and triangles, before surface::buildInputMesh), so that
// cuts are not refused for its defects (surface/mesh_defects.h). The steps are CGAL's Polygon
// Mesh Processing repair functions on the polygon soup and on a half-edge copy of it, with the
// decisions a soup function cannot make taken here:
//   0. the two ends of an edge of zero length become one vertex (merge duplicate points, only
//      where an edge joins them);
//   1. faces with a repeated vertex are removed (as repair_polygon_soup does), and so are the
//      needles step 0 closed;
//   2. duplicate faces (the same three vertices): one is kept, the one whose orientation agrees
//      with its neighbours; all of them go when every edge of the face has two other faces
//      already (two solids sharing a face: the shared wall goes, the union is closed);
//   3. orient_polygon_soup orients each component consistently, cuts edges with more than two
//      faces into manifold sheets and splits pinch vertices (copies at the same position); a
//      component is then turned to the orientation most of its faces had in the file;
//   4. border edges that coincide in position are stitched (stitch_borders): pairs as CGAL
//      finds them, and where more than two sheets meet at one segment (a fin cut off above) the
//      two of the largest components, so a fin comes off a closed surface and leaves it closed;
//      non-manifold vertices made by stitching are split (duplicate_non_manifold_vertices);
//   5. zero-area faces are removed by remove_degenerate_faces (edge flips, collapses of
//      zero-length edges).
// Nothing moves: every vertex of the result sits at the exact position of an input vertex, and
// keeps that vertex's number order (input vertices first, in input order, then the copies).
// A clean mesh (no defect, nothing to stitch) comes back identical, bit for bit and in order.
// CGAL is used in mesh_repair.cpp only.
#include <array>
#include <string>
#include <vector>

#include "core/math.h"
#include "surface/mesh_defects.h"

namespace jz::surface {

/// One change, in the numbers of the input (0-based; listings print them from 1).
struct RepairEdit {
  enum class Kind {
    RepeatedVertexFace,  // a face with a repeated vertex removed
    DuplicateFace,       // a duplicate face removed (other: the face it repeats)
    Reoriented,          // a face's orientation reversed
    EdgeCut,             // a non-manifold edge cut into manifold sheets (vertices: its ends)
    VertexSplit,         // a vertex split into copies (count: copies made)
    Stitched,            // two border edges stitched (vertices: both edges' ends)
    ZeroAreaFace,        // a zero-area face removed by flips or collapses
    Merged,              // the ends of a zero-length edge merged (vertices: the one gone, the one kept)
  };
  Kind kind{};
  int face = -1;              // the input face concerned (-1: none)
  int other = -1;             // DuplicateFace: the face kept or repeated
  std::vector<int> vertices;  // input vertices concerned
  std::size_t count = 0;      // EdgeCut: faces on the edge; VertexSplit: copies made
  Vec3 at{0};                 // where (a face's centroid, an edge's midpoint, a vertex)
};

struct MeshRepairReport {
  // What each step did (a vertex split and then stitched back counts in both).
  std::size_t repeatedVertexFaces = 0;  // faces removed for a repeated vertex
  std::size_t duplicateFaces = 0;       // duplicate faces removed
  std::size_t reorientedFaces = 0;
  std::size_t edgesCut = 0;             // non-manifold edges cut
  std::size_t edgesStitched = 0;        // pairs of border edges stitched into one edge
  std::size_t zeroAreaFaces = 0;        // zero-area faces removed
  std::size_t pointsMerged = 0;         // vertices merged into the other end of a zero-length edge
  // The result against the input.
  std::size_t verticesSplit = 0;   // input vertices with more than one vertex in the result
  std::size_t vertexCopies = 0;    // the extra vertices those have
  std::size_t verticesWelded = 0;  // input vertices merged into another at the same position
  std::size_t verticesDropped = 0; // input vertices no face of the result uses (a file's lone ones stay)
  std::size_t facesAdded = 0, facesRemoved = 0;  // faces made (flips), input faces gone
  std::vector<RepairEdit> edits;
  /// For each vertex of the result, the input vertex whose position it has (copies share it);
  /// for each face, the input face it came from, or -1 for a face the repair made.
  std::vector<int> vertexOrigin, faceOrigin;
  /// What is left: the defects of the result, in the result's numbers.
  MeshDefects left;

  [[nodiscard]] bool changed() const;
  /// "removed 2 duplicate faces, cut 1 non-manifold edge, ..." or "nothing to repair".
  [[nodiscard]] std::string summary() const;
  /// One line per change (input numbers from 1, positions), at most limit per kind.
  [[nodiscard]] std::string listing(std::size_t limit = 50) const;
  /// One line per defect left (numbers of the result from 1, with positions) or "".
  [[nodiscard]] std::string leftListing(const std::vector<Vec3>& positions,
                                        const std::vector<std::array<int, 3>>& triangles,
                                        std::size_t limit = 50) const;
};

struct RepairOptions {
  /// Return at once when the mesh has no defect and nothing to stitch (the result is then the
  /// input as it is). Tests turn it off to check that every step leaves a clean mesh alone.
  bool skipIfClean = true;
};

/// Repairs positions/triangles in place (indices must be in range, as io's readers ensure) and
/// says what it did. Throws jz::Error(MeshDefect) if no face is left (every face degenerate).
/// Cost: O(F log F) for the soup steps and CGAL's, plus the zero-area faces' neighbourhoods.
MeshRepairReport repairMesh(std::vector<Vec3>& positions, std::vector<std::array<int, 3>>& triangles,
                            const RepairOptions& options = {});

/// True when repairMesh would change something: a defect or a pair of border edges to stitch.
bool needsRepair(const std::vector<Vec3>& positions, const std::vector<std::array<int, 3>>& triangles);

}  // namespace jz::surface

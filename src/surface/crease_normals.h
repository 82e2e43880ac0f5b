#pragma once
// Per-vertex normals with a crease angle, for smooth shading and export: corners of faces
// that meet at a vertex across edges bent by less than the crease angle share one normal
// (angle-weighted face normals, Thürmer & Wüthrich 1998), so a smooth surface shades smooth
// while the edges of a cube stay sharp. A vertex is split once per smooth fan around it.
#include <cstdint>
#include <vector>

#include "core/triangle_soup.h"

namespace jz::surface {

struct CreaseNormals {
  TriangleSoup soup;                    // triangle i is triangle i of the input, re-indexed
  std::vector<glm::vec3> normals;       // unit, one per vertex of soup
  std::vector<std::uint32_t> sourceVertex;  // per vertex of soup, its vertex in the input
};

/// Smooth normals of soup. creaseDeg in [0, 180]: edges whose face normals differ by more
/// than this stay sharp (0 = flat shading, 180 = smooth everywhere). Faces meet only across
/// edges shared by exactly two faces in opposite directions (a consistently oriented
/// manifold edge); boundary, non-manifold and flipped edges are sharp. A degenerate face (no
/// area, invisible) keeps its own corners with normal +z, so every normal is unit length.
/// Throws jz::Error(InvalidArgument) for an index past the vertices or a creaseDeg out of range.
CreaseNormals creaseNormals(const TriangleSoup& soup, double creaseDeg = 40.0);

}  // namespace jz::surface

#pragma once
// Edges where the surface ends (used by one face only): the rims of cut holes and the border
// of an open sheet. The paper look draws them as the outline of a cut.
#include <cstdint>
#include <vector>

#include "core/triangle_soup.h"

namespace jz::surface {

struct BoundaryEdge {
  std::uint32_t a = 0, b = 0;  // vertex indices, in the direction of the face that owns it
  std::uint32_t face = 0;      // the one face on the edge (triangle index of the soup)
};

/// Every edge of soup used by exactly one face, in face order. Edges shared by three or more
/// faces are not boundary. Vertices are compared by index: weld the soup first.
/// Throws jz::Error(InvalidArgument) for an index past the vertices.
std::vector<BoundaryEdge> boundaryEdges(const TriangleSoup& soup);

}  // namespace jz::surface

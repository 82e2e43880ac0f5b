#pragma once
// A mesh exactly as a file holds it: positions at full double precision and triangles as
// vertex indices (polygons fanned from their first vertex), nothing merged, split or dropped.
// The readers fill it; surface::buildInputMesh turns it into the half-edge mesh.
#include <array>
#include <vector>

#include "core/math.h"

namespace jz::io {

struct RawMesh {
  std::vector<Vec3> positions;
  std::vector<std::array<int, 3>> triangles;  // 0-based indices into positions
  std::vector<int> triangleLine;              // source line of each triangle (OBJ), else empty
};

}  // namespace jz::io

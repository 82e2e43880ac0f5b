#pragma once
// Flat triangle arrays: the form in which a mesh crosses into the GPU modules, which must
// not see OpenMesh (docs/architecture.md: each dependency in its room).
#include <cstdint>
#include <vector>

#include "core/math.h"

namespace jz {

struct TriangleSoup {
  std::vector<glm::vec3> positions;    // one per vertex
  std::vector<glm::uvec3> triangles;   // vertex indices, counter-clockwise seen from outside
  [[nodiscard]] std::size_t faceCount() const { return triangles.size(); }
};

}  // namespace jz

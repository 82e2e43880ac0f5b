#pragma once
// The answer of a ray pick, shared by the CPU twin (surface/ray_pick.h) and the compute kernel
// (gpu/gpu_picker.h), which do not see each other, so the type lives below both.
#include <cstdint>

#include "core/math.h"

namespace jz {

struct PickHit {
  std::uint32_t triangle = 0;  // index into TriangleSoup::triangles
  double t = 0;                // ray parameter: distance from the origin along the unit direction
  Vec3 point{0};               // origin + t * direction, world units
};

}  // namespace jz

#pragma once
// Ray picking on the GPU (compute/pick.comp); CPU twin: surface/ray_pick.h. Same answer up to
// float rounding: nearest t > 0, ties to the smaller triangle index, both sides.
// Whether to use it at all: gpu/compute_policy.h.
#include <optional>

#include "core/triangle_soup.h"
#include "gpu/context.h"
#include "gpu/face_kernel.h"
#include "view/camera.h"
#include "view/pick_hit.h"

namespace jz::gpu {

class GpuPicker {
 public:
  /// Uploads soup once (triangle_corners.h) and builds the pipeline.
  GpuPicker(Context& ctx, const TriangleSoup& soup);
  /// Nearest hit of ray (world units, unit direction); nullopt when nothing is hit.
  /// t is float precision (about 1e-7 relative); point = origin + t * direction.
  std::optional<PickHit> pick(const Ray& ray);

 private:
  FaceKernel kernel_;  // its output: one candidate (t bits, triangle) per group
};

}  // namespace jz::gpu

#pragma once
// Distance from every triangle to a polyline on the GPU (compute/curve_distance.comp), the
// field of a strip region; CPU twin: surface/curve_distance.h. Whether to use it:
// gpu/compute_policy.h (on lavapipe the CPU twin wins, as for the point distance kernel).
#include <vector>

#include "core/math.h"
#include "core/triangle_soup.h"
#include "gpu/buffer.h"
#include "gpu/context.h"
#include "gpu/face_kernel.h"

namespace jz::gpu {

class GpuCurveDistance {
 public:
  /// Uploads soup once; each query sends only the polyline.
  GpuCurveDistance(Context& ctx, const TriangleSoup& soup);
  /// Distance (float, world units) from every face, in face order, to the polyline through
  /// points (>= 1 point; one point: the point).
  std::vector<float> distances(const std::vector<Vec3>& points);

 private:
  Context& ctx_;
  FaceKernel kernel_;
  Buffer points_;  // binding 1, grown as needed
  std::size_t pointCapacity_ = 0;
};

}  // namespace jz::gpu

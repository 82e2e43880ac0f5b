#pragma once
// Point-to-every-triangle distance on the GPU (compute/face_distance.comp); CPU twin:
// surface/face_distance.h. Whether to use it at all: gpu/compute_policy.h.
#include <vector>

#include "core/math.h"
#include "core/triangle_soup.h"
#include "gpu/context.h"
#include "gpu/face_kernel.h"

namespace jz::gpu {

class GpuFaceDistance {
 public:
  /// Uploads soup once; each query sends only the point.
  GpuFaceDistance(Context& ctx, const TriangleSoup& soup);
  /// Exact distance (float, world units) from p to every face, in face order.
  std::vector<float> distances(const Vec3& p);

 private:
  FaceKernel kernel_;
};

}  // namespace jz::gpu

#pragma once
// Point-to-every-triangle distance on the GPU (compute/face_distance.comp); CPU twin:
// surface/face_distance.h. Whether to use it at all: gpu/compute_policy.h.
#include <memory>
#include <vector>

#include "core/math.h"
#include "core/triangle_soup.h"
#include "gpu/buffer.h"
#include "gpu/compute_pipeline.h"
#include "gpu/context.h"
#include "gpu/triangle_corners.h"

namespace jz::gpu {

class GpuFaceDistance {
 public:
  /// Uploads soup once; each query sends only the point.
  GpuFaceDistance(Context& ctx, const TriangleSoup& soup);
  /// Exact distance (float, world units) from p to every face, in face order.
  std::vector<float> distances(const Vec3& p);

 private:
  Context& ctx_;
  TriangleCorners mesh_;
  std::uint32_t groups_ = 0;
  Buffer out_;
  std::unique_ptr<ComputePipeline> pipeline_;
};

}  // namespace jz::gpu

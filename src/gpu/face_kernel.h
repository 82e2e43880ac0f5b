#pragma once
// What the per-face kernels (gpu_picker.h, gpu_face_distance.h, gpu_curve_distance.h) share:
// the mesh's corners uploaded once (binding 0, triangle_corners.h), a compute pipeline whose
// last binding is an output buffer in host-readable memory, and per query one dispatch, a
// barrier to the host, the wait and the readback. Each kernel's grid-stride loop covers every
// face with however many groups it is given.
#include <cstdint>
#include <initializer_list>
#include <memory>

#include "core/math.h"
#include "core/triangle_soup.h"
#include "gpu/buffer.h"
#include "gpu/compute_pipeline.h"
#include "gpu/context.h"
#include "gpu/shader.h"
#include "gpu/triangle_corners.h"

namespace jz::gpu {

/// How a kernel is dispatched on a mesh of faceCount faces (> 0), and what it leaves.
struct FaceKernelGrid {
  std::uint32_t groups = 0;
  VkDeviceSize outputBytes = 0;
};
using FaceKernelGridFn = FaceKernelGrid (*)(const Context& ctx, std::uint32_t faceCount);

/// One float per face, one face per invocation on a GPU up to the dispatch limit; lavapipe
/// pays per group, so there 64 groups walk all faces (on 10k faces 0.29 ms with 64 groups
/// against 0.53 ms with one per 256 faces). Both distance kernels run local_size_x = 256.
FaceKernelGrid oneFloatPerFace(const Context& ctx, std::uint32_t faceCount);

struct FaceKernelShape {
  SpirvCode code;
  std::uint32_t pushConstantBytes = 0;
  /// Storage buffers between the corners and the output (bindings 1..inputs), given by
  /// bindInputs(); with none the set is bound at once.
  std::uint32_t inputs = 0;
};

class FaceKernel {
 public:
  /// Uploads soup; for a mesh with faces, builds the pipeline and the output buffer of grid's
  /// size. Throws jz::Error(GpuError) as uploadTriangleCorners and ComputePipeline do.
  FaceKernel(Context& ctx, const TriangleSoup& soup, const FaceKernelShape& shape,
             FaceKernelGridFn grid);

  [[nodiscard]] std::uint32_t faceCount() const { return mesh_.faceCount; }
  /// Subtracted from every corner; queries are sent relative to it.
  [[nodiscard]] const Vec3& centre() const { return mesh_.centre; }
  [[nodiscard]] std::uint32_t groups() const { return grid_.groups; }

  /// Points bindings 1..inputs at inputs, in order (not while a dispatch is pending: run()
  /// waits, so that holds). Only with faces.
  void bindInputs(std::initializer_list<const Buffer*> inputs);
  /// Dispatches with push (pushConstantBytes of it), waits, and copies the first bytes of the
  /// output to out. Only with faces.
  void run(const void* push, void* out, VkDeviceSize bytes);

 private:
  Context& ctx_;
  TriangleCorners mesh_;
  FaceKernelGrid grid_;
  Buffer output_;
  std::unique_ptr<ComputePipeline> pipeline_;
};

}  // namespace jz::gpu

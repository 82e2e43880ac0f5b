#pragma once
// Which twin of a per-face kernel (picking: gpu_picker.h / surface/ray_pick.h; distances:
// gpu_face_distance.h / surface/face_distance.h) to run on a device.
//
// Measured with bench/bench_gpu (Release, lavapipe on 2 cores, one query each, GPU time is
// the CPU clock around record + submit + fence + readback, after warm-up):
//   MEASUREMENTS_GO_HERE
// On a CPU device the "GPU" path is the same cores running a JIT-compiled shader plus the
// submit/fence round trip, so the plain C++ loop wins; on a real GPU the kernels win
// (DESIGN.md: "on a real GPU the kernels win").
#include "gpu/context.h"

namespace jz::gpu {

enum class ComputePath { Cpu, Gpu };

/// Cpu without a context or on a CPU device (lavapipe), Gpu otherwise.
inline ComputePath chooseComputePath(const Context* ctx) {
  return ctx && !ctx->isCpuDevice() ? ComputePath::Gpu : ComputePath::Cpu;
}

}  // namespace jz::gpu

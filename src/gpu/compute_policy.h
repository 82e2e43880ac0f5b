#pragma once
// Which twin of a per-face kernel (picking: gpu_picker.h / surface/ray_pick.h; distances:
// gpu_face_distance.h / surface/face_distance.h; a strip's curve distances:
// gpu_curve_distance.h / surface/curve_distance.h) to run on a device.
//
// On a CPU device (lavapipe) the "GPU" path is the same CPU cores running a JIT-compiled
// shader plus a submit/fence round trip per query, and bench/bench_gpu shows it no faster than
// one core running the double-precision C++ twin (pick and point distance, 10k-1M faces). The
// curve distance kernel beats its whole-mesh CPU twin even there, but not the strip's own CPU
// growth, which measures only the faces it reaches (bench_regions): so on a CPU device the
// CPU path is taken for all three. On a real GPU the kernels are taken; that choice rests on
// the kernels' parallel shape, not on a measurement in this repository. The figures, with the
// commands that print them: bench/README.md ("GPU kernels") and docs/architecture.md ("Where
// the GPU is used").
#include "gpu/context.h"

namespace jz::gpu {

enum class ComputePath { Cpu, Gpu };

/// Cpu without a context or on a CPU device (lavapipe), Gpu otherwise.
inline ComputePath chooseComputePath(const Context* ctx) {
  return ctx && !ctx->isCpuDevice() ? ComputePath::Gpu : ComputePath::Cpu;
}

}  // namespace jz::gpu

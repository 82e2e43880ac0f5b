#pragma once
// Which twin of a per-face kernel (picking: gpu_picker.h / surface/ray_pick.h; distances:
// gpu_face_distance.h / surface/face_distance.h) to run on a device.
//
// Measured with bench/bench_gpu (Release, lavapipe/llvmpipe on this 2-core VM, medians of 3,
// one query; the GPU column is the CPU clock around record + submit + fence + readback after
// warm-up, the CPU column one core running the double-precision twin):
//   faces        pick GPU   pick CPU   distance GPU   distance CPU
//   10k          0.35 ms    0.08 ms    0.18 ms        0.10 ms
//   100k         0.85 ms    0.85 ms    1.5 ms         1.0 ms
//   1M           14 ms      8.5 ms     15 ms          10 ms
// (the machine is shared: under load the GPU column doubles, the CPU one moves less).
// On a CPU device the "GPU" path is the same two cores running a JIT-compiled shader plus the
// submit/fence round trip, and it still loses to one core of plain C++; DESIGN.md says the
// kernels win on a real GPU (not measured here: this machine has none).
#include "gpu/context.h"

namespace jz::gpu {

enum class ComputePath { Cpu, Gpu };

/// Cpu without a context or on a CPU device (lavapipe), Gpu otherwise.
inline ComputePath chooseComputePath(const Context* ctx) {
  return ctx && !ctx->isCpuDevice() ? ComputePath::Gpu : ComputePath::Cpu;
}

}  // namespace jz::gpu

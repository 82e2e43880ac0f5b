#pragma once
// Which twin of a per-face kernel (picking: gpu_picker.h / surface/ray_pick.h; distances:
// gpu_face_distance.h / surface/face_distance.h; a strip's curve distances:
// gpu_curve_distance.h / surface/curve_distance.h) to run on a device.
//
// Measured with bench/bench_gpu (Release, lavapipe/llvmpipe on this 2-core VM, medians of 3,
// one query; the GPU column is the CPU clock around record + submit + fence + readback after
// warm-up, the CPU column one core running the double-precision twin):
//   faces        pick GPU   pick CPU   distance GPU   distance CPU
//   10k          0.35 ms    0.08 ms    0.18 ms        0.10 ms
//   100k         0.85 ms    0.85 ms    1.5 ms         1.0 ms
//   1M           14 ms      8.5 ms     15 ms          10 ms
// (the machine is shared: under load the GPU column doubles, the CPU one moves less).
// The curve distance kernel (gpu_curve_distance.h, a strip's field: every face against a
// 200-point polyline; bench_gpu BM_CurveDistance*, wall clock, same run, loaded machine):
//   10k 99 ms GPU / 263 ms CPU twin, 100k 1.0 s / 2.8 s, 1M 10 s / 23 s.
// It beats its whole-mesh CPU twin even on lavapipe, but not the strip's own CPU growth, which
// measures only the faces it reaches (bench_regions: about 1 µs per region face, 1.8 ms for a
// 1.6k-face strip on any mesh size): so on a CPU device the CPU path stays; on a real GPU the
// kernel is taken like the others (not measured here).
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

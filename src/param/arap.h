#pragma once
// As-rigid-as-possible refinement of a chart: the local/global iteration of Liu, Zhang, Xu,
// Gotsman, Gortler, "A Local/Global Approach to Mesh Parameterization" (SGP 2008). Started
// from Tutte's embedding it brings a fold-free chart close to an isometry where the surface
// allows, so a pattern keeps its size on it. Each global step is taken only as far as it keeps
// the chart as good as it was (no more flipped triangles, border crossings or branch points:
// the step is halved until it does), which keeps a fold-free start fold-free.
#include <atomic>
#include <vector>

#include "param/chart.h"
#include "surface/mesh.h"

namespace jz::param {

struct ArapOptions {
  int iterations = 30;  // local/global rounds
  int maxHalvings = 12;  // line search: step sizes 1, 1/2, ... 2^-maxHalvings, then stop
  double stopBelow = 1e-5;  // stop when a round lowers the energy by less than this share
  /// Set by another thread when the chart is no longer wanted: no further round starts.
  const std::atomic<bool>* cancel = nullptr;
  /// An elimination order of the chart's vertices (param::chartVertexOrder of the chart that
  /// Chart::fromFaces builds from the same faces, as for LscmOptions::vertexOrder). The
  /// global step's matrix is factored in it, restricted to the free vertices; null: in AMD's. Throws jz::Error(InvalidArgument) unless it is a permutation of the chart's
  /// vertices.
  const std::vector<int>* vertexOrder = nullptr;
};

struct ArapStats {
  std::vector<double> energy;  // arapEnergy (to rounding) before the first round, after each
  int rounds = 0;              // rounds that moved the chart
  int halvings = 0;            // total step halvings
  /// The refined chart's flipped triangles, border crossings and branch vertices as the line
  /// search last counted them (it counts the interior's branch points only when a step could
  /// change them): the same as flippedCount(), borderCrossings() and branchVertices().
  std::size_t flipped = 0, crossings = 0, branches = 0;
};

/// E = sum_T A_T ||J_T - R_T||_F^2 with R_T the rotation closest to the Jacobian J_T of the
/// face's map surface -> chart, i.e. sum_T A_T ((sigma1 - 1)^2 + (sigma2 - 1)^2) with signed
/// sigma2 (param/distortion.h). Zero exactly for an isometry; degenerate faces count nothing.
double arapEnergy(const surface::Mesh& mesh, const Chart& chart);

/// Refines chart.uv in place. Local step: R_T from the current Jacobians (the unit vector
/// along (a + d, c - b), no trig call), computed with the energy of the same chart. Global
/// step: the Poisson system sum_T A_T G_T^T G_T u = sum_T A_T G_T^T r_T (cotangent
/// Laplacian, one vertex held where it is), factored once (SimplicialLDLT), both coordinates
/// solved together. For fixed rotations the energy is convex along the step, and the local
/// step never raises it, so the energy never rises whatever step the line search keeps.
/// Deterministic. Throws jz::Error(SolverFailed) if the factorization fails.
ArapStats refineArap(const surface::Mesh& mesh, Chart& chart, const ArapOptions& options = {});

}  // namespace jz::param

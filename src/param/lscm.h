#pragma once
// Least Squares Conformal Maps (Lévy, Petitjean, Ray, Maillot, SIGGRAPH 2002), used by the
// paper (§5.1) to flatten the region a pattern is drawn in.
#include <Eigen/Sparse>

#include "param/chart.h"
#include "surface/mesh.h"

namespace jz::param {

/// The sparse Cholesky that solves LSCM's Hermitian system (same system, same minimizer).
enum class LscmSolver {
  Auto,            // Cholmod from kCholmodMinVertices free vertices on (when built with it)
  SimplicialLdlt,  // Eigen's SimplicialLDLT, AMD ordering (or LscmOptions::vertexOrder):
                   // fastest on small charts
  Cholmod,         // CHOLMOD's supernodal LL^T (BLAS-3 on dense blocks of the factor, one
                   // BLAS thread): its cost per face stays flat on large charts, where the
                   // simplicial factorization's fill makes it grow
};

/// Below this many free vertices Auto keeps SimplicialLDLT (bench_lscm: the crossover).
inline constexpr int kCholmodMinVertices = 1500;

/// Whether the build has CHOLMOD (Debian's libsuitesparse-dev); without it Cholmod and Auto
/// both use SimplicialLDLT.
bool cholmodAvailable();

struct LscmOptions {
  /// Local vertex indices to pin; empty = the two boundary vertices farthest apart
  /// (Lévy et al. pin two vertices; any two distinct ones give the same map up to similarity).
  std::vector<int> pinned;
  /// Their positions; default (0,0) and (d,0), d = their 3D distance.
  std::vector<Vec2> pinnedUv;
  LscmSolver solver = LscmSolver::Auto;
  /// An elimination order of the chart's vertices (param::chartVertexOrder of the chart that
  /// Chart::fromFaces builds from the same faces: a chart policy computes it once per region
  /// for all its solvers). Either solver factors in it, restricted to the free vertices; null:
  /// the solver's own (nested dissection of the free vertices for CHOLMOD, AMD for
  /// SimplicialLDLT). Throws jz::Error(InvalidArgument) unless it is a permutation of the
  /// chart's vertices.
  const std::vector<int>* vertexOrder = nullptr;
};

/// Flattens the region given by faces. Precondition: the region is connected, genus 0, with
/// at least one boundary loop (surface::RegionTopology::isPlanar). Returns the chart with uv
/// set. Throws jz::Error(SolverFailed) if the factorization fails (e.g. all faces degenerate).
/// Cost: one sparse Cholesky factorization (options.solver) of a V x V complex Hermitian
/// system (Lévy et al.'s complex form; see lscm.cpp). Deterministic: the same input gives
/// the same bits whatever the solver's thread settings (CHOLMOD's BLAS is pinned to one
/// thread).
Chart computeLscm(const surface::Mesh& mesh, const std::vector<surface::FaceId>& faces,
                  const LscmOptions& options = {});

/// The LSCM quadratic form Q (2V x 2V, unknowns interleaved u0 v0 u1 v1 ...), such that the
/// conformal energy is E(U) = U^T Q U = sum_T A_T/2 ((u_x - v_y)^2 + (u_y + v_x)^2).
/// Identity (derived in lscm.cpp): E(U) = E_Dirichlet(U) - Area(U), the Dirichlet energy
/// 1/2 sum_T A_T (|grad u|^2 + |grad v|^2) minus the signed area of the image.
Eigen::SparseMatrix<double> lscmQuadraticForm(const surface::Mesh& mesh, const Chart& chart);

/// E(U) for the chart's current uv.
double lscmEnergy(const surface::Mesh& mesh, const Chart& chart);

}  // namespace jz::param

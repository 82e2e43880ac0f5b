#pragma once
// A chart that cannot fold: Tutte's embedding (Tutte 1963) with mean-value weights (Floater,
// "Mean value coordinates", CAGD 2003), made symmetric. The outer border is laid on a circle by
// arc length; every other vertex is a weighted mean of its neighbours. With positive weights,
// symmetric or not, and a strictly convex border the map is an embedding (Floater,
// "One-to-one piecewise linear mappings over triangulations", Math. Comp. 2003): no flipped
// triangle, no overlap. LSCM can fold on strongly curved regions; this is the fallback of
// scene/chart_policy.h, refined by param/arap.h.
#include "param/chart.h"
#include "surface/mesh.h"

namespace jz::param {

/// The weights of Tutte's system; both are positive, so both give an embedding.
enum class TutteWeights {
  /// w_ij = sqrt(m_ij m_ji), m_ij Floater's mean-value weight of j at i (why this mean:
  /// tutte.cpp): a symmetric positive definite system (an M-matrix), solved by a sparse
  /// Cholesky in nested-dissection order (or TutteOptions::vertexOrder); where rounding folds a triangle of its solution
  /// anyway, the chart is Floater's (MeanValue) instead.
  SymmetricMeanValue,
  /// Floater's mean-value weights as they are (not symmetric, reproduce linear functions):
  /// a sparse LU (Eigen SparseLU, COLAMD), which costs more than the Cholesky (bench_lscm
  /// tutte/*). ARAP (param/arap.h) refines either start as well.
  MeanValue,
};

struct TutteOptions {
  TutteWeights weights = TutteWeights::SymmetricMeanValue;
  /// An elimination order of the chart's vertices (param::chartVertexOrder of the chart that
  /// Chart::fromFaces builds from the same faces, as for LscmOptions::vertexOrder). The
  /// symmetric system is factored in it, restricted to the interior vertices, with the fan
  /// centres last; null: in nested-dissection order of the interior vertices. Throws jz::Error(InvalidArgument) unless it is a
  /// permutation of the chart's vertices.
  const std::vector<int>* vertexOrder = nullptr;
};

/// Flattens the region given by faces. Precondition: connected, genus 0, at least one border
/// loop (surface::RegionTopology::isPlanar). The longest border loop (3D length) goes on a
/// circle of that perimeter (so the chart is roughly at model scale); each other border loop
/// (an inner hole) is closed for the solve by a virtual fan around its centroid, which keeps
/// the theorem's disk and is dropped afterwards. Deterministic: depends only on the order of
/// faces given. Throws jz::Error(SolverFailed) if the sparse factorization fails.
/// Cost: one sparse factorization of the interior vertices' system: for the default weights
/// Eigen's SimplicialLDLT in the order of param/nested_dissection.h or the one given (no other
/// library), and
/// the sparse LU besides where its solution folds.
Chart computeTutte(const surface::Mesh& mesh, const std::vector<surface::FaceId>& faces,
                   const TutteOptions& options = {});

/// Border loops of a chart as local vertex indices, each following the region's orientation
/// (interior on the left), in the order of their first edge in the chart's triangles.
std::vector<std::vector<int>> borderLoops(const Chart& chart);

}  // namespace jz::param

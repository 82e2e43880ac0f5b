#pragma once
// A chart that cannot fold: Tutte's embedding (Tutte 1963) with Floater's mean-value weights
// (Floater, "Mean value coordinates", CAGD 2003). The outer border is laid on a circle by
// arc length; every other vertex is the weighted mean of its neighbours. With positive
// weights and a strictly convex border the map is an embedding (Floater 1997/2003): no
// flipped triangle, no overlap. LSCM can fold on strongly curved regions; this is the
// fallback of scene/chart_policy.h, refined by param/arap.h.
#include "param/chart.h"
#include "surface/mesh.h"

namespace jz::param {

/// Flattens the region given by faces. Precondition: connected, genus 0, at least one border
/// loop (surface::RegionTopology::isPlanar). The longest border loop (3D length) goes on a
/// circle of that perimeter (so the chart is roughly at model scale); each other border loop
/// (an inner hole) is closed for the solve by a virtual fan around its centroid, which keeps
/// the theorem's disk and is dropped afterwards. Deterministic: depends only on the order of
/// faces given. Throws jz::Error(SolverFailed) if the sparse LU fails.
/// Cost: one sparse LU (Eigen SparseLU, COLAMD) of the interior vertices' system.
Chart computeTutte(const surface::Mesh& mesh, const std::vector<surface::FaceId>& faces);

/// Border loops of a chart as local vertex indices, each following the region's orientation
/// (interior on the left), in the order of their first edge in the chart's triangles.
std::vector<std::vector<int>> borderLoops(const Chart& chart);

}  // namespace jz::param

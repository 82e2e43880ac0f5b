#pragma once
// The placements whose region is not the paper's Euclidean circle (§4.2): strips
// along a drawn curve, regions inside a drawn boundary, and circles grown by geodesic
// distance. preparePlacement (place_pattern.cpp) hands them here; this file builds the region
// (surface/strip_region.h, boundary_region.h, geodesic_distance.h), its LSCM chart, and lays
// the pattern out along the curve's image in the chart (crescent-bars' central line,
// free-line's spline) or inside the region's chart outline (crescent-region).
#include "scene/place_pattern.h"

namespace jz::scene {

/// What preparePlacement returns, for the placements whose ValidPlacement::drawnOrGeodesic()
/// (preparePlacement checked the anchor's face). p.region.samples must hold the curve's
/// resolved 3D samples (strip, boundary). Throws jz::Error like preparePlacement; never
/// modifies mesh. result.visited lists every face read. modelDiagonal: the mesh's bounding-box
/// diagonal (param/embedding_problem.h).
PreparedPlacement prepareCurvePlacement(const surface::Mesh& mesh, const ValidPlacement& p,
                                        const SurfaceAnchor& anchor, const PlaceOptions& options,
                                        double modelDiagonal);

/// The outline of a chart whose region is a disk: its border as one counter-clockwise loop.
geom2::Loop chartOutline(const param::Chart& chart);

}  // namespace jz::scene

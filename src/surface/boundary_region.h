#pragma once
// Region inside a boundary drawn on the surface (paper §4.2, GCP2 / Fig. 4b): the closed
// curve marks every mesh edge it crosses as a boundary edge, then the paper's flood fill grows
// ring by ring from the seed face over edges that are not boundary edges.
//
// Embedding: the curve's dense samples are a chain of faces in which consecutive faces share
// an edge (surface_curve.h); each shared edge is crossed, so it is marked. Where the curve
// runs exactly through a vertex, the edges of the shorter fan between the two faces are
// marked. Back-and-forth excursions across one edge (a stroke that runs along an edge) cancel.
#include <vector>

#include "surface/region.h"
#include "surface/surface_curve.h"

namespace jz::surface {

struct BoundaryRegion {
  Region region;                 // faces in fill order; faces[0] is the seed
  std::size_t boundaryEdges = 0; // mesh edges the curve crosses
  std::size_t otherSide = 0;     // faces on the far side counted (up to the region's size)
};

/// The faces inside closed curve boundary that contain seed. Throws jz::Error
/// (InvalidArgument) with the reason: the curve is not closed or has < 3 samples; it crosses
/// itself (an edge crossed by two parts of it; names the sample and the point); it does not
/// separate the surface (the fill reaches both sides of it: the curve does not close around
/// the seed); the seed lies outside (its side is the larger one). visited (if given) receives
/// every face read: the region, its one-ring, the part of the other side counted.
BoundaryRegion fillInsideBoundary(const Mesh& mesh, const SurfaceCurve& boundary, FaceId seed,
                                  std::vector<FaceId>* visited = nullptr);

/// The mesh edges boundary crosses (vertex pairs, smaller id first), as fillInsideBoundary
/// marks them.
std::vector<std::array<VertexId, 2>> boundaryEdges(const Mesh& mesh, const SurfaceCurve& boundary);

}  // namespace jz::surface

#pragma once
// Region of constant width w_g along a surface curve (paper §4.2, Fig. 8): the curve is
// resampled every w_g/2 into circle centres C_i, the faces around each centre are grown as in
// §4.1 (growCircularRegion from the centre's face) and the regions are united.
//
// One refinement of the paper: the paper's circles of radius w_g/2 centred w_g/2 apart leave
// scallops between centres (only sqrt(3)/2 * w_g/2 is covered midway), so growth i measures the
// distance to the piece of curve between C_i and C_(i+1) instead of to C_i alone (a capsule
// instead of a circle). The union is then exactly the faces within w_g/2 of the curve, plus
// the faces the curve crosses.
#include <vector>

#include "surface/region.h"
#include "surface/surface_curve.h"

namespace jz::surface {

enum class RegionDistance {
  Euclidean,  // the paper's 3D distance (§4.1)
  Geodesic,   // along the surface: heat method on a local patch (geodesic_distance.h)
};

struct StripRegion {
  Region region;                       // faces, piece by piece in curve order
  std::vector<std::size_t> centres;    // sample indices of the centres C_i
};

/// Strip of width (w_g, model units, > 0) along curve (open, on mesh). visited (if given)
/// receives every face read (the region, its one-ring, the geodesic patch). curveField (if
/// given) is every face's Euclidean distance to the whole curve, precomputed (the GPU kernel
/// gpu/gpu_curve_distance.h, or its CPU twin surface/curve_distance.h): growth then reads it
/// instead of measuring each piece; the union is the same set of faces.
StripRegion growStripRegion(const Mesh& mesh, const SurfaceCurve& curve, double width,
                            RegionDistance distance = RegionDistance::Euclidean,
                            std::vector<FaceId>* visited = nullptr,
                            const FaceDistanceFn& curveField = {});

/// Circular region (§4.1) with the chosen distance: Euclidean is growCircularRegion itself;
/// Geodesic grows over the faces whose geodesic distance from centre is below radius.
Region growRegionByDistance(const Mesh& mesh, const SurfacePoint& centre, double radius,
                            RegionDistance distance, std::vector<FaceId>* visited = nullptr);

/// Every face of region and its edge neighbours: what breadth-first growth reads.
void appendOneRing(const Mesh& mesh, const Region& region, std::vector<FaceId>& visited);

}  // namespace jz::surface

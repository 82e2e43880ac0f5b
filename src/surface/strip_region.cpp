#include "surface/strip_region.h"

#include <algorithm>
#include <cmath>
#include <optional>
#include <unordered_set>

#include "core/error.h"
#include "surface/geodesic_distance.h"
#include "surface/segment_triangle_distance.h"
#include "surface/triangle_geometry.h"

namespace jz::surface {

void appendOneRing(const Mesh& mesh, const Region& region, std::vector<FaceId>& visited) {
  for (FaceId f : region.faces) {
    visited.push_back(f);
    for (FaceId g : mesh.faceNeighbors(f))
      if (g != kInvalid) visited.push_back(g);
  }
}

Region growRegionByDistance(const Mesh& mesh, const SurfacePoint& centre, double radius,
                            RegionDistance distance, std::vector<FaceId>* visited) {
  Region r;
  if (distance == RegionDistance::Euclidean) {
    r = growCircularRegion(mesh, centre.face, centre.position, radius);
  } else {
    const LocalGeodesic geo(mesh, {centre}, radius, {}, visited);
    r = growCircularRegion(mesh, centre.face, centre.position, radius, [&](FaceId f) {
      const auto p = mesh.facePositions(f);
      return std::max(geo.faceDistance(f), pointTriangleDistance(centre.position, p[0], p[1], p[2]));
    });
  }
  if (visited) appendOneRing(mesh, r, *visited);
  return r;
}

StripRegion growStripRegion(const Mesh& mesh, const SurfaceCurve& curve, double width,
                            RegionDistance distance, std::vector<FaceId>* visited,
                            const FaceDistanceFn& curveField) {
  JZ_ASSERT(!curve.samples.empty(), "empty curve");
  if (!(width > 0) || !std::isfinite(width))
    throw Error(ErrorCode::InvalidArgument, "strip width must be > 0");
  const double half = 0.5 * width;
  StripRegion out;
  // Centres every w_g/2 of arc length (both ends included).
  const double len = curve.length();
  const int pieces = std::max(1, int(std::ceil(len / half - 1e-9)));
  for (int i = 0; i <= pieces; ++i) {
    const std::size_t s = curve.sampleAt(len * i / pieces);
    if (out.centres.empty() || s != out.centres.back()) out.centres.push_back(s);
  }
  std::unordered_set<FaceId> in;
  auto unite = [&](const Region& r) {
    for (FaceId f : r.faces)
      if (in.insert(f).second) out.region.faces.push_back(f);
    if (visited) appendOneRing(mesh, r, *visited);
  };
  // Geodesic: one heat solve with the whole curve as source; each growth takes the larger of
  // the two lower bounds of a face's distance (geodesic_distance.h).
  std::optional<LocalGeodesic> geo;
  if (distance == RegionDistance::Geodesic) geo.emplace(mesh, curve.samples, half, GeodesicOptions{}, visited);
  // A precomputed field is float (the GPU kernel): within its rounding of w_g/2 a face is
  // measured again in double against the whole curve, so the kernel's strip is the CPU's.
  double magnitude = half;
  for (const auto& s : curve.samples)
    magnitude = std::max({magnitude, std::abs(s.position.x), std::abs(s.position.y), std::abs(s.position.z)});
  const double fieldSlack = 1e-5 * magnitude;
  auto exactToCurve = [&](FaceId f) {
    const auto p = mesh.facePositions(f);
    double d = pointTriangleDistance(curve.samples[0].position, p[0], p[1], p[2]);
    for (std::size_t s = 0; s + 1 < curve.samples.size(); ++s)
      d = std::min(d, segmentTriangleDistance(curve.samples[s].position, curve.samples[s + 1].position, p[0],
                                              p[1], p[2]));
    return d;
  };
  for (std::size_t i = 0; i < out.centres.size(); ++i) {
    // The piece of curve this growth measures against: from centre i to centre i+1.
    const std::size_t a = out.centres[i];
    const std::size_t b = i + 1 < out.centres.size() ? out.centres[i + 1] : a;
    // With the whole curve's field, one growth reaches every centre the curve's face chain
    // connects: the others add nothing (and would each walk the whole strip again).
    if (curveField && in.count(curve.samples[a].face)) continue;
    // A ball around the piece's samples (centre: their mean; radius with a little slack for
    // rounding, so that the lower bound never passes the exact distance).
    Vec3 ball(0);
    for (std::size_t s = a; s <= b; ++s) ball += curve.samples[s].position;
    ball /= double(b - a + 1);
    double ballRadius = 0;
    for (std::size_t s = a; s <= b; ++s) ballRadius = std::max(ballRadius, glm::length(curve.samples[s].position - ball));
    ballRadius = ballRadius * (1 + 1e-9) + 1e-12 * magnitude;
    auto dist = [&](FaceId f) {
      if (curveField) {
        double d = curveField(f);
        if (std::abs(d - half) <= fieldSlack) d = exactToCurve(f);
        return geo ? std::max(d, geo->faceDistance(f)) : d;
      }
      // Growth only compares the distance with w_g/2, so bounds decide most faces without
      // the piece's segments: the piece's end samples (upper bounds) and its bounding ball
      // (a lower bound). Either way the comparison is the exact distance's.
      const auto p = mesh.facePositions(f);
      double d = pointTriangleDistance(curve.samples[a].position, p[0], p[1], p[2]);
      if (d >= half && b != a) d = std::min(d, pointTriangleDistance(curve.samples[b].position, p[0], p[1], p[2]));
      if (d >= half) {
        const double lower = pointTriangleDistance(ball, p[0], p[1], p[2]) - ballRadius;
        if (lower >= half) return geo ? std::max(lower, geo->faceDistance(f)) : lower;
        for (std::size_t s = a; s < b; ++s)
          d = std::min(d, segmentTriangleDistance(curve.samples[s].position,
                                                  curve.samples[s + 1].position, p[0], p[1], p[2]));
      }
      return geo ? std::max(d, geo->faceDistance(f)) : d;
    };
    unite(growCircularRegion(mesh, curve.samples[a].face, curve.samples[a].position, half, dist));
  }
  return out;
}

}  // namespace jz::surface

#pragma once
// Surface regions a pattern is cut into (paper §4).
#include <functional>
#include <optional>
#include <vector>

#include "surface/mesh.h"

namespace jz::surface {

struct Region {
  std::vector<FaceId> faces;  // in growth order; faces[0] is the seed
};

/// Distance used by region growing for one face; the CPU default is the exact
/// point-triangle distance. A GPU path passes precomputed per-face distances.
using FaceDistanceFn = std::function<double(FaceId)>;

/// Circular region of §4.1: breadth-first growth from seed over edge-neighbours whose
/// distance from centre is below radius (the paper's T = k * l_e / 2). Visits only the
/// region and its one-ring, so the cost grows with the region, not with the mesh.
/// Precondition: seed is a valid face (it is always included).
/// visited (if given) receives every face whose distance was evaluated (the region and the
/// rejected faces around it): what the result depends on (scene::Engine's dependencies).
Region growCircularRegion(const Mesh& mesh, FaceId seed, const Vec3& centre, double radius,
                          const FaceDistanceFn& distance = {},
                          std::vector<FaceId>* visited = nullptr);

/// growCircularRegion that gives up as soon as the faces grown so far have more area than
/// maxArea, summed in growth order (as regionArea sums the result): nullopt then, and the
/// region growCircularRegion gives otherwise. The sum only grows as faces are added (areas are
/// not negative), so a region given up on has more than maxArea whatever is added to it (its
/// holes). visited receives the faces looked at until then.
std::optional<Region> growCircularRegionUpTo(const Mesh& mesh, FaceId seed, const Vec3& centre, double radius,
                                             double maxArea, const FaceDistanceFn& distance = {},
                                             std::vector<FaceId>* visited = nullptr);

/// Sum of the faces' areas (Mesh::faceArea) in the order given.
double regionArea(const Mesh& mesh, const std::vector<FaceId>& faces);

/// The bounding box of the faces' corners; a face listed more than once counts once (the
/// engine's box of every face an attempt read: growth, hole filling and the smaller region
/// read many faces again).
Box3 facesBox(const Mesh& mesh, const std::vector<FaceId>& faces);

/// Sum of the areas of the faces (in the order given) whose distance from centre
/// (pointTriangleDistance) is at most r.
double areaWithin(const Mesh& mesh, const std::vector<FaceId>& faces, const Vec3& centre, double r);

/// Closes small holes of a region: a component of the complement that touches the region
/// only, reaches no mesh boundary and has at most maxHoleFaces faces is added, except the
/// largest one when all are small and the region reaches no mesh boundary (that one is then
/// its outside). Needed because a Euclidean ball can leave out a face surrounded by
/// included faces on a concave surface. Cost: bounded by maxHoleFaces per hole. The result
/// does not depend on the order of region.faces. visited (if given) receives the complement
/// faces it looked at.
void fillRegionHoles(const Mesh& mesh, Region& region, std::size_t maxHoleFaces,
                     std::vector<FaceId>* visited = nullptr);

/// Sorts faces into a canonical order that depends on geometry only (the positions of each
/// face's vertices, in Mesh::faceVertices' canonical rotation), not on face ids: charts and
/// cuts built from a region in this order are the same whatever ids the faces have.
void sortCanonically(const Mesh& mesh, std::vector<FaceId>& faces);

struct RegionTopology {
  std::size_t boundaryLoops = 0;
  long eulerCharacteristic = 0;  // V - E + F of the region's faces
  std::size_t components = 0;
  std::size_t nonManifoldVertices = 0;
  /// Genus 0 with at least one boundary: LSCM gives a flat chart (holes are allowed).
  [[nodiscard]] bool isPlanar() const {
    return components == 1 && boundaryLoops >= 1 && nonManifoldVertices == 0 &&
           eulerCharacteristic == 2 - long(boundaryLoops);
  }
  [[nodiscard]] bool isDisk() const { return isPlanar() && boundaryLoops == 1; }
};

RegionTopology regionTopology(const Mesh& mesh, const Region& region);

}  // namespace jz::surface

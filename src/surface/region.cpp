#include "surface/region.h"

#include <deque>
#include <unordered_map>
#include <unordered_set>

#include "core/error.h"
#include "surface/topology.h"
#include "surface/triangle_geometry.h"

namespace jz::surface {

Region growCircularRegion(const Mesh& mesh, FaceId seed, const Vec3& centre, double radius,
                          const FaceDistanceFn& distance) {
  JZ_ASSERT(seed >= 0 && std::size_t(seed) < mesh.faceCount(), "seed face out of range");
  auto dist = [&](FaceId f) {
    if (distance) return distance(f);
    const auto p = mesh.facePositions(f);
    return pointTriangleDistance(centre, p[0], p[1], p[2]);
  };
  // The paper's pseudo code (§4.2) grows ring by ring through a queue; a FIFO does the same.
  Region region;
  std::unordered_set<FaceId> seen{seed};
  std::deque<FaceId> queue{seed};
  while (!queue.empty()) {
    const FaceId f = queue.front();
    queue.pop_front();
    region.faces.push_back(f);
    for (FaceId g : mesh.faceNeighbors(f)) {
      if (g == kInvalid || !seen.insert(g).second) continue;
      if (dist(g) < radius) queue.push_back(g);
    }
  }
  return region;
}

void fillRegionHoles(const Mesh& mesh, Region& region, std::size_t maxHoleFaces) {
  std::unordered_set<FaceId> in(region.faces.begin(), region.faces.end());
  std::unordered_set<FaceId> rejected;  // complement faces known to be outside
  std::vector<FaceId> frontier;
  for (FaceId f : region.faces)
    for (FaceId g : mesh.faceNeighbors(f))
      if (g != kInvalid && !in.count(g)) frontier.push_back(g);
  for (FaceId start : frontier) {
    if (in.count(start) || rejected.count(start)) continue;
    // Flood the complement from start, bounded; a hole is closed (no mesh boundary edge).
    std::vector<FaceId> comp{start};
    std::unordered_set<FaceId> compSet{start};
    bool isHole = true;
    for (std::size_t i = 0; i < comp.size() && isHole; ++i) {
      for (FaceId g : mesh.faceNeighbors(comp[i])) {
        if (g == kInvalid) {
          isHole = false;  // touches a mesh boundary: this is the outside (or a real hole)
          break;
        }
        if (in.count(g) || compSet.count(g)) continue;
        if (rejected.count(g) || comp.size() >= maxHoleFaces) {
          isHole = false;
          break;
        }
        compSet.insert(g);
        comp.push_back(g);
      }
    }
    if (isHole) {
      for (FaceId g : comp) {
        in.insert(g);
        region.faces.push_back(g);
      }
    } else {
      rejected.insert(comp.begin(), comp.end());
    }
  }
}

RegionTopology regionTopology(const Mesh& mesh, const Region& region) {
  std::vector<std::array<int, 3>> tris;
  tris.reserve(region.faces.size());
  for (FaceId f : region.faces) tris.push_back(mesh.faceVertices(f));
  const TopologyReport t = analyzeTopology(tris);
  RegionTopology r;
  r.boundaryLoops = t.boundaryLoops;
  r.eulerCharacteristic = t.eulerCharacteristic();
  r.components = t.components;
  r.nonManifoldVertices = t.nonManifoldVertices;
  return r;
}

}  // namespace jz::surface

#include "surface/region.h"

#include <algorithm>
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
  std::unordered_set<FaceId> seen;  // complement faces already assigned to a component
  struct Component {
    std::vector<FaceId> faces;
    bool outside = false;  // too big, or reaches a mesh boundary: not a hole
  };
  std::vector<Component> comps;
  std::vector<FaceId> frontier;
  for (FaceId f : region.faces)
    for (FaceId g : mesh.faceNeighbors(f))
      if (g != kInvalid && !in.count(g)) frontier.push_back(g);
  for (FaceId start : frontier) {
    if (seen.count(start)) continue;
    // Flood the complement from start, bounded by maxHoleFaces.
    Component c;
    c.faces.push_back(start);
    seen.insert(start);
    for (std::size_t i = 0; i < c.faces.size() && !c.outside; ++i) {
      for (FaceId g : mesh.faceNeighbors(c.faces[i])) {
        if (g == kInvalid) {
          c.outside = true;  // touches a mesh boundary: the outside, or a real hole of the mesh
          break;
        }
        if (in.count(g) || seen.count(g)) continue;
        if (c.faces.size() >= maxHoleFaces) {
          c.outside = true;
          break;
        }
        seen.insert(g);
        c.faces.push_back(g);
      }
    }
    comps.push_back(std::move(c));
  }
  // If the region does not reach a mesh boundary, its outside is a complement component too,
  // and it may be small (a big region on a closed mesh): the largest one is then the outside,
  // never a hole (filling it would close the region).
  bool touchesMeshBoundary = false;
  for (FaceId f : region.faces)
    for (FaceId g : mesh.faceNeighbors(f)) touchesMeshBoundary |= (g == kInvalid);
  if (!touchesMeshBoundary && !comps.empty() && std::none_of(comps.begin(), comps.end(), [](const Component& c) { return c.outside; })) {
    auto largest = std::max_element(comps.begin(), comps.end(), [](const Component& a, const Component& b) {
      return a.faces.size() < b.faces.size();
    });
    largest->outside = true;
  }
  for (const Component& c : comps)
    if (!c.outside) region.faces.insert(region.faces.end(), c.faces.begin(), c.faces.end());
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

#pragma once
// Topology measured from the face list alone (not from OpenMesh's half-edges), so tests of
// the cutter check it with code that shares nothing with the code that built the mesh.
#include <array>
#include <vector>

#include "surface/mesh.h"

namespace jz::surface {

struct TopologyReport {
  std::size_t vertices = 0;        // referenced vertices
  std::size_t edges = 0;
  std::size_t faces = 0;
  std::size_t boundaryLoops = 0;
  std::size_t components = 0;      // face-connected components
  std::size_t nonManifoldEdges = 0;   // used by > 2 faces, or twice in the same direction
  std::size_t nonManifoldVertices = 0;  // faces around the vertex form more than one fan
  std::size_t degenerateFaces = 0;     // repeated vertex index
  [[nodiscard]] bool isManifold() const {
    return nonManifoldEdges == 0 && nonManifoldVertices == 0 && degenerateFaces == 0;
  }
  /// V - E + F over referenced vertices.
  [[nodiscard]] long eulerCharacteristic() const {
    return long(vertices) - long(edges) + long(faces);
  }
};

TopologyReport analyzeTopology(const std::vector<std::array<int, 3>>& triangles);
TopologyReport analyzeTopology(const Mesh& mesh);

/// Closed components (every edge shared by exactly two faces, in opposite directions) whose
/// faces wind clockwise seen from outside: their signed volume is negative, their normals
/// point inward (a mesh exported inside out). `jianzhi info` reports them.
std::size_t inwardClosedComponents(const std::vector<Vec3>& positions,
                                   const std::vector<std::array<int, 3>>& triangles);

}  // namespace jz::surface

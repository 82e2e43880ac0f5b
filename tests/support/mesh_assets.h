#pragma once
// The committed test meshes (tests/data) as one catalog: what each file holds (the counts of
// tests/data/SOURCES.md and of the defect meshes built for the tests) and the groups property
// tests run over. Each mesh is read once per test program and shared (loadAsset).
#include <cstddef>
#include <string>
#include <vector>

#include "io/mesh_io.h"
#include "surface/mesh.h"

namespace jz::test {

enum MeshGroup : unsigned {
  kClosed = 1u << 0,          // no boundary, no defect
  kOpen = 1u << 1,            // boundary loops, no defect
  kMultiComponent = 1u << 2,  // more than one face-connected component
  kDefective = 1u << 3,       // non-manifold, duplicate, degenerate or zero-area faces
};

struct MeshAsset {
  std::string file;  // under tests/data
  unsigned groups = 0;
  std::size_t vertices = 0, faces = 0, boundaryLoops = 0, components = 0;
  // Defects as io::readMesh reports them (0 for the clean meshes).
  std::size_t nonManifoldEdges = 0, nonManifoldVertices = 0, degenerateFaces = 0, duplicateFaces = 0,
              zeroAreaFaces = 0;
  [[nodiscard]] bool in(MeshGroup g) const { return (groups & g) != 0; }
};

/// Every mesh of tests/data.
const std::vector<MeshAsset>& meshAssets();

/// The catalog entry of one file (throws std::out_of_range if it is not in the catalog).
const MeshAsset& meshAsset(const std::string& file);

/// The files of the catalog in group g (any of the bits of g), in catalog order.
std::vector<std::string> meshAssetsIn(unsigned g);

/// The mesh of a catalog file, read once per process with io::readMesh; info (if given)
/// receives what the read reported.
const surface::Mesh& loadAsset(const std::string& file, io::MeshReadInfo* info = nullptr);

/// A gtest parameter name for a file: "cgal_elephant-with-holes.obj" -> "cgal_elephant_with_holes".
std::string assetTestName(const std::string& file);

}  // namespace jz::test

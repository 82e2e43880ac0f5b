#include "surface/topology.h"

#include <algorithm>
#include <numeric>
#include <unordered_map>
#include <unordered_set>

namespace jz::surface {
namespace {

std::uint64_t key(int a, int b) { return (std::uint64_t(std::uint32_t(a)) << 32) | std::uint32_t(b); }

struct UnionFind {
  std::vector<int> parent;
  explicit UnionFind(std::size_t n) : parent(n) { std::iota(parent.begin(), parent.end(), 0); }
  int find(int x) {
    while (parent[x] != x) x = parent[x] = parent[parent[x]];
    return x;
  }
  void unite(int a, int b) { parent[find(a)] = find(b); }
};

}  // namespace

TopologyReport analyzeTopology(const std::vector<std::array<int, 3>>& tris) {
  TopologyReport r;
  r.faces = tris.size();
  std::unordered_map<std::uint64_t, int> directed;     // directed edge -> count
  std::unordered_map<std::uint64_t, std::vector<int>> undirected;  // edge -> faces
  std::unordered_set<int> verts;
  for (std::size_t f = 0; f < tris.size(); ++f) {
    const auto& t = tris[f];
    if (t[0] == t[1] || t[1] == t[2] || t[0] == t[2]) ++r.degenerateFaces;
    for (int k = 0; k < 3; ++k) {
      const int a = t[k], b = t[(k + 1) % 3];
      verts.insert(a);
      ++directed[key(a, b)];
      undirected[key(std::min(a, b), std::max(a, b))].push_back(int(f));
    }
  }
  r.vertices = verts.size();
  r.edges = undirected.size();
  UnionFind uf(tris.size());
  // Each edge once: used by more than two faces, or twice in the same direction (flipped);
  // an edge that is both (three faces, two alike) is one non-manifold edge, not two.
  std::unordered_set<std::uint64_t> bad;
  for (const auto& [k, faces] : undirected) {
    if (faces.size() > 2) bad.insert(k);
    for (std::size_t i = 1; i < faces.size(); ++i) uf.unite(faces[0], faces[i]);
  }
  for (const auto& [k, count] : directed) {
    if (count < 2) continue;
    const int a = int(std::uint32_t(k >> 32)), b = int(std::uint32_t(k));
    bad.insert(key(std::min(a, b), std::max(a, b)));
  }
  r.nonManifoldEdges = bad.size();
  std::unordered_set<int> roots;
  for (std::size_t f = 0; f < tris.size(); ++f) roots.insert(uf.find(int(f)));
  r.components = roots.size();

  // Boundary half-edges: directed edges whose reverse is absent. At a manifold vertex each
  // boundary vertex starts exactly one of them; following them traces the loops.
  std::unordered_map<int, std::vector<int>> boundaryNext;
  for (const auto& [k, count] : directed) {
    const int a = int(k >> 32), b = int(k & 0xffffffffu);
    if (!directed.count(key(b, a))) boundaryNext[a].push_back(b);
  }
  // Vertex manifoldness: the faces around v, linked through shared edges at v, form one fan.
  std::unordered_map<int, std::vector<int>> vertexFaces;
  for (std::size_t f = 0; f < tris.size(); ++f)
    for (int k = 0; k < 3; ++k) vertexFaces[tris[f][k]].push_back(int(f));
  for (const auto& [v, faces] : vertexFaces) {
    // Union faces around v that share an edge incident to v.
    std::unordered_map<int, int> local;
    for (std::size_t i = 0; i < faces.size(); ++i) local[faces[i]] = int(i);
    UnionFind fan(faces.size());
    std::unordered_map<int, int> firstFaceOfNeighbor;
    for (std::size_t i = 0; i < faces.size(); ++i) {
      const auto& t = tris[faces[i]];
      for (int k = 0; k < 3; ++k) {
        const int w = t[k];
        if (w == v) continue;
        auto [it, inserted] = firstFaceOfNeighbor.emplace(w, int(i));
        if (!inserted) fan.unite(it->second, int(i));
      }
    }
    std::unordered_set<int> fans;
    for (std::size_t i = 0; i < faces.size(); ++i) fans.insert(fan.find(int(i)));
    const auto bn = boundaryNext.find(v);
    if (fans.size() > 1 || (bn != boundaryNext.end() && bn->second.size() > 1))
      ++r.nonManifoldVertices;
  }
  std::unordered_set<std::uint64_t> used;
  for (const auto& [a, nexts] : boundaryNext) {
    for (int b : nexts) {
      if (used.count(key(a, b))) continue;
      ++r.boundaryLoops;
      int from = a, to = b;
      while (used.insert(key(from, to)).second) {
        const auto it = boundaryNext.find(to);
        if (it == boundaryNext.end()) break;
        from = to;
        to = it->second.front();
      }
    }
  }
  return r;
}

TopologyReport analyzeTopology(const Mesh& mesh) { return analyzeTopology(mesh.triangles()); }

}  // namespace jz::surface

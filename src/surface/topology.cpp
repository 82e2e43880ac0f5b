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

std::size_t inwardClosedComponents(const std::vector<Vec3>& positions,
                                   const std::vector<std::array<int, 3>>& tris) {
  std::unordered_map<std::uint64_t, int> directed;  // directed edge -> face
  directed.reserve(3 * tris.size());
  UnionFind uf(tris.size());
  std::vector<char> open(tris.size(), 0);
  for (std::size_t f = 0; f < tris.size(); ++f)
    for (int k = 0; k < 3; ++k) {
      const auto [it, added] = directed.emplace(key(tris[f][k], tris[f][(k + 1) % 3]), int(f));
      if (!added) open[f] = open[std::size_t(it->second)] = 1;  // the same direction twice
    }
  for (std::size_t f = 0; f < tris.size(); ++f)
    for (int k = 0; k < 3; ++k) {
      const auto twin = directed.find(key(tris[f][(k + 1) % 3], tris[f][k]));
      if (twin == directed.end()) open[f] = 1;  // a border edge
      else uf.unite(int(f), twin->second);
    }
  // Per component (indexed by its root face): closed if no face is open; the signed volume
  // about its first vertex (translation-invariant for a closed surface; the offset keeps the
  // sum well conditioned). It runs at every load: arrays, not maps, per component.
  const std::size_t n = tris.size();
  std::vector<char> closed(n, 1);
  std::vector<double> volume(n, 0.0);  // 6 x volume
  std::vector<int> originVertex(n, -1);
  for (std::size_t f = 0; f < n; ++f) {
    const auto r = std::size_t(uf.find(int(f)));
    const auto& t = tris[f];
    if (originVertex[r] < 0) originVertex[r] = t[0];
    const Vec3 o = positions[std::size_t(originVertex[r])];
    if (open[f]) closed[r] = 0;
    const Vec3 a = positions[std::size_t(t[0])] - o, b = positions[std::size_t(t[1])] - o,
               c = positions[std::size_t(t[2])] - o;
    volume[r] += glm::dot(a, glm::cross(b, c));
  }
  std::size_t inward = 0;
  for (std::size_t r = 0; r < n; ++r) inward += originVertex[r] >= 0 && closed[r] && volume[r] < 0;
  return inward;
}

}  // namespace jz::surface

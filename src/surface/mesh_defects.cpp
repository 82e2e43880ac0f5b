#include "surface/mesh_defects.h"

#include <algorithm>
#include <map>
#include <numeric>
#include <sstream>
#include <unordered_map>

namespace jz::surface {
namespace {

std::uint64_t key(int a, int b) { return (std::uint64_t(std::uint32_t(a)) << 32) | std::uint32_t(b); }

int findRoot(std::vector<int>& parent, int x) {
  while (parent[x] != x) x = parent[x] = parent[parent[x]];
  return x;
}

}  // namespace

bool isZeroAreaTriangle(const Vec3& a, const Vec3& b, const Vec3& c) {
  const double longest = std::max({glm::length(b - a), glm::length(c - b), glm::length(a - c)});
  return glm::length(glm::cross(b - a, c - a)) <= 1e-12 * longest * longest;
}

MeshDefects findMeshDefects(const std::vector<Vec3>& positions,
                            const std::vector<std::array<int, 3>>& tris) {
  MeshDefects d;
  std::unordered_map<std::uint64_t, int> directed;          // directed edge -> uses
  std::unordered_map<std::uint64_t, int> undirected;        // edge -> faces
  std::map<std::array<int, 3>, int> seen;                   // sorted vertex triple -> first face
  std::vector<std::vector<int>> vertexFaces(positions.size());
  for (std::size_t f = 0; f < tris.size(); ++f) {
    const auto& t = tris[f];
    if (t[0] == t[1] || t[1] == t[2] || t[0] == t[2]) {
      d.degenerateFaces.push_back(int(f));
      continue;  // its "edges" would be reported again as defects of their own
    }
    std::array<int, 3> s = t;
    std::sort(s.begin(), s.end());
    if (!seen.emplace(s, int(f)).second) d.duplicateFaces.push_back(int(f));
    if (isZeroAreaTriangle(positions[t[0]], positions[t[1]], positions[t[2]])) d.zeroAreaFaces.push_back(int(f));
    for (int k = 0; k < 3; ++k) {
      const int u = t[k], v = t[(k + 1) % 3];
      ++directed[key(u, v)];
      ++undirected[key(std::min(u, v), std::max(u, v))];
      vertexFaces[std::size_t(u)].push_back(int(f));
    }
  }
  auto uses = [&](int a, int b) {
    const auto it = directed.find(key(a, b));
    return it == directed.end() ? 0 : it->second;
  };
  for (const auto& [k, n] : undirected) {
    const int a = int(k >> 32), b = int(k & 0xffffffffu);
    if (n > 2 || uses(a, b) > 1 || uses(b, a) > 1) d.nonManifoldEdges.push_back({a, b});
  }
  std::sort(d.nonManifoldEdges.begin(), d.nonManifoldEdges.end());
  // Endpoints of a non-manifold edge are reported with their edge, not again as pinches.
  std::vector<char> onBadEdge(positions.size(), 0);
  for (const auto& e : d.nonManifoldEdges) onBadEdge[std::size_t(e[0])] = onBadEdge[std::size_t(e[1])] = 1;
  // A pinch vertex: its faces, linked through the edges they share at it, form several fans
  // (or, at a boundary vertex, more than one boundary edge leaves it).
  for (std::size_t v = 0; v < vertexFaces.size(); ++v) {
    const auto& faces = vertexFaces[v];
    if (faces.size() < 2 || onBadEdge[v]) continue;
    std::vector<int> parent(faces.size());
    std::iota(parent.begin(), parent.end(), 0);
    std::unordered_map<int, int> firstFaceOfNeighbor;
    int boundaryOut = 0;
    for (std::size_t i = 0; i < faces.size(); ++i) {
      const auto& t = tris[std::size_t(faces[i])];
      for (int k = 0; k < 3; ++k) {
        const int w = t[k];
        if (w == int(v)) {
          const int next = t[(k + 1) % 3];
          if (!uses(next, int(v))) ++boundaryOut;
          continue;
        }
        auto [it, inserted] = firstFaceOfNeighbor.emplace(w, int(i));
        if (!inserted) parent[std::size_t(findRoot(parent, it->second))] = findRoot(parent, int(i));
      }
    }
    int fans = 0;
    for (std::size_t i = 0; i < faces.size(); ++i) fans += findRoot(parent, int(i)) == int(i);
    if (fans > 1 || boundaryOut > 1) d.nonManifoldVertices.push_back(int(v));
  }
  return d;
}

std::vector<int> MeshDefects::defectVertices(const std::vector<std::array<int, 3>>& tris) const {
  std::vector<int> out;
  for (const auto& e : nonManifoldEdges) out.insert(out.end(), e.begin(), e.end());
  out.insert(out.end(), nonManifoldVertices.begin(), nonManifoldVertices.end());
  for (const auto* list : {&degenerateFaces, &duplicateFaces, &zeroAreaFaces})
    for (int f : *list) out.insert(out.end(), tris[std::size_t(f)].begin(), tris[std::size_t(f)].end());
  std::sort(out.begin(), out.end());
  out.erase(std::unique(out.begin(), out.end()), out.end());
  return out;
}

std::string MeshDefects::summary() const {
  std::ostringstream os;
  const char* sep = "";
  auto item = [&](std::size_t n, const char* one, const char* many) {
    if (!n) return;
    os << sep << n << ' ' << (n == 1 ? one : many);
    sep = ", ";
  };
  item(nonManifoldEdges.size(), "non-manifold edge", "non-manifold edges");
  item(nonManifoldVertices.size(), "non-manifold (pinch) vertex", "non-manifold (pinch) vertices");
  item(degenerateFaces.size(), "degenerate face (repeated vertex)", "degenerate faces (repeated vertex)");
  item(duplicateFaces.size(), "duplicate face", "duplicate faces");
  item(zeroAreaFaces.size(), "zero-area face", "zero-area faces");
  const std::string s = os.str();
  return s.empty() ? "none" : s;
}

std::string MeshDefects::listing(std::size_t limit) const {
  std::ostringstream os;
  auto more = [&](std::size_t n) {
    if (n > limit) os << "  ... and " << n - limit << " more\n";
  };
  for (std::size_t i = 0; i < nonManifoldEdges.size() && i < limit; ++i)
    os << "  non-manifold edge: vertices " << nonManifoldEdges[i][0] + 1 << " " << nonManifoldEdges[i][1] + 1 << "\n";
  more(nonManifoldEdges.size());
  for (std::size_t i = 0; i < nonManifoldVertices.size() && i < limit; ++i)
    os << "  pinch vertex: " << nonManifoldVertices[i] + 1 << "\n";
  more(nonManifoldVertices.size());
  auto faces = [&](const std::vector<int>& list, const char* what) {
    for (std::size_t i = 0; i < list.size() && i < limit; ++i) os << "  " << what << ": face " << list[i] + 1 << "\n";
    more(list.size());
  };
  faces(degenerateFaces, "degenerate face");
  faces(duplicateFaces, "duplicate face");
  faces(zeroAreaFaces, "zero-area face");
  return os.str();
}

}  // namespace jz::surface

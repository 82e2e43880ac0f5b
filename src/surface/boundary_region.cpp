#include "surface/boundary_region.h"

#include <algorithm>
#include <map>
#include <set>
#include <sstream>
#include <unordered_set>

#include "core/error.h"

namespace jz::surface {
namespace {

using EdgeKey = std::pair<VertexId, VertexId>;
EdgeKey key(VertexId a, VertexId b) { return {std::min(a, b), std::max(a, b)}; }

// Faces of the curve with consecutive repeats and back-and-forth excursions (x y x -> x)
// removed, cyclically. sampleOf receives, per face kept, a sample index that lies in it.
std::vector<FaceId> reducedChain(const SurfaceCurve& c, std::vector<std::size_t>& sampleOf) {
  std::vector<FaceId> s;
  for (std::size_t i = 0; i < c.samples.size(); ++i) {
    const FaceId f = c.samples[i].face;
    if (!s.empty() && s.back() == f) continue;
    if (s.size() >= 2 && s[s.size() - 2] == f) {
      s.pop_back();
      sampleOf.pop_back();
      continue;
    }
    s.push_back(f);
    sampleOf.push_back(i);
  }
  bool changed = true;
  while (changed && s.size() >= 3) {
    changed = false;
    const std::size_t n = s.size();
    if (s.back() == s.front()) {
      s.pop_back(), sampleOf.pop_back(), changed = true;
    } else if (s[n - 2] == s.front()) {
      s.pop_back(), sampleOf.pop_back(), changed = true;
    } else if (s.back() == s[1]) {
      s.erase(s.begin()), sampleOf.erase(sampleOf.begin());
      s.pop_back(), sampleOf.pop_back(), changed = true;
    }
  }
  return s;
}

// Edges crossed going from face a to face b around their shared vertex v, the shorter way.
std::vector<EdgeKey> fanEdges(const Mesh& mesh, FaceId a, FaceId b, VertexId v, std::vector<FaceId>* visited) {
  std::vector<EdgeKey> best;
  bool found = false;
  for (int dir = 0; dir < 2; ++dir) {
    std::vector<EdgeKey> edges;
    FaceId cur = a, prev = kInvalid;
    for (int step = 0; step < 64 && cur != kInvalid; ++step) {
      if (cur == b) {
        if (!found || edges.size() < best.size()) best = edges;
        found = true;
        break;
      }
      if (visited) visited->push_back(cur);  // the marked edges depend on the whole fan
      const auto vi = mesh.faceVertices(cur);
      const auto nb = mesh.faceNeighbors(cur);
      // The two edges of cur at v: k with vi[k] == v (edge k) and the one before it.
      int kv = 0;
      while (vi[kv] != v) ++kv;
      const int e0 = kv, e1 = (kv + 2) % 3;  // edges (v, next) and (prev, v)
      int e = (dir == 0) ? e0 : e1;
      if (prev != kInvalid) e = (nb[e0] == prev) ? e1 : e0;
      edges.push_back(key(vi[e], vi[(e + 1) % 3]));
      prev = cur;
      cur = nb[e];
      if (cur == a) break;
    }
  }
  return best;
}

std::string where(const SurfaceCurve& c, std::size_t i) {
  std::ostringstream os;
  const Vec3& p = c.samples[i].position;
  os << "sample " << i << " at (" << p.x << ", " << p.y << ", " << p.z << ")";
  return os.str();
}

struct Marked {
  std::map<EdgeKey, std::size_t> edges;  // crossed edge -> sample index that crosses it
  std::vector<FaceId> ring;              // the faces the curve runs through (reduced chain)
  std::vector<std::size_t> ringSample;   // a sample in each
};

Marked markEdges(const Mesh& mesh, const SurfaceCurve& boundary, std::vector<FaceId>* visited = nullptr) {
  if (!boundary.closed || boundary.samples.size() < 3)
    throw Error(ErrorCode::InvalidArgument, "the boundary does not close: it needs a closed curve of at least 3 points");
  Marked out;
  std::vector<std::size_t>& sampleOf = out.ringSample;
  out.ring = reducedChain(boundary, sampleOf);
  const std::vector<FaceId>& chain = out.ring;
  std::map<EdgeKey, std::size_t>& crossed = out.edges;
  if (chain.size() < 2) return out;  // the curve stays in one face: encloses nothing
  for (std::size_t i = 0; i < chain.size(); ++i) {
    const FaceId a = chain[i], b = chain[(i + 1) % chain.size()];
    std::vector<EdgeKey> edges;
    if (const auto e = sharedEdge(mesh, a, b); e[0] != kInvalid) {
      edges.push_back(key(e[0], e[1]));
    } else {
      VertexId v = kInvalid;
      for (VertexId x : mesh.faceVertices(a))
        for (VertexId y : mesh.faceVertices(b))
          if (x == y) v = x;
      if (v != kInvalid) edges = fanEdges(mesh, a, b, v, visited);
      if (edges.empty())
        throw Error(ErrorCode::InvalidArgument,
                    "the boundary does not close: it jumps between faces " + std::to_string(a) +
                        " and " + std::to_string(b) + " near " + where(boundary, sampleOf[i]));
    }
    for (const EdgeKey& k : edges) {
      const auto [it, fresh] = crossed.emplace(k, sampleOf[i]);
      if (fresh) continue;
      // An edge crossed twice: a back-and-forth where the stroke runs along an edge or through
      // a vertex (the two crossings close together along the curve) cancels, as crossings
      // add modulo 2; two distant parts of the curve crossing one edge mean it crosses itself.
      const double gap = std::abs(boundary.arcLength[sampleOf[i]] - boundary.arcLength[it->second]);
      const double along = std::min(gap, boundary.length() - gap);
      const auto pa = mesh.facePositions(a), pb = mesh.facePositions(b);
      double edge = 0;
      for (int q = 0; q < 3; ++q)
        edge = std::max({edge, glm::length(pa[q] - pa[(q + 1) % 3]), glm::length(pb[q] - pb[(q + 1) % 3])});
      if (along <= 2 * edge) {
        crossed.erase(it);
        continue;
      }
      throw Error(ErrorCode::InvalidArgument,
                  "the boundary crosses itself: " + where(boundary, sampleOf[i]) +
                      " runs across the same mesh edge as " + where(boundary, it->second));
    }
  }
  return out;
}

// The paper's flood fill: ring by ring (Q replaced by T_q), never across a marked edge.
// Stops early once limit faces are in (limit 0 = no limit).
Region flood(const Mesh& mesh, FaceId seed, const std::map<EdgeKey, std::size_t>& marked,
             std::size_t limit, bool* touchesMeshBorder) {
  Region r;
  std::unordered_set<FaceId> markedFaces{seed};
  std::vector<FaceId> q{seed};
  r.faces.push_back(seed);
  while (!q.empty()) {
    std::vector<FaceId> tq;
    for (FaceId p : q) {
      const auto vi = mesh.faceVertices(p);
      const auto nb = mesh.faceNeighbors(p);
      for (int k = 0; k < 3; ++k) {
        if (nb[k] == kInvalid) {
          if (touchesMeshBorder) *touchesMeshBorder = true;
          continue;
        }
        if (marked.count(key(vi[k], vi[(k + 1) % 3])) || !markedFaces.insert(nb[k]).second) continue;
        tq.push_back(nb[k]);
        r.faces.push_back(nb[k]);
        if (limit && r.faces.size() >= limit) return r;
      }
    }
    q = std::move(tq);
  }
  return r;
}

}  // namespace

std::vector<std::array<VertexId, 2>> boundaryEdges(const Mesh& mesh, const SurfaceCurve& boundary) {
  std::vector<std::array<VertexId, 2>> out;
  for (const auto& [k, s] : markEdges(mesh, boundary).edges) out.push_back({k.first, k.second});
  return out;
}

BoundaryRegion fillInsideBoundary(const Mesh& mesh, const SurfaceCurve& boundary, FaceId seed,
                                  std::vector<FaceId>* visited) {
  JZ_ASSERT(seed >= 0 && std::size_t(seed) < mesh.faceCount(), "seed face out of range");
  const Marked mk = markEdges(mesh, boundary, visited);
  const auto& marked = mk.edges;
  BoundaryRegion out;
  out.boundaryEdges = marked.size();
  out.region = flood(mesh, seed, marked, 0, nullptr);
  if (visited) {
    for (FaceId f : out.region.faces) {
      visited->push_back(f);
      for (FaceId g : mesh.faceNeighbors(f))
        if (g != kInvalid) visited->push_back(g);
    }
  }
  // The faces the curve runs through form a ring; each joins the side of its unmarked edge.
  // The neighbours across those edges are on the curve's left or right (by the curve's
  // tangent in the face): the fill must hold one side's, never both.
  const std::unordered_set<FaceId> in(out.region.faces.begin(), out.region.faces.end());
  const std::unordered_set<FaceId> ring(mk.ring.begin(), mk.ring.end());
  const std::size_t n = boundary.samples.size();
  std::size_t inSide[2] = {0, 0};
  std::vector<std::pair<FaceId, std::size_t>> sideFaces[2];  // face, sample index
  for (std::size_t i = 0; i < mk.ring.size(); ++i) {
    const FaceId a = mk.ring[i];
    const std::size_t s = mk.ringSample[i];
    const Vec3 t = boundary.samples[(s + 1) % n].position - boundary.samples[(s + n - 1) % n].position;
    const Vec3 left = glm::cross(mesh.faceNormal(a), t);
    const auto vi = mesh.faceVertices(a);
    const auto nb = mesh.faceNeighbors(a);
    for (int k = 0; k < 3; ++k) {
      const FaceId g = nb[k];
      if (g == kInvalid || ring.count(g) || marked.count(key(vi[k], vi[(k + 1) % 3]))) continue;
      const auto q = mesh.facePositions(g);
      const int side = glm::dot((q[0] + q[1] + q[2]) / 3.0 - boundary.samples[s].position, left) > 0 ? 0 : 1;
      sideFaces[side].push_back({g, s});
      if (visited) visited->push_back(g);  // which side it is on decides the checks below
      inSide[side] += in.count(g);
    }
  }
  if (inSide[0] + inSide[1] == 0)
    throw Error(ErrorCode::InvalidArgument,
                "the seed lies outside every boundary: the fill from it never meets the boundary");
  const int mine = inSide[0] >= inSide[1] ? 0 : 1, other = 1 - mine;
  if (inSide[other] > std::max<std::size_t>(2, inSide[mine] / 5)) {
    std::size_t s = 0;
    for (const auto& [g, si] : sideFaces[other])
      if (in.count(g)) s = si;
    throw Error(ErrorCode::InvalidArgument,
                "the boundary does not close around the seed: the fill from the seed reaches both sides of it "
                "(near " + where(boundary, s) + ")");
  }
  // The seed's side must be the smaller one (on a closed mesh a closed curve has two sides).
  FaceId across = kInvalid;
  for (const auto& [g, si] : sideFaces[other])
    if (!in.count(g)) {
      across = g;
      break;
    }
  if (across == kInvalid) return out;  // nothing on the other side (the curve runs along a mesh border)
  const Region otherRegion = flood(mesh, across, marked, out.region.faces.size() + 1, nullptr);
  out.otherSide = otherRegion.faces.size();
  if (visited) visited->insert(visited->end(), otherRegion.faces.begin(), otherRegion.faces.end());
  if (otherRegion.faces.size() < out.region.faces.size())
    throw Error(ErrorCode::InvalidArgument,
                "the seed lies outside the boundary: its side (" + std::to_string(out.region.faces.size()) +
                    " faces) is larger than the side the boundary encloses (" +
                    std::to_string(otherRegion.faces.size()) + " faces); put the seed inside the curve");
  return out;
}

}  // namespace jz::surface

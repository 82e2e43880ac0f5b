#include "surface/region.h"

#include <algorithm>
#include <bit>
#include <cstdint>
#include <unordered_map>

#include "core/error.h"
#include "surface/topology.h"
#include "surface/triangle_geometry.h"

namespace jz::surface {
namespace {

// Sets and maps of non-negative ids (faces, vertices) by open addressing: what the region
// code asks per face is "seen?" and "whose?", so these are its inner loop (no node per entry,
// one allocation). Memory and time follow the entries, not the mesh.
template <typename Value>
class IdMap {
 public:
  explicit IdMap(std::size_t expected = 16) { rehash(std::bit_ceil(std::max<std::size_t>(16, 2 * expected))); }
  // The value of id, inserting value if absent; second = whether it was inserted.
  std::pair<Value*, bool> tryEmplace(int id, const Value& value) {
    if (2 * (size_ + 1) > keys_.size()) rehash(2 * keys_.size());
    std::size_t i = slot(id);
    while (keys_[i] >= 0) {
      if (keys_[i] == id) return {&values_[i], false};
      i = (i + 1) & mask_;
    }
    keys_[i] = id;
    values_[i] = value;
    ++size_;
    return {&values_[i], true};
  }
  [[nodiscard]] const Value* find(int id) const {
    for (std::size_t i = slot(id); keys_[i] >= 0; i = (i + 1) & mask_)
      if (keys_[i] == id) return &values_[i];
    return nullptr;
  }
  [[nodiscard]] bool contains(int id) const { return find(id) != nullptr; }
  [[nodiscard]] std::size_t size() const { return size_; }

 private:
  [[nodiscard]] std::size_t slot(int id) const {
    return std::size_t((std::uint64_t(std::uint32_t(id)) * 0x9E3779B97F4A7C15ull) >> 32) & mask_;
  }
  void rehash(std::size_t capacity) {
    std::vector<int> keys(capacity, -1);
    std::vector<Value> values(capacity);
    keys.swap(keys_);
    values.swap(values_);
    mask_ = capacity - 1;
    size_ = 0;
    for (std::size_t i = 0; i < keys.size(); ++i)
      if (keys[i] >= 0) tryEmplace(keys[i], values[i]);
  }
  std::vector<int> keys_;  // -1 = empty
  std::vector<Value> values_;
  std::size_t mask_ = 0, size_ = 0;
};

struct Empty {};
class IdSet {
 public:
  explicit IdSet(std::size_t expected = 16) : map_(expected) {}
  bool insert(int id) { return map_.tryEmplace(id, {}).second; }
  [[nodiscard]] bool contains(int id) const { return map_.contains(id); }
  [[nodiscard]] std::size_t size() const { return map_.size(); }

 private:
  IdMap<Empty> map_;
};

}  // namespace

Region growCircularRegion(const Mesh& mesh, FaceId seed, const Vec3& centre, double radius,
                          const FaceDistanceFn& distance, std::vector<FaceId>* visited) {
  JZ_ASSERT(seed >= 0 && std::size_t(seed) < mesh.faceCount() && !mesh.isDeleted(seed),
            "seed face out of range");
  auto dist = [&](FaceId f) {
    if (distance) return distance(f);
    const auto p = mesh.facePositions(f);
    return pointTriangleDistance(centre, p[0], p[1], p[2]);
  };
  // The paper's pseudo code (§4.2) grows ring by ring through a queue; a FIFO does the same.
  // Which faces end up in the region does not depend on the visiting order: it is the set of
  // faces below the radius connected to the seed through such faces.
  Region region;
  IdSet seen;
  seen.insert(seed);
  std::vector<FaceId>& queue = region.faces;  // the region is the queue, in visiting order
  queue.push_back(seed);
  if (visited) visited->push_back(seed);
  for (std::size_t head = 0; head < queue.size(); ++head) {
    const FaceId f = queue[head];
    for (FaceId g : mesh.faceNeighbors(f)) {
      if (g == kInvalid || !seen.insert(g)) continue;
      if (visited) visited->push_back(g);
      if (dist(g) < radius) queue.push_back(g);
    }
  }
  return region;
}

void fillRegionHoles(const Mesh& mesh, Region& region, std::size_t maxHoleFaces,
                     std::vector<FaceId>* visited) {
  IdSet in(region.faces.size());
  for (FaceId f : region.faces) in.insert(f);
  // Complement faces already assigned to a component -> that component's index. A flood that
  // meets a face of an earlier component is the same component: merging keeps the verdict
  // independent of where the floods start (a flood cut short at maxHoleFaces would otherwise
  // leave a remainder that a later flood could take for a small hole).
  IdMap<std::size_t> compOf;
  struct Component {
    std::vector<FaceId> faces;
    bool outside = false;  // too big, or reaches a mesh boundary: not a hole
    std::size_t mergedInto = std::size_t(-1);
  };
  std::vector<Component> comps;
  auto root = [&](std::size_t c) {
    while (comps[c].mergedInto != std::size_t(-1)) c = comps[c].mergedInto;
    return c;
  };
  std::vector<FaceId> frontier;
  bool touchesMeshBoundary = false;
  for (FaceId f : region.faces)
    for (FaceId g : mesh.faceNeighbors(f)) {
      touchesMeshBoundary |= (g == kInvalid);
      if (g != kInvalid && !in.contains(g)) frontier.push_back(g);
    }
  for (FaceId start : frontier) {
    if (compOf.contains(start)) continue;
    const std::size_t id = comps.size();
    comps.emplace_back();
    comps[id].faces.push_back(start);
    compOf.tryEmplace(start, id);
    if (visited) visited->push_back(start);
    for (std::size_t i = 0; i < comps[id].faces.size() && !comps[id].outside; ++i) {
      for (FaceId g : mesh.faceNeighbors(comps[id].faces[i])) {
        if (g == kInvalid) {
          comps[id].outside = true;  // touches a mesh boundary: the outside, or a real hole of the mesh
          break;
        }
        if (in.contains(g)) continue;
        if (const std::size_t* c = compOf.find(g)) {
          const std::size_t other = root(*c);
          if (other != id && comps[other].outside) comps[id].outside = true;
          continue;
        }
        if (comps[id].faces.size() >= maxHoleFaces) {
          comps[id].outside = true;
          break;
        }
        compOf.tryEmplace(g, id);
        comps[id].faces.push_back(g);
        if (visited) visited->push_back(g);
      }
    }
    // An outside flood marks every component it touched as outside too: they are one piece.
    if (comps[id].outside)
      for (FaceId f : comps[id].faces)
        for (FaceId g : mesh.faceNeighbors(f))
          if (g != kInvalid)
            if (const std::size_t* c = compOf.find(g)) {
              const std::size_t other = root(*c);
              if (other != id) {
                comps[other].outside = true;
                comps[other].mergedInto = id;
              }
            }
  }
  // If the region does not reach a mesh boundary, its outside is a complement component too,
  // and it may be small (a big region on a closed mesh): the largest one is then the outside,
  // never a hole (filling it would close the region). Ties go to the canonically first face.
  std::vector<std::size_t> live;
  for (std::size_t c = 0; c < comps.size(); ++c)
    if (comps[c].mergedInto == std::size_t(-1)) live.push_back(c);
  if (!touchesMeshBoundary && !live.empty() &&
      std::none_of(live.begin(), live.end(), [&](std::size_t c) { return comps[c].outside; })) {
    // Compared by their canonically first face (sortCanonically's order).
    auto firstFace = [&](std::size_t c) {
      std::vector<FaceId> f = comps[c].faces;
      sortCanonically(mesh, f);
      return f.front();
    };
    auto before = [&](std::size_t a, std::size_t b) {
      std::vector<FaceId> two{firstFace(a), firstFace(b)};
      sortCanonically(mesh, two);
      return two.front() == firstFace(a);
    };
    std::size_t largest = live.front();
    for (std::size_t c : live) {
      const std::size_t na = comps[c].faces.size(), nb = comps[largest].faces.size();
      if (na > nb || (na == nb && c != largest && before(c, largest))) largest = c;
    }
    comps[largest].outside = true;
  }
  for (std::size_t c : live)
    if (!comps[c].outside) region.faces.insert(region.faces.end(), comps[c].faces.begin(), comps[c].faces.end());
}

void sortCanonically(const Mesh& mesh, std::vector<FaceId>& faces) {
  struct Keyed {
    std::array<Vec3, 3> p;
    FaceId f;
  };
  std::vector<Keyed> keyed;
  keyed.reserve(faces.size());
  for (FaceId f : faces) keyed.push_back({mesh.facePositions(f), f});
  auto lessV = [](const Vec3& a, const Vec3& b) {
    if (a.x != b.x) return a.x < b.x;
    if (a.y != b.y) return a.y < b.y;
    return a.z < b.z;
  };
  auto less = [&](const Keyed& a, const Keyed& b) {
    for (int k = 0; k < 3; ++k) {
      if (lessV(a.p[k], b.p[k])) return true;
      if (lessV(b.p[k], a.p[k])) return false;
    }
    return a.f < b.f;  // identical geometry (duplicate faces): ids decide
  };
  // Sorted as small records (first corner, index) that move cheaply; the whole key breaks
  // ties of the first corner. The same order as sorting the keys themselves.
  struct Lead {
    Vec3 p0;
    int i;
  };
  std::vector<Lead> lead(keyed.size());
  for (std::size_t i = 0; i < keyed.size(); ++i) lead[i] = {keyed[i].p[0], int(i)};
  std::sort(lead.begin(), lead.end(), [&](const Lead& a, const Lead& b) {
    if (lessV(a.p0, b.p0)) return true;
    if (lessV(b.p0, a.p0)) return false;
    return less(keyed[std::size_t(a.i)], keyed[std::size_t(b.i)]);
  });
  for (std::size_t i = 0; i < faces.size(); ++i) faces[i] = keyed[std::size_t(lead[i].i)].f;
}

RegionTopology regionTopology(const Mesh& mesh, const Region& region) {
  // Through the mesh's adjacency (a 2-manifold in OpenMesh), in time proportional to the
  // region: a region edge is a border edge when the face across it is not in the region.
  // (surface::analyzeTopology measures any face list independently; the tests use that.)
  // Every count below is a sum over the faces, so their order does not matter.
  const std::vector<FaceId>& faces = region.faces;
  IdMap<int> index(faces.size());  // face -> its position in faces
  for (std::size_t i = 0; i < faces.size(); ++i) index.tryEmplace(faces[i], int(i));
  auto in = [&](FaceId f) { return f != kInvalid && index.contains(f); };
  RegionTopology r;
  IdSet verts(faces.size());
  std::size_t borderEdges = 0;
  // Border edges a -> b (region on the left), with the face and corner they belong to.
  struct BorderEdge {
    VertexId a, b;
    FaceId face;
    int k;  // the edge is face's v[k] -> v[k + 1]
  };
  std::vector<BorderEdge> border;
  IdMap<int> outgoing;  // border vertex -> border edges leaving it
  std::vector<VertexId> borderStarts;
  std::vector<std::array<FaceId, 3>> neighbours;  // per face, kept for the components below
  neighbours.reserve(faces.size());
  for (FaceId f : faces) {
    const auto v = mesh.faceVertices(f);
    const auto n = neighbours.emplace_back(mesh.faceNeighbors(f));
    for (int k = 0; k < 3; ++k) {
      verts.insert(v[k]);
      if (!in(n[k])) {
        ++borderEdges;
        border.push_back({v[k], v[(k + 1) % 3], f, k});
        auto [count, fresh] = outgoing.tryEmplace(v[k], 0);
        if (fresh) borderStarts.push_back(v[k]);
        ++*count;
      }
    }
  }
  const std::size_t nv = verts.size();
  const std::size_t ne = (3 * faces.size() + borderEdges) / 2;
  r.eulerCharacteristic = long(nv) - long(ne) + long(faces.size());
  // A vertex the region passes through more than once (two fans) starts two border edges.
  for (VertexId v : borderStarts) r.nonManifoldVertices += *outgoing.find(v) > 1;
  // Loops: each border edge a -> b is followed by the border edge that leaves b in the same
  // fan of region faces (rotating about b from the edge's face through region faces), so a
  // vertex the region passes through twice splits its loops the same way whatever the face
  // and vertex ids are (they differ between an edited mesh and a fresh one, and the engine's
  // messages must be those of a from-scratch run).
  auto key = [](VertexId a, VertexId b) { return (std::uint64_t(std::uint32_t(a)) << 32) | std::uint32_t(b); };
  std::unordered_map<std::uint64_t, std::size_t> edgeIndex;
  edgeIndex.reserve(border.size());
  for (std::size_t i = 0; i < border.size(); ++i) edgeIndex.emplace(key(border[i].a, border[i].b), i);
  std::vector<std::size_t> next(border.size(), border.size());
  for (std::size_t i = 0; i < border.size(); ++i) {
    const VertexId b = border[i].b;
    FaceId g = border[i].face;
    int j = (border[i].k + 1) % 3;  // g's edge j leaves b
    for (std::size_t step = 0; step <= faces.size(); ++step) {
      const auto gn = mesh.faceNeighbors(g);
      if (!in(gn[j])) {
        const auto it = edgeIndex.find(key(b, mesh.faceVertices(g)[std::size_t(j + 1) % 3]));
        if (it != edgeIndex.end()) next[i] = it->second;
        break;
      }
      g = gn[j];
      const auto hv = mesh.faceVertices(g);
      j = hv[0] == b ? 0 : hv[1] == b ? 1 : 2;
    }
  }
  std::vector<char> onLoop(border.size(), 0);
  for (std::size_t i = 0; i < border.size(); ++i) {
    if (onLoop[i]) continue;
    ++r.boundaryLoops;
    for (std::size_t e = i; e < border.size() && !onLoop[e]; e = next[e]) onLoop[e] = 1;
  }
  // Components through region edges.
  std::vector<char> seen(faces.size(), 0);
  std::vector<int> stack;  // positions in faces
  for (std::size_t i = 0; i < faces.size(); ++i) {
    if (seen[i]) continue;
    ++r.components;
    seen[i] = 1;
    stack.assign(1, int(i));
    while (!stack.empty()) {
      const int f = stack.back();
      stack.pop_back();
      for (FaceId g : neighbours[std::size_t(f)]) {
        if (g == kInvalid) continue;
        const int* j = index.find(g);
        if (!j) continue;
        if (!seen[std::size_t(*j)]) seen[std::size_t(*j)] = 1, stack.push_back(*j);
      }
    }
  }
  return r;
}

}  // namespace jz::surface

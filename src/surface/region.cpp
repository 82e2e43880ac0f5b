#include "surface/region.h"

#include <algorithm>
#include <bit>
#include <cstdint>
#include <cmath>

#include "core/error.h"
#include "surface/face_reader.h"
#include "surface/id_marks.h"
#include "surface/triangle_geometry.h"

namespace jz::surface {

namespace {

// growCircularRegion, stopped (false) once the region's area sum passes maxArea if bounded.
template <bool kBounded>
bool growCircular(const Mesh& mesh, FaceId seed, const Vec3& centre, double radius, double maxArea,
                  const FaceDistanceFn& distance, std::vector<FaceId>* visited, Region& region) {
  JZ_ASSERT(seed >= 0 && std::size_t(seed) < mesh.faceCount() && !mesh.isDeleted(seed),
            "seed face out of range");
  const FaceReader read(mesh);
  double area = 0;  // of the faces in the queue, summed in queue order
  enum class Take { No, Yes, PastArea };
  auto take = [&](FaceId f) {  // below the radius? then its area is added (if bounded)
    std::array<Vec3, 3> p;
    if (distance) {
      if (!(distance(f) < radius)) return Take::No;
      if constexpr (kBounded) p = read.positions(f);
    } else {
      p = read.positions(f);
      if (!(pointTriangleDistance(centre, p[0], p[1], p[2]) < radius)) return Take::No;
    }
    if constexpr (kBounded) {
      area += triangleArea(p[0], p[1], p[2]);
      if (area > maxArea) return Take::PastArea;
    }
    return Take::Yes;
  };
  // The paper's pseudo code (§4.2) grows ring by ring through a queue; a FIFO does the same.
  // Which faces end up in the region does not depend on the visiting order: it is the set of
  // faces below the radius connected to the seed through such faces.
  const MarksLease seen;
  seen->reset(mesh.faceCount());
  seen->insert(seed);
  std::vector<FaceId>& queue = region.faces;  // the region is the queue, in visiting order
  queue.push_back(seed);
  if (visited) visited->push_back(seed);
  if constexpr (kBounded) {  // the seed is in whatever its distance
    const auto p = read.positions(seed);
    area += triangleArea(p[0], p[1], p[2]);
    if (area > maxArea) return false;
  }
  for (std::size_t head = 0; head < queue.size(); ++head) {
    const FaceId f = queue[head];
    for (FaceId g : read.neighbors(f)) {
      if (g == kInvalid || !seen->insert(g)) continue;
      if (visited) visited->push_back(g);
      const Take t = take(g);
      if (t == Take::No) continue;
      queue.push_back(g);
      if (t == Take::PastArea) return false;
    }
  }
  return true;
}

}  // namespace

Region growCircularRegion(const Mesh& mesh, FaceId seed, const Vec3& centre, double radius,
                          const FaceDistanceFn& distance, std::vector<FaceId>* visited) {
  Region region;
  growCircular<false>(mesh, seed, centre, radius, 0, distance, visited, region);
  return region;
}

std::optional<Region> growCircularRegionUpTo(const Mesh& mesh, FaceId seed, const Vec3& centre, double radius,
                                             double maxArea, const FaceDistanceFn& distance,
                                             std::vector<FaceId>* visited) {
  Region region;
  if (!growCircular<true>(mesh, seed, centre, radius, maxArea, distance, visited, region)) return std::nullopt;
  return region;
}

double regionArea(const Mesh& mesh, const std::vector<FaceId>& faces) {
  const FaceReader read(mesh);
  double a = 0;
  for (FaceId f : faces) {
    const auto p = read.positions(f);
    a += triangleArea(p[0], p[1], p[2]);
  }
  return a;
}

Box3 facesBox(const Mesh& mesh, const std::vector<FaceId>& faces) {
  const FaceReader read(mesh);
  const MarksLease seen;
  seen->reset(mesh.faceCount());
  Box3 box;
  for (FaceId f : faces)
    if (seen->insert(f))
      for (const Vec3& q : read.positions(f)) box.extend(q);
  return box;
}

double areaWithin(const Mesh& mesh, const std::vector<FaceId>& faces, const Vec3& centre, double r) {
  const FaceReader read(mesh);
  double a = 0;
  for (FaceId f : faces) {
    const auto p = read.positions(f);
    if (pointTriangleDistance(centre, p[0], p[1], p[2]) <= r) a += triangleArea(p[0], p[1], p[2]);
  }
  return a;
}

void fillRegionHoles(const Mesh& mesh, Region& region, std::size_t maxHoleFaces,
                     std::vector<FaceId>* visited) {
  const FaceReader read(mesh);
  const MarksLease in;
  in->reset(mesh.faceCount());
  for (FaceId f : region.faces) in->insert(f);
  // Complement faces already assigned to a component -> that component's index. A flood that
  // meets a face of an earlier component is the same component: merging keeps the verdict
  // independent of where the floods start (a flood cut short at maxHoleFaces would otherwise
  // leave a remainder that a later flood could take for a small hole).
  const MarksLease compOf;
  compOf->reset(mesh.faceCount(), true);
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
    for (FaceId g : read.neighbors(f)) {
      touchesMeshBoundary |= (g == kInvalid);
      if (g != kInvalid && !in->contains(g)) frontier.push_back(g);
    }
  for (FaceId start : frontier) {
    if (compOf->contains(start)) continue;
    const std::size_t id = comps.size();
    comps.emplace_back();
    comps[id].faces.push_back(start);
    compOf->tryEmplace(start, int(id));
    if (visited) visited->push_back(start);
    for (std::size_t i = 0; i < comps[id].faces.size() && !comps[id].outside; ++i) {
      for (FaceId g : read.neighbors(comps[id].faces[i])) {
        if (g == kInvalid) {
          comps[id].outside = true;  // touches a mesh boundary: the outside, or a real hole of the mesh
          break;
        }
        if (in->contains(g)) continue;
        if (const int* c = compOf->find(g)) {
          const std::size_t other = root(std::size_t(*c));
          if (other != id && comps[other].outside) comps[id].outside = true;
          continue;
        }
        if (comps[id].faces.size() >= maxHoleFaces) {
          comps[id].outside = true;
          break;
        }
        compOf->tryEmplace(g, int(id));
        comps[id].faces.push_back(g);
        if (visited) visited->push_back(g);
      }
    }
    // An outside flood marks every component it touched as outside too: they are one piece.
    if (comps[id].outside)
      for (FaceId f : comps[id].faces)
        for (FaceId g : read.neighbors(f))
          if (g != kInvalid)
            if (const int* c = compOf->find(g)) {
              const std::size_t other = root(std::size_t(*c));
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
  const FaceReader read(mesh);
  struct Keyed {
    std::array<Vec3, 3> p;
    FaceId f;
  };
  std::vector<Keyed> keyed;
  keyed.reserve(faces.size());
  for (FaceId f : faces) keyed.push_back({read.positions(f), f});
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
  // Sorted as small records (the first corner's x as an integer that orders the same way,
  // index) that move and compare cheaply; the whole key breaks ties of that x. The same order
  // as sorting the keys themselves: a strict total order has one sorted sequence.
  struct Lead {
    std::uint64_t x;
    int i;
  };
  auto orderedBits = [](double x) {
    if (x == 0) x = 0;  // -0 and +0 compare equal
    const auto b = std::bit_cast<std::uint64_t>(x);
    return b >> 63 ? ~b : b | (std::uint64_t(1) << 63);
  };
  std::vector<Lead> lead(keyed.size());
  bool nan = false;
  for (std::size_t i = 0; i < keyed.size(); ++i) {
    nan |= std::isnan(keyed[i].p[0].x);
    lead[i] = {orderedBits(keyed[i].p[0].x), int(i)};
  }
  if (nan) {  // no integer orders as NaN compares: the doubles themselves
    struct LeadV {
      Vec3 p0;
      int i;
    };
    std::vector<LeadV> v(keyed.size());
    for (std::size_t i = 0; i < keyed.size(); ++i) v[i] = {keyed[i].p[0], int(i)};
    std::sort(v.begin(), v.end(), [&](const LeadV& a, const LeadV& b) {
      if (lessV(a.p0, b.p0)) return true;
      if (lessV(b.p0, a.p0)) return false;
      return less(keyed[std::size_t(a.i)], keyed[std::size_t(b.i)]);
    });
    for (std::size_t i = 0; i < faces.size(); ++i) faces[i] = keyed[std::size_t(v[i].i)].f;
    return;
  }
  std::sort(lead.begin(), lead.end(), [&](const Lead& a, const Lead& b) {
    if (a.x != b.x) return a.x < b.x;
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
  const FaceReader read(mesh);
  const MarksLease index;  // face -> its position in faces
  index->reset(mesh.faceCount(), true);
  for (std::size_t i = 0; i < faces.size(); ++i) index->tryEmplace(faces[i], int(i));
  auto in = [&](FaceId f) { return f != kInvalid && index->contains(f); };
  RegionTopology r;
  // Region vertices -> their slot in borderVerts (-1: no border edge leaves it).
  const MarksLease verts;
  verts->reset(mesh.vertexCount(), true);
  std::size_t nv = 0;
  std::size_t borderEdges = 0;
  // Border edges a -> b (region on the left), with the face (its position) and corner they
  // belong to.
  struct BorderEdge {
    VertexId a, b;
    int face;
    int k;  // the edge is face's v[k] -> v[k + 1]
  };
  std::vector<BorderEdge> border;
  // Per border vertex, the border edges leaving it (a list through nextOut, in the order met).
  struct BorderVertex {
    int count = 0;
    int first = -1, last = -1;
  };
  std::vector<BorderVertex> borderVerts;
  std::vector<int> nextOut;
  // Per face, kept for the loops and components below.
  std::vector<std::array<VertexId, 3>> corners(faces.size());
  std::vector<std::array<FaceId, 3>> neighbours(faces.size());
  for (std::size_t i = 0; i < faces.size(); ++i) {
    auto& v = corners[i];
    auto& n = neighbours[i];
    read.verticesAndNeighbors(faces[i], v, n);
    for (int k = 0; k < 3; ++k) {
      if (verts->tryEmplace(v[std::size_t(k)], -1)) ++nv;
      if (!in(n[std::size_t(k)])) {
        ++borderEdges;
        const int e = int(border.size());
        border.push_back({v[std::size_t(k)], v[std::size_t(k + 1) % 3], int(i), k});
        nextOut.push_back(-1);
        int& slot = *verts->find(v[std::size_t(k)]);
        if (slot < 0) slot = int(borderVerts.size()), borderVerts.emplace_back();
        BorderVertex& bv = borderVerts[std::size_t(slot)];
        ++bv.count;
        (bv.last < 0 ? bv.first : nextOut[std::size_t(bv.last)]) = e;
        bv.last = e;
      }
    }
  }
  const std::size_t ne = (3 * faces.size() + borderEdges) / 2;
  r.eulerCharacteristic = long(nv) - long(ne) + long(faces.size());
  // A vertex the region passes through more than once (two fans) starts two border edges.
  for (const BorderVertex& bv : borderVerts) r.nonManifoldVertices += bv.count > 1;
  // The border edge a -> b, the first one met if there were two; -1 if none.
  auto borderEdge = [&](VertexId a, VertexId b) {
    const int* slot = verts->find(a);
    if (!slot || *slot < 0) return -1;
    for (int e = borderVerts[std::size_t(*slot)].first; e >= 0; e = nextOut[std::size_t(e)])
      if (border[std::size_t(e)].b == b) return e;
    return -1;
  };
  // Loops: each border edge a -> b is followed by the border edge that leaves b in the same
  // fan of region faces (rotating about b from the edge's face through region faces), so a
  // vertex the region passes through twice splits its loops the same way whatever the face
  // and vertex ids are (they differ between an edited mesh and a fresh one, and the engine's
  // messages must be those of a from-scratch run).
  std::vector<std::size_t> next(border.size(), border.size());
  for (std::size_t i = 0; i < border.size(); ++i) {
    const VertexId b = border[i].b;
    std::size_t g = std::size_t(border[i].face);
    int j = (border[i].k + 1) % 3;  // g's edge j leaves b
    for (std::size_t step = 0; step <= faces.size(); ++step) {
      const auto& gn = neighbours[g];
      if (!in(gn[std::size_t(j)])) {
        const int e = borderEdge(b, corners[g][std::size_t(j + 1) % 3]);
        if (e >= 0) next[i] = std::size_t(e);
        break;
      }
      g = std::size_t(*index->find(gn[std::size_t(j)]));
      const auto& hv = corners[g];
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
        const int* j = index->find(g);
        if (!j) continue;
        if (!seen[std::size_t(*j)]) seen[std::size_t(*j)] = 1, stack.push_back(*j);
      }
    }
  }
  return r;
}

}  // namespace jz::surface

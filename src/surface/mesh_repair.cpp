// The only translation unit of surface/ that includes CGAL (its headers are slow to compile).
// The steps and their order are mesh_repair.h's; each CGAL call is documented in CGAL 5.5's
// Polygon Mesh Processing reference (repair, orientation and stitching).
#include "surface/mesh_repair.h"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_mesh_processing/connected_components.h>
#include <CGAL/Polygon_mesh_processing/manifoldness.h>
#include <CGAL/Polygon_mesh_processing/orient_polygon_soup.h>
#include <CGAL/Polygon_mesh_processing/orientation.h>
#include <CGAL/Polygon_mesh_processing/polygon_soup_to_polygon_mesh.h>
#include <CGAL/Polygon_mesh_processing/repair_degeneracies.h>
#include <CGAL/Polygon_mesh_processing/shape_predicates.h>
#include <CGAL/Polygon_mesh_processing/stitch_borders.h>
#include <CGAL/Surface_mesh.h>

#include <algorithm>
#include <map>
#include <optional>
#include <set>
#include <sstream>
#include <unordered_map>

#include "core/error.h"

namespace jz::surface {
namespace {

namespace PMP = CGAL::Polygon_mesh_processing;
using K = CGAL::Exact_predicates_inexact_constructions_kernel;
using Point = K::Point_3;
using SM = CGAL::Surface_mesh<Point>;
using VI = SM::Vertex_index;
using FI = SM::Face_index;
using HI = SM::Halfedge_index;
using Tri = std::array<int, 3>;

std::uint64_t edgeKey(int a, int b) {
  if (a > b) std::swap(a, b);
  return (std::uint64_t(std::uint32_t(a)) << 32) | std::uint32_t(b);
}

// Positions compare as CGAL's Equal_3 and Less_xyz_3 do (exact doubles).
using PosKey = std::array<double, 3>;
PosKey posKey(const Vec3& p) { return {p.x, p.y, p.z}; }
PosKey posKey(const Point& p) { return {p.x(), p.y(), p.z()}; }
Vec3 toVec3(const Point& p) { return {p.x(), p.y(), p.z()}; }

Vec3 centroid(const std::vector<Vec3>& P, const Tri& t) { return (P[t[0]] + P[t[1]] + P[t[2]]) / 3.0; }

// The project's zero-area test (surface/mesh_defects.h) as CGAL's collinearity, for faces that
// exact predicates do not see as degenerate: a vertex on an edge up to round-off, as a modeller
// or a scanner writes it.
struct ZeroAreaTraits : K {
  struct Collinear_3 {
    bool operator()(const Point& a, const Point& b, const Point& c) const {
      return K().collinear_3_object()(a, b, c) || isZeroAreaTriangle(toVec3(a), toVec3(b), toVec3(c));
    }
  };
  [[nodiscard]] Collinear_3 collinear_3_object() const { return {}; }
};

bool hasRepeatedVertex(const Tri& t) { return t[0] == t[1] || t[1] == t[2] || t[0] == t[2]; }

// Border edges (one face) whose positions another border edge repeats in the opposite
// direction on other vertices: what stitching would join.
bool hasStitchableBorders(const std::vector<Vec3>& P, const std::vector<Tri>& T) {
  std::unordered_map<std::uint64_t, int> faces;
  for (const Tri& t : T)
    if (!hasRepeatedVertex(t))
      for (int k = 0; k < 3; ++k) ++faces[edgeKey(t[k], t[(k + 1) % 3])];
  std::map<std::pair<PosKey, PosKey>, std::vector<std::pair<int, int>>> border;
  for (const Tri& t : T) {
    if (hasRepeatedVertex(t)) continue;
    for (int k = 0; k < 3; ++k) {
      const int u = t[k], v = t[(k + 1) % 3];
      if (faces[edgeKey(u, v)] == 1) border[{posKey(P[u]), posKey(P[v])}].push_back({u, v});
    }
  }
  for (const auto& [seg, list] : border) {
    const auto it = border.find({seg.second, seg.first});
    if (it == border.end()) continue;
    for (const auto& [u, v] : list)
      for (const auto& [x, y] : it->second)
        if (!(x == v && y == u)) return true;
  }
  return false;
}

// One pass's input: a soup and, for each of its vertices and faces, the input's number.
struct Soup {
  std::vector<Vec3> positions;
  std::vector<Tri> triangles;
  std::vector<int> vertexOrigin, faceOrigin;
};

// What orient_polygon_soup reports through its visitor (PMPPolygonSoupOrientationVisitor). The
// function copies its visitor, so the record lives outside.
struct OrientLog {
  std::set<std::pair<std::size_t, std::size_t>> cutEdges;
  std::map<std::size_t, std::size_t> splitVertices;  // vertex -> link components
  std::vector<std::pair<std::size_t, std::size_t>> duplicated;  // (vertex, its new copy)
  std::vector<char> reversed;                                   // per polygon
};

struct OrientVisitor : PMP::Default_orientation_visitor {
  OrientLog* log = nullptr;
  void non_manifold_edge(std::size_t a, std::size_t b, std::size_t) {
    log->cutEdges.insert({std::min(a, b), std::max(a, b)});
  }
  void non_manifold_vertex(std::size_t v, std::size_t links) { log->splitVertices[v] = links; }
  void duplicated_vertex(std::size_t v, std::size_t copy) { log->duplicated.push_back({v, copy}); }
  void polygon_orientation_reversed(std::size_t p) { log->reversed[p] ^= 1; }
};

class Pass {
 public:
  Pass(const Soup& in, MeshRepairReport& report) : in_(in), r_(report) {}

  Soup run() {
    mergeEndsOfZeroLengthEdges();
    removeFacesWithRepeatedVertices();
    removeDuplicateFaces();
    orientAndCut();
    buildHalfedgeMesh();
    keepTheFilesOrientation();
    stitch();
    splitNonManifoldVertices();
    removeZeroAreaFaces();
    return extract();
  }

 private:
  // --- numbers -------------------------------------------------------------------------------
  int inVertex(std::size_t local) const { return local < in_.vertexOrigin.size() ? in_.vertexOrigin[local] : -1; }
  int inFace(int local) const { return local >= 0 ? in_.faceOrigin[std::size_t(local)] : -1; }

  void edit(RepairEdit::Kind kind, int localFace, std::vector<int> localVertices, Vec3 at, std::size_t count = 0,
            int otherLocalFace = -1) {
    RepairEdit e;
    e.kind = kind;
    e.face = inFace(localFace);
    e.other = inFace(otherLocalFace);
    for (int v : localVertices) e.vertices.push_back(v >= 0 ? inVertex(std::size_t(v)) : -1);
    e.count = count;
    e.at = at;
    r_.edits.push_back(std::move(e));
  }

  // --- 0. the two ends of an edge of zero length are one point ---------------------------------
  // The targeted form of merge_duplicate_points_in_polygon_soup: merging every pair of equal
  // points would join again the copies a pinch was split into, and weld seams that stitching
  // (step 4) joins only where the result is manifold. A face with such an edge is a needle of
  // no area; once its ends are one vertex it has a repeated vertex and goes in step 1. (CGAL
  // 5.5's remove_degenerate_faces can loop forever on clusters of zero-length edges.)
  void mergeEndsOfZeroLengthEdges() {
    const auto& P = in_.positions;
    tris_ = in_.triangles;
    std::vector<int> parent(P.size());
    for (std::size_t i = 0; i < P.size(); ++i) parent[i] = int(i);
    auto root = [&](int x) {
      while (parent[std::size_t(x)] != x) x = parent[std::size_t(x)] = parent[std::size_t(parent[std::size_t(x)])];
      return x;
    };
    bool any = false;
    for (const Tri& t : tris_)
      for (int k = 0; k < 3; ++k) {
        const int u = t[k], v = t[(k + 1) % 3];
        if (u == v || posKey(P[std::size_t(u)]) != posKey(P[std::size_t(v)])) continue;
        const int a = root(u), b = root(v);
        if (a == b) continue;
        parent[std::size_t(std::max(a, b))] = std::min(a, b);  // the lower number stays
        any = true;
      }
    if (!any) return;
    for (std::size_t v = 0; v < P.size(); ++v)
      if (const int r = root(int(v)); r != int(v)) {
        ++r_.pointsMerged;
        edit(RepairEdit::Kind::Merged, -1, {int(v), r}, P[v]);
      }
    for (Tri& t : tris_)
      for (int& v : t) v = root(v);
  }

  // --- 1. faces with a repeated vertex (repair_polygon_soup drops them as invalid polygons) ---
  void removeFacesWithRepeatedVertices() {
    const auto& T = in_.triangles;
    keep_.assign(T.size(), 1);
    for (std::size_t f = 0; f < T.size(); ++f) {
      if (hasRepeatedVertex(T[f])) {
        keep_[f] = 0;
        ++r_.repeatedVertexFaces;
        edit(RepairEdit::Kind::RepeatedVertexFace, int(f), {T[f][0], T[f][1], T[f][2]}, centroid(in_.positions, T[f]));
      } else if (hasRepeatedVertex(tris_[f])) {  // a needle whose ends step 0 merged
        keep_[f] = 0;
        ++r_.zeroAreaFaces;
        edit(RepairEdit::Kind::ZeroAreaFace, int(f), {T[f][0], T[f][1], T[f][2]}, centroid(in_.positions, T[f]));
      }
    }
  }

  // --- 2. duplicate faces ----------------------------------------------------------------------
  // merge_duplicate_polygons_in_polygon_soup keeps one of a group, chosen arbitrarily, or none
  // for all groups alike; here each group is decided from its neighbourhood, all groups on the
  // counts before any removal (a shared wall of many faces goes whole).
  void removeDuplicateFaces() {
    const auto& T = tris_;
    std::map<Tri, std::vector<int>> groups;
    std::unordered_map<std::uint64_t, int> edgeFaces;
    std::unordered_map<std::uint64_t, int> directed;  // (u -> v) as (u << 32 | v)
    auto dkey = [](int u, int v) { return (std::uint64_t(std::uint32_t(u)) << 32) | std::uint32_t(v); };
    for (std::size_t f = 0; f < T.size(); ++f) {
      if (!keep_[f]) continue;
      Tri s = T[f];
      std::sort(s.begin(), s.end());
      groups[s].push_back(int(f));
      for (int k = 0; k < 3; ++k) {
        ++edgeFaces[edgeKey(T[f][k], T[f][(k + 1) % 3])];
        ++directed[dkey(T[f][k], T[f][(k + 1) % 3])];
      }
    }
    std::vector<int> drop;
    for (const auto& [s, g] : groups) {
      if (g.size() < 2) continue;
      const int n = int(g.size());
      // Edges over two faces with one copy kept against with none.
      int badKeep = 0, badDrop = 0;
      const Tri& t0 = T[std::size_t(g[0])];
      for (int k = 0; k < 3; ++k) {
        const int others = edgeFaces[edgeKey(t0[k], t0[(k + 1) % 3])] - n;
        badKeep += others + 1 > 2;
        badDrop += others > 2;
      }
      int kept = -1;
      if (badKeep <= badDrop) {
        // The copy whose edges run against the neighbours' (consistent orientation); the first
        // of equals.
        int best = 0;
        for (int i = 0; i < n; ++i) {
          const Tri& t = T[std::size_t(g[std::size_t(i)])];
          int score = 0;
          for (int k = 0; k < 3; ++k) {
            const int u = t[k], v = t[(k + 1) % 3];
            int against = directed[dkey(v, u)], along = directed[dkey(u, v)];
            // the group's own copies are not neighbours
            for (int j : g) {
              const Tri& o = T[std::size_t(j)];
              for (int q = 0; q < 3; ++q) {
                if (o[q] == v && o[(q + 1) % 3] == u) --against;
                if (o[q] == u && o[(q + 1) % 3] == v) --along;
              }
            }
            score += against - along;
          }
          if (kept < 0 || score > best) kept = i, best = score;
        }
      }
      for (int i = 0; i < n; ++i) {
        if (i == kept) continue;
        const int f = g[std::size_t(i)];
        drop.push_back(f);
        const int other = kept >= 0 ? g[std::size_t(kept)] : g[i == 0 ? 1 : 0];
        ++r_.duplicateFaces;
        edit(RepairEdit::Kind::DuplicateFace, f, {T[std::size_t(f)][0], T[std::size_t(f)][1], T[std::size_t(f)][2]},
             centroid(in_.positions, T[std::size_t(f)]), 0, other);
      }
    }
    for (int f : drop) keep_[std::size_t(f)] = 0;
  }

  // --- 3. orientation, non-manifold edges and vertices (orient_polygon_soup) -------------------
  void orientAndCut() {
    const auto& T = tris_;
    points_.reserve(in_.positions.size());
    for (const Vec3& p : in_.positions) points_.emplace_back(p.x, p.y, p.z);
    for (std::size_t f = 0; f < T.size(); ++f) {
      if (!keep_[f]) continue;
      polygons_.push_back({std::size_t(T[f][0]), std::size_t(T[f][1]), std::size_t(T[f][2])});
      polygonFace_.push_back(int(f));
    }
    log_.reversed.assign(polygons_.size(), 0);
    OrientVisitor visitor;
    visitor.log = &log_;
    PMP::orient_polygon_soup(points_, polygons_, CGAL::parameters::visitor(visitor));
    pointSource_.resize(points_.size());
    for (std::size_t i = 0; i < in_.positions.size(); ++i) pointSource_[i] = int(i);
    for (const auto& [v, copy] : log_.duplicated) pointSource_[copy] = pointSource_[v];
    std::unordered_map<std::uint64_t, std::size_t> edgeFaces;
    if (!log_.cutEdges.empty())
      for (std::size_t f = 0; f < T.size(); ++f)
        if (keep_[f])
          for (int k = 0; k < 3; ++k) ++edgeFaces[edgeKey(T[f][k], T[f][(k + 1) % 3])];
    for (const auto& [a, b] : log_.cutEdges) {
      ++r_.edgesCut;
      edit(RepairEdit::Kind::EdgeCut, -1, {int(a), int(b)}, 0.5 * (in_.positions[a] + in_.positions[b]),
           edgeFaces[edgeKey(int(a), int(b))]);
    }
    std::map<std::size_t, std::size_t> copies;
    for (const auto& [v, copy] : log_.duplicated) ++copies[v];
    for (const auto& [v, n] : copies) {
      edit(RepairEdit::Kind::VertexSplit, -1, {int(v)}, in_.positions[v], n);
    }
  }

  // --- the half-edge copy: vertex i is point i, face k is polygon k ---------------------------
  void buildHalfedgeMesh() {
    if (!PMP::is_polygon_soup_a_polygon_mesh(polygons_))
      throw Error(ErrorCode::Internal, "mesh repair: orient_polygon_soup left a soup that is no polygon mesh");
    sm_.set_recycle_garbage(false);  // new elements are appended: the input's stay in order
    PMP::polygon_soup_to_polygon_mesh(points_, polygons_, sm_);
    JZ_ASSERT(sm_.number_of_vertices() == points_.size() && sm_.number_of_faces() == polygons_.size(),
              "the half-edge copy holds every point and polygon");
    vSrc_ = sm_.add_property_map<VI, int>("v:jz_source", -1).first;
    fSrc_ = sm_.add_property_map<FI, int>("f:jz_source", -1).first;
    fRev_ = sm_.add_property_map<FI, char>("f:jz_reversed", 0).first;
    for (std::size_t i = 0; i < points_.size(); ++i) vSrc_[VI(std::uint32_t(i))] = pointSource_[i];
    for (std::size_t k = 0; k < polygons_.size(); ++k) {
      fSrc_[FI(std::uint32_t(k))] = polygonFace_[k];
      fRev_[FI(std::uint32_t(k))] = log_.reversed[k];
    }
  }

  // orient_polygon_soup keeps each component's first face as it is: a component whose other
  // faces mostly disagree with it is turned back (reverse_face_orientations), so the fewest
  // faces change.
  void keepTheFilesOrientation() {
    auto cc = sm_.add_property_map<FI, std::size_t>("f:jz_cc", 0).first;
    const std::size_t n = PMP::connected_components(sm_, cc);
    std::vector<long> vote(n, 0);
    componentFaces_.assign(n, 0);
    for (FI f : sm_.faces()) {
      vote[cc[f]] += fRev_[f] ? 1 : -1;
      ++componentFaces_[cc[f]];
    }
    for (std::size_t c = 0; c < n; ++c) {
      if (vote[c] <= 0) continue;
      std::vector<FI> faces;
      for (FI f : sm_.faces())
        if (cc[f] == c) faces.push_back(f);
      PMP::reverse_face_orientations(faces, sm_);
      for (FI f : faces) fRev_[f] ^= 1;
    }
    for (FI f : sm_.faces())
      if (fRev_[f]) {
        ++r_.reorientedFaces;
        const Tri& t = in_.triangles[std::size_t(fSrc_[f])];
        edit(RepairEdit::Kind::Reoriented, fSrc_[f], {t[0], t[1], t[2]}, centroid(in_.positions, t));
      }
    component_ = cc;
  }

  // --- 4. stitching ----------------------------------------------------------------------------
  void stitch() {
    std::map<std::pair<PosKey, PosKey>, std::vector<HI>> bySegment;
    for (HI h : sm_.halfedges()) {
      if (!sm_.is_border(h)) continue;
      PosKey a = posKey(sm_.point(sm_.source(h))), b = posKey(sm_.point(sm_.target(h)));
      if (b < a) std::swap(a, b);
      bySegment[{a, b}].push_back(h);
    }
    auto faceOf = [&](HI h) { return sm_.face(sm_.opposite(h)); };
    auto size = [&](HI h) { return componentFaces_[component_[faceOf(h)]]; };
    auto opposed = [&](HI h, HI g) {
      return sm_.point(sm_.source(h)) == sm_.point(sm_.target(g)) &&
             sm_.point(sm_.target(h)) == sm_.point(sm_.source(g)) && faceOf(h) != faceOf(g);
    };
    std::vector<std::pair<HI, HI>> pairs;
    for (auto& [seg, hs] : bySegment) {
      if (hs.size() < 2) continue;
      // The halfedges in face order, so the choice does not depend on CGAL's halfedge numbers.
      std::sort(hs.begin(), hs.end(), [&](HI a, HI b) { return faceOf(a) < faceOf(b); });
      std::optional<std::pair<HI, HI>> best;
      std::size_t bestSize = 0;
      for (std::size_t i = 0; i < hs.size(); ++i)
        for (std::size_t j = i + 1; j < hs.size(); ++j)
          if (opposed(hs[i], hs[j]) && (!best || size(hs[i]) + size(hs[j]) > bestSize)) {
            best = std::pair{hs[i], hs[j]};
            bestSize = size(hs[i]) + size(hs[j]);
          }
      if (best) pairs.push_back(*best);
    }
    if (pairs.empty()) return;
    struct Planned {
      HI kept;
      std::vector<int> vertices;
      Vec3 at;
    };
    std::vector<Planned> planned;
    for (const auto& [h, g] : pairs)
      planned.push_back({h,
                         {vSrc_[sm_.source(h)], vSrc_[sm_.target(h)], vSrc_[sm_.target(g)], vSrc_[sm_.source(g)]},
                         0.5 * (toVec3(sm_.point(sm_.source(h))) + toVec3(sm_.point(sm_.target(h))))});
    // CGAL leaves out pairs whose stitching would repeat an edge; the first halfedge of a pair
    // stitched is kept and has a face on both sides.
    r_.edgesStitched += PMP::stitch_borders(sm_, pairs);
    for (const Planned& p : planned)
      if (!sm_.is_border(p.kept)) edit(RepairEdit::Kind::Stitched, -1, p.vertices, p.at);
  }

  // duplicate_non_manifold_vertices: the first vertex of each list is the one split, the others
  // its new copies.
  void splitNonManifoldVertices() {
    std::vector<std::vector<VI>> split;
    PMP::duplicate_non_manifold_vertices(sm_, CGAL::parameters::output_iterator(std::back_inserter(split)));
    for (const auto& list : split) {
      for (std::size_t i = 1; i < list.size(); ++i) vSrc_[list[i]] = vSrc_[list[0]];
      edit(RepairEdit::Kind::VertexSplit, -1, {vSrc_[list[0]]}, toVec3(sm_.point(list[0])), list.size() - 1);
    }
  }

  // --- 5. zero-area faces (remove_degenerate_faces: flips and collapses) -----------------------
  // First with exact predicates over the whole mesh, then on the faces the project's test
  // still calls zero-area, with that test as collinearity.
  void removeZeroAreaFaces() {
    std::vector<FI> degenerate;
    PMP::degenerate_faces(sm_, std::back_inserter(degenerate));
    if (!degenerate.empty()) removeDegenerate(degenerate, false);
    degenerate.clear();
    for (FI f : sm_.faces()) {
      std::array<Vec3, 3> p{};
      int k = 0;
      for (VI v : sm_.vertices_around_face(sm_.halfedge(f))) p[std::size_t(k++)] = toVec3(sm_.point(v));
      if (isZeroAreaTriangle(p[0], p[1], p[2])) degenerate.push_back(f);
    }
    if (!degenerate.empty()) removeDegenerate(degenerate, true);
  }

  void removeDegenerate(const std::vector<FI>& degenerate, bool tolerant) {
    struct Was {
      FI f;
      int source;
      Vec3 at;
    };
    std::vector<Was> was;
    for (FI f : degenerate) {
      Vec3 c(0);
      for (VI v : sm_.vertices_around_face(sm_.halfedge(f))) c += toVec3(sm_.point(v)) / 3.0;
      was.push_back({f, fSrc_[f], c});
    }
    if (tolerant)
      PMP::remove_degenerate_faces(degenerate, sm_, CGAL::parameters::geom_traits(ZeroAreaTraits()));
    else
      PMP::remove_degenerate_faces(sm_);
    splitNonManifoldVertices();
    for (const Was& w : was) {
      // (remove_degenerate_faces clears a mesh whose faces are all degenerate)
      if (sm_.has_valid_index(w.f) && !sm_.is_removed(w.f)) {
        std::array<Vec3, 3> p{};
        int k = 0;
        for (VI v : sm_.vertices_around_face(sm_.halfedge(w.f))) p[std::size_t(k++)] = toVec3(sm_.point(v));
        if (isZeroAreaTriangle(p[0], p[1], p[2])) continue;
      }
      ++r_.zeroAreaFaces;
      std::vector<int> corners;
      if (w.source >= 0) {
        const Tri& t = in_.triangles[std::size_t(w.source)];
        corners = {t[0], t[1], t[2]};
      }
      edit(RepairEdit::Kind::ZeroAreaFace, w.source, corners, w.at);
    }
  }

  // --- the result, in the input's order --------------------------------------------------------
  Soup extract() {
    const auto& P = in_.positions;
    const auto& T = in_.triangles;
    const std::size_t n = P.size();
    std::vector<char> usedIn(n, 0);
    for (const Tri& t : T)
      for (int v : t) usedIn[std::size_t(v)] = 1;
    auto hasFaces = [&](VI v) { return !sm_.is_isolated(v); };
    // Each input vertex is claimed by the first live vertex of its own source at its own
    // position; the others at its position become its copies.
    std::vector<long> claim(n, -1);
    std::vector<int> label(sm_.number_of_vertices() + sm_.number_of_removed_vertices(), -1);
    std::vector<VI> rest;
    for (VI v : sm_.vertices()) {
      const int s = vSrc_[v];
      const bool alive = hasFaces(v) || (s >= 0 && !usedIn[std::size_t(s)]);
      if (!alive) continue;
      if (s >= 0 && claim[std::size_t(s)] < 0 && posKey(P[std::size_t(s)]) == posKey(sm_.point(v))) {
        claim[std::size_t(s)] = long(v);
        label[v] = s;
      } else {
        rest.push_back(v);
      }
    }
    // A vertex CGAL made or moved (remove_degenerate_faces re-sorts points along a line and
    // makes a centre vertex at a collapsed edge's point) takes the number of an input vertex at
    // its exact position, so nothing is seen to move.
    std::map<PosKey, std::vector<int>> at;
    if (!rest.empty())
      for (std::size_t i = 0; i < n; ++i) at[posKey(P[i])].push_back(int(i));
    std::vector<std::pair<VI, int>> copies;  // (vertex, the input vertex it copies; -1 none)
    for (VI v : rest) {
      const auto it = at.find(posKey(sm_.point(v)));
      int free = -1, any = -1;
      if (it != at.end())
        for (int i : it->second) {
          if (any < 0) any = i;
          if (claim[std::size_t(i)] < 0) {
            free = i;
            break;
          }
        }
      if (free >= 0) {
        claim[std::size_t(free)] = long(v);
        label[v] = free;
      } else {
        const int s = vSrc_[v];
        copies.push_back({v, s >= 0 && posKey(P[std::size_t(s)]) == posKey(sm_.point(v)) ? s : any});
      }
    }
    Soup out;
    std::vector<int> index(label.size(), -1);
    for (std::size_t i = 0; i < n; ++i) {
      if (claim[i] < 0) continue;
      index[std::size_t(claim[i])] = int(out.positions.size());
      out.positions.push_back(P[i]);
      out.vertexOrigin.push_back(in_.vertexOrigin[i]);
    }
    for (const auto& [v, s] : copies) {
      index[v] = int(out.positions.size());
      out.positions.push_back(toVec3(sm_.point(v)));
      out.vertexOrigin.push_back(s >= 0 ? in_.vertexOrigin[std::size_t(s)] : -1);
      JZ_ASSERT(s >= 0, "mesh repair placed a vertex where no input vertex is");
    }
    // Faces in the copy's order (the input's, then faces CGAL made). A face keeps its input
    // number if its corners are at the input face's positions (split, welded or reoriented),
    // in the input's rotation; otherwise (flipped, collapsed) it is a new face.
    for (FI f : sm_.faces()) {
      std::array<VI, 3> c{};
      int k = 0;
      for (VI v : sm_.vertices_around_face(sm_.halfedge(f))) c[std::size_t(k++)] = v;
      Tri t{index[c[0]], index[c[1]], index[c[2]]};
      JZ_ASSERT(t[0] >= 0 && t[1] >= 0 && t[2] >= 0, "a live face uses live vertices");
      int source = fSrc_[f];
      if (source >= 0) {
        const Tri& a = T[std::size_t(source)];
        std::array<PosKey, 3> pa{}, pb{};
        for (int q = 0; q < 3; ++q) {
          pa[std::size_t(q)] = posKey(P[std::size_t(a[std::size_t(q)])]);
          pb[std::size_t(q)] = posKey(out.positions[std::size_t(t[std::size_t(q)])]);
        }
        auto sa = pa, sb = pb;
        std::sort(sa.begin(), sa.end());
        std::sort(sb.begin(), sb.end());
        if (sa != sb) {
          source = -1;
        } else {
          for (int q = 0; q < 3 && pb[0] != pa[0]; ++q) {
            std::rotate(t.begin(), t.begin() + 1, t.end());
            std::rotate(pb.begin(), pb.begin() + 1, pb.end());
          }
        }
      }
      out.triangles.push_back(t);
      out.faceOrigin.push_back(inFace(source));
    }
    return out;
  }

  const Soup& in_;
  MeshRepairReport& r_;
  std::vector<Tri> tris_;  // the input's triangles on merged vertices (step 0)
  std::vector<char> keep_;
  std::vector<Point> points_;
  std::vector<std::vector<std::size_t>> polygons_;
  std::vector<int> polygonFace_, pointSource_;
  OrientLog log_;
  SM sm_;
  SM::Property_map<VI, int> vSrc_;
  SM::Property_map<FI, int> fSrc_;
  SM::Property_map<FI, char> fRev_;
  SM::Property_map<FI, std::size_t> component_;
  std::vector<std::size_t> componentFaces_;
};

bool sameSoup(const Soup& a, const Soup& b) {
  return a.positions == b.positions && a.triangles == b.triangles;
}

std::string fmt(const Vec3& p) {
  std::ostringstream os;
  os << '(' << p.x << ", " << p.y << ", " << p.z << ')';
  return os.str();
}

std::string numbers(const std::vector<int>& vs) {
  std::ostringstream os;
  for (std::size_t i = 0; i < vs.size(); ++i) {
    if (i) os << ' ';
    if (vs[i] >= 0) os << vs[i] + 1;
    else os << "(new)";
  }
  return os.str();
}

}  // namespace

bool needsRepair(const std::vector<Vec3>& positions, const std::vector<std::array<int, 3>>& triangles) {
  return !findMeshDefects(positions, triangles).empty() || hasStitchableBorders(positions, triangles);
}

MeshRepairReport repairMesh(std::vector<Vec3>& positions, std::vector<std::array<int, 3>>& triangles,
                            const RepairOptions& options) {
  MeshRepairReport report;
  Soup soup;
  soup.vertexOrigin.resize(positions.size());
  soup.faceOrigin.resize(triangles.size());
  for (std::size_t i = 0; i < positions.size(); ++i) soup.vertexOrigin[i] = int(i);
  for (std::size_t f = 0; f < triangles.size(); ++f) soup.faceOrigin[f] = int(f);
  if (options.skipIfClean && !needsRepair(positions, triangles)) {
    report.vertexOrigin = std::move(soup.vertexOrigin);
    report.faceOrigin = std::move(soup.faceOrigin);
    return report;
  }
  const std::size_t inputFaces = triangles.size(), inputVertices = positions.size();
  std::vector<char> usedIn(inputVertices, 0);
  for (const Tri& t : triangles)
    for (int v : t) usedIn[std::size_t(v)] = 1;
  soup.positions = positions;
  soup.triangles = triangles;
  // A pass can leave work for another (a flip that makes a duplicate); three are plenty, and a
  // pass that changes nothing ends it.
  for (int pass = 0; pass < 3; ++pass) {
    Soup next = Pass(soup, report).run();
    const bool same = sameSoup(next, soup);
    soup = std::move(next);
    report.left = findMeshDefects(soup.positions, soup.triangles);
    if (same || (report.left.empty() && !hasStitchableBorders(soup.positions, soup.triangles))) break;
  }
  if (soup.triangles.empty())
    throw Error(ErrorCode::MeshDefect, "mesh repair: no face is left (every face is degenerate or a duplicate)");
  std::vector<char> faceKept(inputFaces, 0), vertexKept(inputVertices, 0);
  for (int f : soup.faceOrigin) {
    if (f >= 0) faceKept[std::size_t(f)] = 1;
    else ++report.facesAdded;
  }
  for (int v : soup.vertexOrigin)
    if (v >= 0) vertexKept[std::size_t(v)] = 1;
  for (char k : faceKept) report.facesRemoved += !k;
  // Net counts of vertices: copies in the result, input vertices gone (welded onto another at
  // the same position, or no longer used by any face).
  std::vector<int> copiesOf(inputVertices, 0);
  std::set<PosKey> kept;
  for (std::size_t i = 0; i < soup.positions.size(); ++i) {
    kept.insert(posKey(soup.positions[i]));
    if (soup.vertexOrigin[i] >= 0) ++copiesOf[std::size_t(soup.vertexOrigin[i])];
  }
  report.verticesSplit = report.vertexCopies = 0;
  for (std::size_t v = 0; v < inputVertices; ++v) {
    if (copiesOf[v] > 1) {
      ++report.verticesSplit;
      report.vertexCopies += std::size_t(copiesOf[v] - 1);
    }
    if (!usedIn[v] || vertexKept[v]) continue;
    if (kept.count(posKey(positions[v]))) ++report.verticesWelded;
    else ++report.verticesDropped;
  }
  positions = std::move(soup.positions);
  triangles = std::move(soup.triangles);
  report.vertexOrigin = std::move(soup.vertexOrigin);
  report.faceOrigin = std::move(soup.faceOrigin);
  return report;
}

bool MeshRepairReport::changed() const {
  return !edits.empty() || facesAdded || facesRemoved || verticesWelded || verticesDropped;
}

std::string MeshRepairReport::summary() const {
  std::ostringstream os;
  const char* sep = "";
  auto item = [&](std::size_t n, const char* verb, const char* one, const char* many) {
    if (!n) return;
    os << sep << verb << ' ' << n << ' ' << (n == 1 ? one : many);
    sep = ", ";
  };
  item(repeatedVertexFaces, "removed", "face with a repeated vertex", "faces with a repeated vertex");
  item(duplicateFaces, "removed", "duplicate face", "duplicate faces");
  item(zeroAreaFaces, "removed", "zero-area face", "zero-area faces");
  item(reorientedFaces, "reoriented", "face", "faces");
  item(edgesCut, "cut", "non-manifold edge", "non-manifold edges");
  if (verticesSplit) {
    os << sep << "split " << verticesSplit << (verticesSplit == 1 ? " vertex" : " vertices") << " into sheets ("
       << vertexCopies << (vertexCopies == 1 ? " copy)" : " copies)");
    sep = ", ";
  }
  item(edgesStitched, "stitched", "border edge", "border edges");
  item(verticesWelded, "welded", "vertex", "vertices");
  item(facesAdded, "made", "face (flips)", "faces (flips)");
  item(verticesDropped, "dropped", "vertex no face uses", "vertices no face uses");
  const std::string s = os.str();
  return s.empty() ? "nothing to repair" : s;
}

std::string MeshRepairReport::listing(std::size_t limit) const {
  std::ostringstream os;
  std::map<RepairEdit::Kind, std::size_t> shown;
  std::map<RepairEdit::Kind, std::size_t> total;
  for (const RepairEdit& e : edits) ++total[e.kind];
  for (const RepairEdit& e : edits) {
    if (shown[e.kind]++ >= limit) continue;
    const std::string face = e.face >= 0 ? "face " + std::to_string(e.face + 1) : "a face made by repair";
    switch (e.kind) {
      case RepairEdit::Kind::RepeatedVertexFace:
        os << "  removed " << face << " (vertices " << numbers(e.vertices) << "): a vertex repeated, at " << fmt(e.at) << "\n";
        break;
      case RepairEdit::Kind::DuplicateFace:
        os << "  removed " << face << " (vertices " << numbers(e.vertices) << "): a duplicate of face "
           << (e.other >= 0 ? std::to_string(e.other + 1) : std::string("(new)")) << ", at " << fmt(e.at) << "\n";
        break;
      case RepairEdit::Kind::ZeroAreaFace:
        os << "  removed zero-area " << face << (e.vertices.empty() ? "" : " (vertices " + numbers(e.vertices) + ")")
           << " at " << fmt(e.at) << "\n";
        break;
      case RepairEdit::Kind::Reoriented:
        os << "  reoriented " << face << " (vertices " << numbers(e.vertices) << ") at " << fmt(e.at) << "\n";
        break;
      case RepairEdit::Kind::EdgeCut:
        os << "  cut non-manifold edge: vertices " << numbers(e.vertices) << " (" << e.count << " faces) at "
           << fmt(e.at) << "\n";
        break;
      case RepairEdit::Kind::VertexSplit:
        os << "  split vertex " << numbers(e.vertices) << " (" << e.count << (e.count == 1 ? " copy" : " copies")
           << ") at " << fmt(e.at) << "\n";
        break;
      case RepairEdit::Kind::Merged:
        os << "  merged vertex " << numbers({e.vertices[0]}) << " into " << numbers({e.vertices[1]})
           << " (an edge of zero length) at " << fmt(e.at) << "\n";
        break;
      case RepairEdit::Kind::Stitched:
        os << "  stitched border edge: vertices " << numbers({e.vertices[0], e.vertices[1]});
        if (e.vertices[0] == e.vertices[2] && e.vertices[1] == e.vertices[3]) os << " to its copy";
        else os << " to " << numbers({e.vertices[2], e.vertices[3]});
        os << " at " << fmt(e.at) << "\n";
        break;
    }
  }
  for (const auto& [kind, n] : total)
    if (n > limit) os << "  ... and " << n - limit << " more of that kind\n";
  return os.str();
}

std::string MeshRepairReport::leftListing(const std::vector<Vec3>& P, const std::vector<std::array<int, 3>>& T,
                                          std::size_t limit) const {
  std::ostringstream os;
  auto more = [&](std::size_t n) {
    if (n > limit) os << "  ... and " << n - limit << " more\n";
  };
  for (std::size_t i = 0; i < left.nonManifoldEdges.size() && i < limit; ++i) {
    const auto& e = left.nonManifoldEdges[i];
    os << "  non-manifold edge: vertices " << e[0] + 1 << " " << e[1] + 1 << " at "
       << fmt(0.5 * (P[std::size_t(e[0])] + P[std::size_t(e[1])])) << "\n";
  }
  more(left.nonManifoldEdges.size());
  for (std::size_t i = 0; i < left.nonManifoldVertices.size() && i < limit; ++i)
    os << "  pinch vertex " << left.nonManifoldVertices[i] + 1 << " at " << fmt(P[std::size_t(left.nonManifoldVertices[i])])
       << "\n";
  more(left.nonManifoldVertices.size());
  auto faces = [&](const std::vector<int>& list, const char* what) {
    for (std::size_t i = 0; i < list.size() && i < limit; ++i) {
      const Tri& t = T[std::size_t(list[i])];
      os << "  " << what << ": face " << list[i] + 1 << " (vertices " << t[0] + 1 << " " << t[1] + 1 << " " << t[2] + 1
         << ") at " << fmt(centroid(P, t)) << "\n";
    }
    more(list.size());
  };
  faces(left.degenerateFaces, "degenerate face");
  faces(left.duplicateFaces, "duplicate face");
  faces(left.zeroAreaFaces, "zero-area face");
  return os.str();
}

}  // namespace jz::surface

#include "geom2/split_cdt.h"

// Why the certificate is enough. Let T be the CDT of the rounded points (input points as
// given, each crossing X rounded to X'), in which every piece of every split constraint is
// an edge. Put the exact crossings back into T's triangles. If
//   (1) every vertex on T's hull is an input point (the boundary polygon does not move), and
//   (2) every triangle with a crossing among its corners is still counter-clockwise with the
//       exact coordinates (the others do not move at all),
// then T with the exact coordinates is still a triangulation of the same polygon: every
// point inside is covered by as many triangles as the boundary winds around it, once (all
// triangles positive: a degree argument), so no two overlap and no vertex lies on another
// edge. Every exact piece is then an edge of it: T is a constrained triangulation of the
// exact arrangement, and the parity flood over its faces (purely combinatorial) gives the
// exact answer. Only its Delaunay property refers to the rounded points, which is all the
// exact path's output (rounded afterwards) could claim as well.
//
// The crossings themselves are decided by exact orientations of input points, ordered along
// their constraints and checked in (2) through interval enclosures of the exact point (one
// per crossing), with rational arithmetic only where an enclosure cannot decide.
#include <CGAL/Constrained_Delaunay_triangulation_2.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Exact_rational.h>
#include <CGAL/Interval_nt.h>
#include <CGAL/Triangulation_face_base_with_info_2.h>
#include <CGAL/Triangulation_vertex_base_with_info_2.h>

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>

#include "geom2/polygon.h"

namespace jz::geom2 {
namespace {

using K = CGAL::Exact_predicates_inexact_constructions_kernel;
using Point = K::Point_2;
using Vb = CGAL::Triangulation_vertex_base_with_info_2<int, K>;
struct FaceInfo {
  std::uint32_t parity = 0;
  std::array<std::uint32_t, 3> tag{};  // of the constraint on edge i (0 if none)
  bool seen = false;
};
using Fb = CGAL::Triangulation_face_base_with_info_2<FaceInfo, K, CGAL::Constrained_triangulation_face_base_2<K>>;
using Tds = CGAL::Triangulation_data_structure_2<Vb, Fb>;
// Constraints are split beforehand, so none may cross or overlap another: CGAL throws if one
// does (the certificate then fails), instead of constructing a point inexactly.
using Cdt = CGAL::Constrained_Delaunay_triangulation_2<K, Tds, CGAL::No_constraint_intersection_tag>;

using I = CGAL::Interval_nt<false>;  // arithmetic only under a Protect_FPU_rounding (upward)
using Q = CGAL::Exact_rational;

struct Segment {
  int a = 0, b = 0;  // output vertices, a < b
  std::uint32_t tag = 0;
  std::vector<int> crossings;  // indices into the crossing list, ordered from a to b
};

struct Crossing {
  int s1 = 0, s2 = 0;  // the two segments
  I x, y;              // enclosure of the exact point
};

std::uint64_t pairKey(int a, int b) {
  return (std::uint64_t(std::uint32_t(std::min(a, b))) << 32) | std::uint32_t(std::max(a, b));
}

struct PointKey {
  std::uint64_t x = ~std::uint64_t(0), y = ~std::uint64_t(0);  // the default: an empty slot (a NaN)
  bool operator==(const PointKey&) const = default;
};
std::uint64_t hashOf(const PointKey& k) { return (k.x * 0x9E3779B97F4A7C15ull) ^ (k.y * 0xC2B2AE3D27D4EB4Full); }
std::uint64_t hashOf(std::uint64_t k) { return k * 0x9E3779B97F4A7C15ull; }

// An insert-only hash map by open addressing (one allocation, no node per entry: these run
// once per cut on a few thousand keys). Key's default value marks an empty slot and is
// never inserted.
template <typename Key, typename Value>
class FlatMap {
 public:
  explicit FlatMap(std::size_t expected) {
    std::size_t capacity = 16;
    while (capacity < 2 * expected + 2) capacity *= 2;
    keys_.assign(capacity, Key{});
    values_.resize(capacity);
    mask_ = capacity - 1;
  }
  // The value at key, inserting value if absent; second = inserted.
  std::pair<Value*, bool> tryEmplace(const Key& key, const Value& value) {
    if (2 * (size_ + 1) > keys_.size()) grow();
    std::size_t i = std::size_t(hashOf(key) >> 20) & mask_;
    for (; !(keys_[i] == Key{}); i = (i + 1) & mask_)
      if (keys_[i] == key) return {&values_[i], false};
    keys_[i] = key;
    values_[i] = value;
    ++size_;
    return {&values_[i], true};
  }

 private:
  void grow() {
    FlatMap bigger(keys_.size());
    for (std::size_t i = 0; i < keys_.size(); ++i)
      if (!(keys_[i] == Key{})) bigger.tryEmplace(keys_[i], values_[i]);
    *this = std::move(bigger);
  }
  std::vector<Key> keys_;
  std::vector<Value> values_;
  std::size_t mask_ = 0, size_ = 0;
};
// -0.0 and 0.0 are one coordinate (CGAL compares them equal).
PointKey keyOf(const Vec2& p) { return {std::bit_cast<std::uint64_t>(p.x + 0.0), std::bit_cast<std::uint64_t>(p.y + 0.0)}; }

int orient(const Vec2& a, const Vec2& b, const Vec2& c) {
  return int(K::Orientation_2()(Point(a.x, a.y), Point(b.x, b.y), Point(c.x, c.y)));
}

// Lexicographic order of points (exact on doubles): along a line, the order of its points.
int compareXY(const Vec2& a, const Vec2& b) {
  if (a.x != b.x) return a.x < b.x ? -1 : 1;
  if (a.y != b.y) return a.y < b.y ? -1 : 1;
  return 0;
}

enum class Contact { None, Cross, Touch };

// How closed segments pq and rw meet: not at all (or only at a shared end point), crossing at
// one point inside both, or anything else (an end point on the other segment, overlap).
Contact contact(const Vec2& p, const Vec2& q, const Vec2& r, const Vec2& w, bool shareEnd) {
  if (shareEnd) {
    // The shared end s and the two others u, v: collinear and on the same side of s = overlap.
    const Vec2 s = (p == r || p == w) ? p : q;
    const Vec2 u = s == p ? q : p, v = s == r ? w : r;
    if (orient(s, u, v) != 0) return Contact::None;
    return compareXY(u, s) == compareXY(v, s) ? Contact::Touch : Contact::None;
  }
  const int o1 = orient(p, q, r), o2 = orient(p, q, w);
  if (o1 == o2 && o1 != 0) return Contact::None;
  const int o3 = orient(r, w, p), o4 = orient(r, w, q);
  if (o3 == o4 && o3 != 0) return Contact::None;
  if (o1 != 0 && o2 != 0 && o3 != 0 && o4 != 0) return Contact::Cross;
  if (o1 == 0 && o2 == 0) {  // collinear: do their spans along the line meet?
    const Vec2 lo1 = compareXY(p, q) < 0 ? p : q, hi1 = compareXY(p, q) < 0 ? q : p;
    const Vec2 lo2 = compareXY(r, w) < 0 ? r : w, hi2 = compareXY(r, w) < 0 ? w : r;
    return compareXY(hi1, lo2) < 0 || compareXY(hi2, lo1) < 0 ? Contact::None : Contact::Touch;
  }
  return Contact::Touch;  // an end point inside the other segment
}

// The parameter t of p + t (q - p) on the line through r and w: the crossing of pq with rw.
template <typename N>
N crossingParameter(const Vec2& p, const Vec2& q, const Vec2& r, const Vec2& w) {
  const N wx = N(w.x) - N(r.x), wy = N(w.y) - N(r.y);
  const N num = (N(r.x) - N(p.x)) * wy - (N(r.y) - N(p.y)) * wx;
  const N den = (N(q.x) - N(p.x)) * wy - (N(q.y) - N(p.y)) * wx;
  return num / den;
}

// Calls f(i, j) once for each pair i < j of boxes that overlap (closed): a uniform grid of
// about one cell per box; a pair is reported in the cell holding its overlap's low corner.
template <typename F>
void forOverlappingBoxes(const std::vector<Box2>& boxes, F&& f) {
  if (boxes.size() < 2) return;
  Box2 all;
  for (const Box2& b : boxes) all.extend(b.lo), all.extend(b.hi);
  const Vec2 size = all.hi - all.lo;
  const double n = double(boxes.size());
  double side = std::sqrt(size.x * size.y / n);
  if (!(side > 0)) side = std::max(size.x, size.y) / n;
  int nx = 1, ny = 1;
  if (side > 0 && std::isfinite(side)) {
    nx = int(std::clamp(std::ceil(size.x / side), 1.0, 1024.0));
    ny = int(std::clamp(std::ceil(size.y / side), 1.0, 1024.0));
  }
  const Vec2 cell(nx > 1 ? size.x / nx : 1.0, ny > 1 ? size.y / ny : 1.0);
  auto cx = [&](double x) { return nx == 1 ? 0 : std::clamp(int(std::floor((x - all.lo.x) / cell.x)), 0, nx - 1); };
  auto cy = [&](double y) { return ny == 1 ? 0 : std::clamp(int(std::floor((y - all.lo.y) / cell.y)), 0, ny - 1); };
  std::vector<std::array<int, 4>> range(boxes.size());
  std::vector<int> start(std::size_t(nx) * ny + 1, 0);
  for (std::size_t i = 0; i < boxes.size(); ++i) {
    range[i] = {cx(boxes[i].lo.x), cx(boxes[i].hi.x), cy(boxes[i].lo.y), cy(boxes[i].hi.y)};
    for (int y = range[i][2]; y <= range[i][3]; ++y)
      for (int x = range[i][0]; x <= range[i][1]; ++x) ++start[std::size_t(y) * nx + x + 1];
  }
  for (std::size_t c = 1; c < start.size(); ++c) start[c] += start[c - 1];
  std::vector<int> items(std::size_t(start.back()));
  std::vector<int> fill(start.begin(), start.end() - 1);
  for (std::size_t i = 0; i < boxes.size(); ++i)
    for (int y = range[i][2]; y <= range[i][3]; ++y)
      for (int x = range[i][0]; x <= range[i][1]; ++x) items[std::size_t(fill[std::size_t(y) * nx + x]++)] = int(i);
  for (int y = 0; y < ny; ++y)
    for (int x = 0; x < nx; ++x) {
      const std::size_t c = std::size_t(y) * nx + x;
      for (int u = start[c]; u < start[c + 1]; ++u)
        for (int v = u + 1; v < start[c + 1]; ++v) {
          const int i = items[std::size_t(u)], j = items[std::size_t(v)];
          const Box2 &a = boxes[std::size_t(i)], &b = boxes[std::size_t(j)];
          if (a.hi.x < b.lo.x || b.hi.x < a.lo.x || a.hi.y < b.lo.y || b.hi.y < a.lo.y) continue;
          if (std::max(range[std::size_t(i)][0], range[std::size_t(j)][0]) != x ||
              std::max(range[std::size_t(i)][2], range[std::size_t(j)][2]) != y)
            continue;
          f(std::min(i, j), std::max(i, j));
        }
    }
}

// The certificate's steps over one input, in order; each step that finds the input outside
// what the certificate covers returns false (the exact path then takes it).
class SplitCdt {
 public:
  explicit SplitCdt(const CdtInput& input) : input_(input), at_(input.points.size() * 2) {
    out_.method = CdtMethod::Split;
  }

  std::optional<CdtResult> run() {
    addVertices();
    addSegments();
    if (!findCrossings()) return std::nullopt;
    encloseCrossings();
    if (!orderCrossings() || !roundCrossings()) return std::nullopt;
    if (!triangulate() || !hullHoldsInputPointsOnly() || !crossingTrianglesStayPositive()) return std::nullopt;
    floodParity();
    return collect();
  }

 private:
  struct Piece {
    int a, b;
    std::uint32_t tag;
  };

  // Vertices: one per distinct input position, in order of first appearance.
  void addVertices() {
    out_.pointVertex.reserve(input_.points.size());
    for (std::size_t i = 0; i < input_.points.size(); ++i) {
      const auto [v, fresh] = at_.tryEmplace(keyOf(input_.points[i]), int(out_.vertices.size()));
      if (fresh) {
        out_.vertices.push_back(input_.points[i]);
        out_.sourcePoint.push_back(int(i));
      }
      out_.pointVertex.push_back(*v);
    }
    nInput_ = int(out_.vertices.size());
  }

  // Segments: one per distinct pair of end vertices; a constraint given twice toggles its
  // tags twice (the exact path's parity counts each input constraint).
  void addSegments() {
    segOf_.assign(input_.constraints.size(), -1);
    FlatMap<std::uint64_t, int> byEnds(input_.constraints.size());
    for (std::size_t c = 0; c < input_.constraints.size(); ++c) {
      const int a = out_.pointVertex[std::size_t(input_.constraints[c].first)];
      const int b = out_.pointVertex[std::size_t(input_.constraints[c].second)];
      if (a == b) continue;
      const auto [s, fresh] = byEnds.tryEmplace(pairKey(a, b), int(segs_.size()));
      if (fresh) segs_.push_back({std::min(a, b), std::max(a, b), 0, {}});
      segs_[std::size_t(*s)].tag ^= input_.tags.empty() ? 0u : input_.tags[c];
      segOf_[c] = *s;
    }
  }

  // Crossings: exact orientations of input points decide which pairs cross; anything but a
  // proper crossing or a shared end point is left to the exact path.
  bool findCrossings() {
    std::vector<Box2> boxes(segs_.size());
    for (std::size_t s = 0; s < segs_.size(); ++s)
      boxes[s].extend(out_.vertices[std::size_t(segs_[s].a)]), boxes[s].extend(out_.vertices[std::size_t(segs_[s].b)]);
    bool touch = false;
    forOverlappingBoxes(boxes, [&](int i, int j) {
      if (touch) return;
      const Segment &si = segs_[std::size_t(i)], &sj = segs_[std::size_t(j)];
      const bool share = si.a == sj.a || si.a == sj.b || si.b == sj.a || si.b == sj.b;
      const auto& v = out_.vertices;
      switch (contact(v[std::size_t(si.a)], v[std::size_t(si.b)], v[std::size_t(sj.a)], v[std::size_t(sj.b)], share)) {
        case Contact::None: break;
        case Contact::Touch: touch = true; break;
        case Contact::Cross: crossings_.push_back({i, j, I(0), I(0)}); break;
      }
    });
    return !touch;
  }

  std::pair<const Vec2&, const Vec2&> ends(int s) const {
    return {out_.vertices[std::size_t(segs_[std::size_t(s)].a)], out_.vertices[std::size_t(segs_[std::size_t(s)].b)]};
  }
  static int otherOf(const Crossing& c, int s) { return c.s1 == s ? c.s2 : c.s1; }

  // Enclosures of each crossing's parameter along both segments and of its point.
  void encloseCrossings() {
    param_.resize(crossings_.size());
    CGAL::Protect_FPU_rounding<true> upward;
    for (std::size_t k = 0; k < crossings_.size(); ++k) {
      Crossing& c = crossings_[k];
      const auto [p, q] = ends(c.s1);
      const auto [r, w] = ends(c.s2);
      param_[k][0] = crossingParameter<I>(p, q, r, w);
      param_[k][1] = crossingParameter<I>(r, w, p, q);
      c.x = I(p.x) + param_[k][0] * (I(q.x) - I(p.x));
      c.y = I(p.y) + param_[k][0] * (I(q.y) - I(p.y));
    }
  }
  Q exactParam(int k, int s) const {
    const Crossing& c = crossings_[std::size_t(k)];
    const auto [p, q] = ends(s);
    const auto [r, w] = ends(otherOf(c, s));
    return crossingParameter<Q>(p, q, r, w);
  }
  std::array<Q, 2> exactPoint(int k) const {
    const Crossing& c = crossings_[std::size_t(k)];
    const auto [p, q] = ends(c.s1);
    const Q t = exactParam(k, c.s1);
    return {Q(p.x) + t * (Q(q.x) - Q(p.x)), Q(p.y) + t * (Q(q.y) - Q(p.y))};
  }

  // Order the crossings along each segment; two at the same place (three constraints through
  // one point) go to the exact path.
  bool orderCrossings() {
    for (std::size_t k = 0; k < crossings_.size(); ++k) {
      segs_[std::size_t(crossings_[k].s1)].crossings.push_back(int(k));
      segs_[std::size_t(crossings_[k].s2)].crossings.push_back(int(k));
    }
    bool tie = false;
    for (std::size_t s = 0; s < segs_.size(); ++s) {
      auto& list = segs_[s].crossings;
      if (list.size() < 2) continue;
      auto along = [&](int k) { return param_[std::size_t(k)][crossings_[std::size_t(k)].s1 == int(s) ? 0 : 1]; };
      std::sort(list.begin(), list.end(), [&](int u, int v) {
        if (u == v) return false;  // (a sort may compare an element with itself: not a tie)
        const I tu = along(u), tv = along(v);
        if (tu.sup() < tv.inf()) return true;
        if (tv.sup() < tu.inf()) return false;
        const Q eu = exactParam(u, int(s)), ev = exactParam(v, int(s));
        if (eu == ev) tie = true;
        return eu < ev;
      });
    }
    return !tie;
  }

  // Round each crossing (the middle of its enclosure, or the exact point where the enclosure
  // is wider than a few units of round-off); one that lands on another vertex goes to the
  // exact path.
  bool roundCrossings() {
    for (std::size_t k = 0; k < crossings_.size(); ++k) {
      Crossing& c = crossings_[k];
      const auto [p, q] = ends(c.s1);
      const double scale = std::max({std::abs(p.x), std::abs(p.y), std::abs(q.x), std::abs(q.y)});
      // A few units of round-off wide; wider (nearly parallel segments) goes exact.
      auto tight = [&](const I& v) {
        return std::isfinite(v.inf()) && std::isfinite(v.sup()) && v.sup() - v.inf() <= 0x1p-50 * scale;
      };
      Vec2 rounded;
      if (tight(c.x) && tight(c.y)) {
        rounded = Vec2(0.5 * c.x.inf() + 0.5 * c.x.sup(), 0.5 * c.y.inf() + 0.5 * c.y.sup());
      } else {
        const auto e = exactPoint(int(k));
        c.x = I(CGAL::to_interval(e[0]));
        c.y = I(CGAL::to_interval(e[1]));
        rounded = Vec2(CGAL::to_double(e[0]), CGAL::to_double(e[1]));
      }
      if (!at_.tryEmplace(keyOf(rounded), int(out_.vertices.size())).second) return false;
      out_.vertices.push_back(rounded);
      out_.sourcePoint.push_back(-1);
    }
    return true;
  }

  // The CDT of the rounded points with the split constraints; every piece must be an edge
  // (a vertex lying on one splits it silently), its tag then set on both sides.
  bool triangulate() {
    std::vector<std::pair<Point, int>> pts;
    pts.reserve(out_.vertices.size());
    for (std::size_t v = 0; v < out_.vertices.size(); ++v)
      pts.emplace_back(Point(out_.vertices[v].x, out_.vertices[v].y), int(v));
    cdt_.insert(pts.begin(), pts.end());
    if (cdt_.dimension() != 2 || cdt_.number_of_vertices() != out_.vertices.size()) return false;
    handle_.resize(out_.vertices.size());
    for (auto v = cdt_.finite_vertices_begin(); v != cdt_.finite_vertices_end(); ++v) handle_[std::size_t(v->info())] = v;
    std::vector<Piece> pieces;
    if (!insertPieces(pieces)) return false;
    for (const Piece& p : pieces) {
      Cdt::Face_handle f;
      int i = 0;
      if (!cdt_.is_edge(handle_[std::size_t(p.a)], handle_[std::size_t(p.b)], f, i)) return false;
      f->info().tag[std::size_t(i)] = p.tag;
      const Cdt::Face_handle g = f->neighbor(i);
      g->info().tag[std::size_t(cdt_.mirror_index(f, i))] = p.tag;
    }
    return true;
  }
  bool insertPieces(std::vector<Piece>& pieces) {
    pieces.reserve(segs_.size() + 2 * crossings_.size());
    try {
      for (const Segment& s : segs_) {
        int prev = s.a;
        // Crossings in order from a to b, then b.
        for (std::size_t i = 0; i <= s.crossings.size(); ++i) {
          const int next = i < s.crossings.size() ? nInput_ + s.crossings[i] : s.b;
          cdt_.insert_constraint(handle_[std::size_t(prev)], handle_[std::size_t(next)]);
          pieces.push_back({prev, next, s.tag});
          prev = next;
        }
      }
    } catch (const Cdt::Intersection_of_constraints_exception&) {
      return false;  // two pieces cross or overlap once rounded
    }
    return true;
  }

  // (1) The hull holds input points only.
  bool hullHoldsInputPointsOnly() const {
    auto v = cdt_.incident_vertices(cdt_.infinite_vertex()), done = v;
    do {
      if (v->info() >= nInput_) return false;
    } while (++v != done);
    return true;
  }

  // (2) Triangles with a crossing corner stay counter-clockwise with the exact crossings:
  // decided by the enclosures where they can, else exactly.
  bool crossingTrianglesStayPositive() const {
    std::vector<Cdt::Face_handle> undecided;
    {
      CGAL::Protect_FPU_rounding<true> upward;
      for (auto f = cdt_.finite_faces_begin(); f != cdt_.finite_faces_end(); ++f) {
        const int a = f->vertex(0)->info(), b = f->vertex(1)->info(), c = f->vertex(2)->info();
        if (a < nInput_ && b < nInput_ && c < nInput_) continue;
        auto coord = [&](int v, int axis) {
          if (v < nInput_) return I(axis == 0 ? out_.vertices[std::size_t(v)].x : out_.vertices[std::size_t(v)].y);
          const Crossing& k = crossings_[std::size_t(v - nInput_)];
          return axis == 0 ? k.x : k.y;
        };
        const I det = (coord(b, 0) - coord(a, 0)) * (coord(c, 1) - coord(a, 1)) -
                      (coord(b, 1) - coord(a, 1)) * (coord(c, 0) - coord(a, 0));
        if (!(det.inf() > 0)) undecided.push_back(f);
      }
    }
    for (const auto& f : undecided) {
      auto exact = [&](int v) {
        if (v < nInput_) return std::array<Q, 2>{Q(out_.vertices[std::size_t(v)].x), Q(out_.vertices[std::size_t(v)].y)};
        return exactPoint(v - nInput_);
      };
      const auto a = exact(f->vertex(0)->info()), b = exact(f->vertex(1)->info()), c = exact(f->vertex(2)->info());
      if (!((b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0]) > 0)) return false;
    }
    return true;
  }

  // Parity flood from the outside: crossing a piece toggles its constraint's tags.
  void floodParity() {
    std::vector<Cdt::Face_handle> queue;
    queue.reserve(cdt_.number_of_faces() + 16);
    for (auto f = cdt_.all_faces_begin(); f != cdt_.all_faces_end(); ++f)
      if (cdt_.is_infinite(f)) {
        f->info().parity = 0;
        f->info().seen = true;
        queue.push_back(f);
      }
    for (std::size_t head = 0; head < queue.size(); ++head) {
      const Cdt::Face_handle f = queue[head];
      for (int i = 0; i < 3; ++i) {
        const Cdt::Face_handle g = f->neighbor(i);
        if (g->info().seen) continue;
        g->info().parity = f->info().parity ^ f->info().tag[std::size_t(i)];
        g->info().seen = true;
        queue.push_back(g);
      }
    }
  }

  CdtResult collect() {
    out_.triangles.reserve(cdt_.number_of_faces());
    out_.parity.reserve(cdt_.number_of_faces());
    for (auto f = cdt_.finite_faces_begin(); f != cdt_.finite_faces_end(); ++f) {
      out_.triangles.push_back({f->vertex(0)->info(), f->vertex(1)->info(), f->vertex(2)->info()});
      out_.parity.push_back(f->info().parity);
    }
    out_.intact.reserve(input_.constraints.size());
    for (std::size_t c = 0; c < input_.constraints.size(); ++c)
      out_.intact.push_back(segOf_[c] < 0 || segs_[std::size_t(segOf_[c])].crossings.empty());
    return std::move(out_);
  }

  const CdtInput& input_;
  CdtResult out_;
  FlatMap<PointKey, int> at_;  // vertex of each position (input points, then crossings)
  int nInput_ = 0;             // vertices below this are input points; crossing k is nInput_ + k
  std::vector<Segment> segs_;
  std::vector<int> segOf_;  // segment of each input constraint (-1: both ends one vertex)
  std::vector<Crossing> crossings_;
  std::vector<std::array<I, 2>> param_;  // each crossing's parameter along s1, along s2
  Cdt cdt_;
  std::vector<Cdt::Vertex_handle> handle_;
};

}  // namespace

std::optional<CdtResult> splitConstrainedDelaunay(const CdtInput& input) { return SplitCdt(input).run(); }

}  // namespace jz::geom2

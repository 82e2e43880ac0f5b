#include "geom2/boolean.h"

#include <CGAL/Boolean_set_operations_2.h>
#include <CGAL/Exact_predicates_exact_constructions_kernel.h>
#include <CGAL/Polygon_2.h>
#include <CGAL/Polygon_set_2.h>
#include <CGAL/Polygon_with_holes_2.h>

#include <algorithm>
#include <cmath>
#include <iterator>
#include <memory>
#include <numeric>

#include "core/deep_stack.h"
#include "core/error.h"

namespace jz::geom2 {

namespace {

using K = CGAL::Exact_predicates_exact_constructions_kernel;
using CPolygon = CGAL::Polygon_2<K>;
using CPolygonWithHoles = CGAL::Polygon_with_holes_2<K>;
using CPolygonSet = CGAL::Polygon_set_2<K>;

using Traits = CPolygonSet::Traits_2;

[[noreturn]] void refuseInvalid(const Loop& loop, const char* what) {
  const Vec2 at = loop.empty() ? Vec2(0) : loop.front();
  throw Error(ErrorCode::InvalidArgument,
              std::string("outline through (") + std::to_string(at.x) + ", " + std::to_string(at.y) + ") " + what +
                  ": it cannot be combined exactly (outlines that touch or nearly touch themselves or each "
                  "other; move them apart)");
}

// CGAL's Boolean operations require valid input (General_polygon_set_2's is_valid_unknown_polygon,
// a precondition compiled out under NDEBUG): a loop that is not simple in exact arithmetic,
// a hole that crosses its outer boundary, made undefined behaviour inside the sweep
// (fuzz_svg_path: a null Multiset node). Each loop is checked exactly here before CGAL sees it:
// relatively simple (it may touch itself at a vertex, as CGAL's own results do), then oriented.
CPolygon toCgal(const Loop& loop, bool wantCcw) {
  CPolygon p;
  for (const Vec2& v : loop) {
    if (!inExactRange(v))
      throw Error(ErrorCode::InvalidArgument, "outline through (" + std::to_string(v.x) + ", " + std::to_string(v.y) +
                                                  ") lies too far out to be combined exactly (" + kExactRangeText + ")");
    p.push_back(K::Point_2(v.x, v.y));
  }
  const Traits traits;
  if (p.size() < 3 || !CGAL::is_relatively_simple_polygon(p, traits)) refuseInvalid(loop, "crosses itself");
  // The exact signed area: orientation() presumes a strictly simple polygon.
  const CGAL::Sign o = CGAL::sign(p.area());
  if (o == CGAL::ZERO) refuseInvalid(loop, "encloses no area");
  if ((o == CGAL::POSITIVE) != wantCcw) p.reverse_orientation();
  return p;
}

CPolygonWithHoles toCgal(const Polygon& poly) {
  CPolygonWithHoles p(toCgal(poly.outer, true));
  for (const Loop& h : poly.holes) p.add_hole(toCgal(h, false));
  // Holes inside the outer loop and apart from it and each other (touching at vertices is allowed).
  if (!poly.holes.empty() && !CGAL::is_valid_polygon_with_holes(p, Traits()))
    refuseInvalid(poly.outer, "has holes that cross it or each other");
  return p;
}

/// Rounds an exact loop back to doubles, drops vertices that coincide after rounding and
/// vertices that become exactly collinear with their neighbours.
Loop fromCgal(const CPolygon& p, bool wantCcw) {
  Loop loop;
  loop.reserve(p.size());
  for (auto it = p.vertices_begin(); it != p.vertices_end(); ++it) {
    const Vec2 v(CGAL::to_double(it->x()), CGAL::to_double(it->y()));
    if (!loop.empty() && loop.back() == v) continue;
    loop.push_back(v);
  }
  while (loop.size() > 1 && loop.front() == loop.back()) loop.pop_back();
  // Remove exact collinear (zero-area) vertices, which CGAL keeps where an input vertex lies on
  // another loop's edge.
  bool changed = true;
  while (changed && loop.size() > 3) {
    changed = false;
    for (std::size_t i = 0; i < loop.size() && loop.size() > 3; ++i) {
      const Vec2& a = loop[(i + loop.size() - 1) % loop.size()];
      const Vec2& b = loop[i];
      const Vec2& c = loop[(i + 1) % loop.size()];
      if (cross2(b - a, c - b) == 0.0 && glm::dot(b - a, c - b) > 0) {
        loop.erase(loop.begin() + std::ptrdiff_t(i));
        changed = true;
      }
    }
  }
  if ((signedArea(loop) > 0) != wantCcw) std::reverse(loop.begin(), loop.end());
  return loop;
}

Polygon fromCgal(const CPolygonWithHoles& p) {
  Polygon out;
  JZ_ASSERT(!p.is_unbounded(), "union produced an unbounded face");
  out.outer = fromCgal(p.outer_boundary(), true);
  for (auto h = p.holes_begin(); h != p.holes_end(); ++h) out.holes.push_back(fromCgal(*h, false));
  return out;
}

PolygonSet fromCgal(const CPolygonSet& set) {
  std::vector<CPolygonWithHoles> pwh;
  set.polygons_with_holes(std::back_inserter(pwh));
  PolygonSet out;
  out.reserve(pwh.size());
  for (const auto& p : pwh) out.push_back(fromCgal(p));
  return out;
}

int sign(double v) { return v > 0 ? 1 : (v < 0 ? -1 : 0); }

/// Closed segments ab and cd share a point (touching counts).
bool segmentsMeet(const Vec2& a, const Vec2& b, const Vec2& c, const Vec2& d) {
  const int o1 = sign(cross2(b - a, c - a)), o2 = sign(cross2(b - a, d - a));
  const int o3 = sign(cross2(d - c, a - c)), o4 = sign(cross2(d - c, b - c));
  if (o1 != o2 && o3 != o4) return true;
  auto on = [](const Vec2& p, const Vec2& q, const Vec2& r) {  // r on pq, given collinear
    return std::min(p.x, q.x) <= r.x && r.x <= std::max(p.x, q.x) && std::min(p.y, q.y) <= r.y &&
           r.y <= std::max(p.y, q.y);
  };
  return (o1 == 0 && on(a, b, c)) || (o2 == 0 && on(a, b, d)) || (o3 == 0 && on(c, d, a)) ||
         (o4 == 0 && on(c, d, b));
}

/// True if the regions of two outer loops overlap or touch: an edge of one meets an edge of the
/// other, or one lies inside the other. Edges are pruned by the other loop's box.
bool loopsMeet(const Loop& p, const Box2& bp, const Loop& q, const Box2& bq) {
  const Box2 both{glm::max(bp.lo, bq.lo), glm::min(bp.hi, bq.hi)};
  auto inBox = [&](const Vec2& a, const Vec2& b) {
    return std::max(a.x, b.x) >= both.lo.x && std::min(a.x, b.x) <= both.hi.x &&
           std::max(a.y, b.y) >= both.lo.y && std::min(a.y, b.y) <= both.hi.y;
  };
  std::vector<std::size_t> qe;
  for (std::size_t j = 0; j < q.size(); ++j)
    if (inBox(q[j], q[(j + 1) % q.size()])) qe.push_back(j);
  for (std::size_t i = 0; i < p.size(); ++i) {
    const Vec2 &a = p[i], &b = p[(i + 1) % p.size()];
    if (!inBox(a, b)) continue;
    for (std::size_t j : qe)
      if (segmentsMeet(a, b, q[j], q[(j + 1) % q.size()])) return true;
  }
  return contains(q, p[0]) || contains(p, q[0]);
}

/// Calls pair(j, i) for every two boxes that overlap (a sweep in x), until it returns true.
template <class Pair>
void forEachOverlappingBoxPair(const std::vector<Box2>& boxes, Pair&& pair) {
  std::vector<std::size_t> order(boxes.size());
  std::iota(order.begin(), order.end(), 0);
  std::sort(order.begin(), order.end(),
            [&](std::size_t a, std::size_t b) { return boxes[a].lo.x < boxes[b].lo.x; });
  std::vector<std::size_t> active;
  for (std::size_t idx : order) {
    const Box2& b = boxes[idx];
    std::erase_if(active, [&](std::size_t j) { return boxes[j].hi.x < b.lo.x; });
    for (std::size_t j : active)
      if (boxes[j].lo.y <= b.hi.y && b.lo.y <= boxes[j].hi.y && pair(j, idx)) return;
    active.push_back(idx);
  }
}

/// Groups polygons whose regions overlap or touch (transitively): candidate pairs from a sweep
/// over the boxes in x, confirmed exactly, joined with union-find. Polygons alone in their group
/// need no CGAL work.
std::vector<std::vector<std::size_t>> overlapGroups(const PolygonSet& polys,
                                                    const std::vector<Box2>& boxes) {
  const std::size_t n = boxes.size();
  std::vector<std::size_t> parent(n);
  std::iota(parent.begin(), parent.end(), 0);
  auto find = [&](std::size_t i) {
    while (parent[i] != i) i = parent[i] = parent[parent[i]];
    return i;
  };
  forEachOverlappingBoxPair(boxes, [&](std::size_t j, std::size_t idx) {
    if (find(j) != find(idx) && loopsMeet(polys[j].outer, boxes[j], polys[idx].outer, boxes[idx]))
      parent[find(j)] = find(idx);
    return false;
  });
  std::vector<std::vector<std::size_t>> groups;
  std::vector<std::ptrdiff_t> groupOf(n, -1);
  for (std::size_t i = 0; i < n; ++i) {
    const std::size_t r = find(i);
    if (groupOf[r] < 0) {
      groupOf[r] = std::ptrdiff_t(groups.size());
      groups.emplace_back();
    }
    groups[std::size_t(groupOf[r])].push_back(i);
  }
  return groups;
}

Box2 boxOf(const Polygon& p) { return bounds(p.outer); }

}  // namespace

PolygonSet unionOfPolygons(const PolygonSet& polygons) {
  std::vector<Box2> boxes;
  boxes.reserve(polygons.size());
  for (const Polygon& p : polygons) boxes.push_back(boxOf(p));
  PolygonSet out;
  std::vector<std::vector<std::size_t>> joined;  // groups that meet: CGAL's work
  for (auto& group : overlapGroups(polygons, boxes)) {
    if (group.size() > 1) {
      joined.push_back(std::move(group));
      continue;
    }
    Polygon p = polygons[group[0]];
    if (signedArea(p.outer) < 0) std::reverse(p.outer.begin(), p.outer.end());
    for (Loop& h : p.holes)
      if (signedArea(h) > 0) std::reverse(h.begin(), h.end());
    out.push_back(std::move(p));
  }
  if (joined.empty()) return out;  // no CGAL, no deep stack (most patterns' motifs)
  // On the deep stack (core/deep_stack.h): CGAL walks the faces of its arrangement recursively.
  runOnDeepStack([&] {
    for (const auto& group : joined) {
      std::vector<CPolygonWithHoles> in;
      in.reserve(group.size());
      bool pinched = false;
      for (std::size_t i : group) {
        in.push_back(toCgal(polygons[i]));
        pinched = pinched || touchesItself(polygons[i]);
      }
      std::vector<CPolygonWithHoles> res;
      // A pinch (touchesItself) is allowed by the exact checks in toCgal, and the loops'
      // vertices are the exact points CGAL gets, so equal doubles are the only way to touch
      // at a vertex. CGAL's join first merges each boundary's consecutive segments into x-monotone
      // polylines (faster), but a polygon that touches itself at a vertex may then have that
      // vertex inside one polyline and at the end of another, which its sweep does not expect:
      // it read freed curves (fuzz_svg: an even-odd path's region, pinched at a vertex, joined
      // with a rectangle). Such groups are joined segment by segment, as the other operations are.
      if (pinched)
        CGAL::join(in.begin(), in.end(), std::back_inserter(res), CGAL::Tag_false());
      else
        CGAL::join(in.begin(), in.end(), std::back_inserter(res));
      for (const auto& p : res) out.push_back(fromCgal(p));
    }
  });
  return out;
}

std::optional<std::pair<std::size_t, std::size_t>> firstLoopsThatMeet(
    const std::vector<Loop>& loops, const std::function<bool(std::size_t, std::size_t)>& keep) {
  std::vector<Box2> boxes;
  boxes.reserve(loops.size());
  for (const Loop& l : loops) boxes.push_back(bounds(l));
  std::optional<std::pair<std::size_t, std::size_t>> met;
  forEachOverlappingBoxPair(boxes, [&](std::size_t j, std::size_t i) {
    const auto pair = std::minmax(i, j);
    if (keep && !keep(pair.first, pair.second)) return false;
    if (!loopsMeet(loops[j], boxes[j], loops[i], boxes[i])) return false;
    met = pair;
    return true;
  });
  return met;
}

std::optional<std::pair<std::size_t, std::size_t>> firstLoopsThatMeet(const std::vector<Loop>& loops) {
  return firstLoopsThatMeet(loops, {});
}

PolygonSet unionOfLoops(const std::vector<Loop>& loops) {
  PolygonSet polys;
  polys.reserve(loops.size());
  for (const Loop& l : loops) polys.push_back(Polygon{l, {}});
  return unionOfPolygons(polys);
}

static PolygonSet intersectionOfHere(const PolygonSet& a, const PolygonSet& b) {
  CPolygonSet sa, sb;
  for (const Polygon& p : a) sa.join(toCgal(p));
  for (const Polygon& p : b) sb.join(toCgal(p));
  sa.intersection(sb);
  return fromCgal(sa);
}

static PolygonSet evenOddRegionHere(const std::vector<Loop>& loops) {
  // Exact polygon sets throughout: rounding between steps (the earlier fold of difference,
  // round, union) fed CGAL a rounded piece that crossed itself (fuzz_svg_path). Symmetric
  // difference is associative, so the loops are combined pairwise, as in a merge sort: each
  // sweep then handles two sets of similar size. Folding them in one at a time re-swept the
  // whole accumulated region per loop (k sweeps of up to all k loops' edges: 120 overlapping
  // subpaths took 27 s under ASan, fuzz_svg_path).
  if (loops.empty()) return {};
  // Held by pointer: an arrangement is copied, not moved, by its own constructors.
  std::vector<std::unique_ptr<CPolygonSet>> sets;
  sets.reserve(loops.size());
  for (const Loop& l : loops) sets.push_back(std::make_unique<CPolygonSet>(CPolygonWithHoles(toCgal(l, true))));
  while (sets.size() > 1) {
    std::vector<std::unique_ptr<CPolygonSet>> next;
    next.reserve((sets.size() + 1) / 2);
    for (std::size_t i = 0; i + 1 < sets.size(); i += 2) {
      sets[i]->symmetric_difference(*sets[i + 1]);
      next.push_back(std::move(sets[i]));
    }
    if (sets.size() % 2) next.push_back(std::move(sets.back()));
    sets = std::move(next);
  }
  return fromCgal(*sets.front());
}

static PolygonSet differenceOfHere(const PolygonSet& a, const PolygonSet& b) {
  CPolygonSet sa, sb;
  for (const Polygon& p : a) sa.join(toCgal(p));
  for (const Polygon& p : b) sb.join(toCgal(p));
  sa.difference(sb);
  return fromCgal(sa);
}

// These run on the deep stack (core/deep_stack.h) as the CGAL part of unionOfPolygons does.
PolygonSet intersectionOf(const PolygonSet& a, const PolygonSet& b) {
  return withDeepStack([&] { return intersectionOfHere(a, b); });
}
PolygonSet evenOddRegion(const std::vector<Loop>& loops) {
  return withDeepStack([&] { return evenOddRegionHere(loops); });
}
PolygonSet differenceOf(const PolygonSet& a, const PolygonSet& b) {
  return withDeepStack([&] { return differenceOfHere(a, b); });
}

}  // namespace jz::geom2

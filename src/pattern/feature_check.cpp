#include "pattern/feature_check.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numeric>

#include "geom2/predicates.h"

namespace jz::pattern {

namespace {

struct Edge {
  Vec2 a, b;
  std::uint32_t poly, loop, index, loopSize;
  double loX, hiX, loY, hiY;
};

}  // namespace

std::string ThinFeature::describe(double minFeature) const {
  char buf[256];
  switch (kind) {
    case Kind::Bridge:
      if (distance <= 1e-12) {
        std::snprintf(buf, sizeof buf,
                      "two cut pieces touch near (%.4g, %.4g): holes need a paper bridge of at "
                      "least the minimum feature size %.4g between them",
                      p.x, p.y, minFeature);
        break;
      }
      std::snprintf(buf, sizeof buf,
                    "two cut pieces come within %.4g of each other near (%.4g, %.4g): the paper "
                    "bridge between them is thinner than the minimum feature size %.4g",
                    distance, 0.5 * (p.x + q.x), 0.5 * (p.y + q.y), minFeature);
      break;
    case Kind::Neck:
      if (distance <= 1e-12) {
        std::snprintf(buf, sizeof buf,
                      "two cut pieces touch near (%.4g, %.4g) and merge there: holes need a "
                      "paper bridge of at least the minimum feature size %.4g between them",
                      p.x, p.y, minFeature);
        break;
      }
      std::snprintf(buf, sizeof buf,
                    "a piece narrows to %.4g near (%.4g, %.4g), a sliver thinner than the "
                    "minimum feature size %.4g",
                    distance, 0.5 * (p.x + q.x), 0.5 * (p.y + q.y), minFeature);
      break;
    case Kind::Graze:
      std::snprintf(buf, sizeof buf,
                    "two cut boundaries meet at a grazing angle of %.3g degrees near (%.4g, %.4g), "
                    "leaving a paper sliver (at least %.3g degrees needed)",
                    distance, p.x, p.y, kMinPaperAngleDeg);
      break;
    case Kind::Shard:
      std::snprintf(buf, sizeof buf,
                    "a cut piece of area %.3g near (%.4g, %.4g) is smaller than the minimum "
                    "feature size %.4g allows",
                    distance, p.x, p.y, minFeature);
      break;
  }
  return buf;
}

std::optional<ThinFeature> findThinFeature(const geom2::PolygonSet& set, double minFeature) {
  const double shardArea = 0.25 * minFeature * minFeature;
  std::vector<Edge> edges;
  std::vector<std::vector<const geom2::Loop*>> loops(set.size());
  double scale = 0;
  for (std::uint32_t pi = 0; pi < set.size(); ++pi) {
    const geom2::Polygon& poly = set[pi];
    if (geom2::area(poly) < shardArea && !poly.outer.empty())
      return ThinFeature{ThinFeature::Kind::Shard, poly.outer[0], poly.outer[0], geom2::area(poly)};
    loops[pi].push_back(&poly.outer);
    for (const geom2::Loop& h : poly.holes) loops[pi].push_back(&h);
    for (std::uint32_t li = 0; li < loops[pi].size(); ++li) {
      const geom2::Loop& l = *loops[pi][li];
      const auto n = std::uint32_t(l.size());
      for (std::uint32_t i = 0; i < n; ++i) {
        const Vec2 &a = l[i], &b = l[(i + 1) % n];
        edges.push_back({a, b, pi, li, i, n, std::min(a.x, b.x), std::max(a.x, b.x),
                         std::min(a.y, b.y), std::max(a.y, b.y)});
        scale = std::max({scale, std::abs(a.x), std::abs(a.y)});
      }
    }
  }
  const double eps = 1e-9 * std::max(scale, minFeature);
  // Double-normal test (see the header): is u = (q - p)/|q - p| within the normal cone of the
  // boundary at p, widened by kSlack? p interior to edge e: u perpendicular to e. p at a vertex:
  // u between the normals of the two edges there. The slack absorbs the sampling of smooth
  // curves (the discrete boundary has no exact double normal where the smooth one has); it also
  // means a wedge sharper than about 3 degrees counts as a strip, which is what it is.
  // Discrete double-normal test (see the header): the pair (v, q), v a vertex and q its closest
  // point on a nearby edge f, is a double normal when u = (q − v)/|q − v| lies in the normal
  // cone of the boundary at v (between the normals of v's two edges) and −u in the normal cone
  // at q (perpendicular to f if q is inside f, between f's and its neighbour's normals if q is an
  // endpoint). A sampled smooth strip keeps such a pair near its narrowest cross-section (the
  // cones at vertices have the width of the turning angle there); straight-sided wedges have
  // none. kSlack only absorbs rounding.
  constexpr double kSlack = 1e-9;
  auto dirOf = [&](const Edge& e, std::uint32_t k) {
    const geom2::Loop& l = *loops[e.poly][e.loop];
    const Vec2 d = l[(k + 1) % e.loopSize] - l[k % e.loopSize];
    return d / glm::length(d);
  };
  // u in the cone at the vertex between edge k−1 (incoming) and edge k (outgoing) of e's loop.
  auto coneAtVertex = [&](const Edge& e, std::uint32_t k, const Vec2& u) {
    return glm::dot(u, dirOf(e, k + e.loopSize - 1)) >= -kSlack &&
           glm::dot(u, dirOf(e, k)) <= kSlack;
  };
  auto coneOnEdge = [&](const Edge& f, const Vec2& q, const Vec2& u) {
    if (glm::length(q - f.a) <= eps) return coneAtVertex(f, f.index, u);
    if (glm::length(q - f.b) <= eps) return coneAtVertex(f, f.index + 1, u);
    return std::abs(glm::dot(u, dirOf(f, f.index))) <= kSlack;
  };
  auto edgeAt = [&](const Edge& e, std::uint32_t k) {
    const geom2::Loop& l = *loops[e.poly][e.loop];
    return std::pair<Vec2, Vec2>(l[k % e.loopSize], l[(k + 1) % e.loopSize]);
  };
  // Vertex k of e's loop against edge f (same polygon); returns the distance if a double normal.
  auto doubleNormal = [&](const Edge& e, std::uint32_t k, const Vec2& v, const Edge& f,
                          Vec2& q) -> double {
    if (e.loop == f.loop) {
      const std::uint32_t n = e.loopSize, kk = k % n;
      if (f.index == kk || (f.index + 1) % n == kk) return -1;  // v is an endpoint of f
    }
    q = geom2::closestPointOnSegment(v, f.a, f.b);
    const double d = glm::length(q - v);
    if (d >= minFeature) return -1;
    if (d <= eps) return d;
    const Vec2 u = (q - v) / d;
    if (!coneAtVertex(e, k, u) || !coneOnEdge(f, q, -u)) return -1;
    // A true neck is a local minimum of the width: both neighbours of v are at least as far
    // from the other side (edges f-2..f+2). In a wedge the neighbour towards the apex is
    // nearer, which rejects the spurious double normals that sampling creates in sharp horns.
    const geom2::Loop& la = *loops[e.poly][e.loop];
    const std::uint32_t na = e.loopSize;
    for (std::uint32_t nb : {(k + na - 1) % na, (k + 1) % na}) {
      const Vec2& w = la[nb];
      for (std::uint32_t j = f.index + f.loopSize - 2; j <= f.index + f.loopSize + 2; ++j) {
        const auto [a, b] = edgeAt(f, j);
        if (geom2::pointSegmentDistance(w, a, b) < d - eps) return -1;
      }
    }
    return d;
  };

  std::vector<std::uint32_t> order(edges.size());
  std::iota(order.begin(), order.end(), 0u);
  std::sort(order.begin(), order.end(),
            [&](std::uint32_t x, std::uint32_t y) { return edges[x].loX < edges[y].loX; });
  std::optional<ThinFeature> best;
  std::vector<std::uint32_t> active;
  for (std::uint32_t idx : order) {
    const Edge& e = edges[idx];
    std::erase_if(active, [&](std::uint32_t j) { return edges[j].hiX + minFeature < e.loX; });
    for (std::uint32_t j : active) {
      const Edge& f = edges[j];
      if (f.loY > e.hiY + minFeature || e.loY > f.hiY + minFeature) continue;
      const bool samePoly = e.poly == f.poly;
      if (samePoly && e.loop == f.loop) {
        const std::uint32_t n = e.loopSize;
        if ((e.index + 1) % n == f.index || (f.index + 1) % n == e.index || e.index == f.index)
          continue;  // adjacent edges share a vertex
      }
      if (e.poly != f.poly) {
        Vec2 p, q;
        const double d = geom2::segmentSegmentDistance(e.a, e.b, f.a, f.b, p, q);
        if (d < minFeature && (!best || d < best->distance))
          best = ThinFeature{ThinFeature::Kind::Bridge, p, q, d};
        continue;
      }
      const std::pair<const Edge*, const Edge*> roles[2] = {{&e, &f}, {&f, &e}};
      for (const auto& [g, h] : roles) {
        for (std::uint32_t end = 0; end < 2; ++end) {
          const Vec2 v = end ? g->b : g->a;
          Vec2 q;
          const double d = doubleNormal(*g, g->index + end, v, *h, q);
          if (d >= 0 && (!best || d < best->distance))
            best = ThinFeature{ThinFeature::Kind::Neck, v, q, d};
        }
      }
    }
    active.push_back(idx);
  }
  if (best) return best;
  // Paper wedges at reflex vertices of the cut.
  for (const Edge& e : edges) {
    const Vec2 din = glm::normalize(e.a - (*loops[e.poly][e.loop])[(e.index + e.loopSize - 1) %
                                                                   e.loopSize]);
    const Vec2 dout = glm::normalize(e.b - e.a);
    const double turn = std::atan2(cross2(din, dout), glm::dot(din, dout));  // left turn > 0
    // Outer loops CCW, holes CW: the cut is on the left of every loop, the paper on the right,
    // so a right turn (turn < 0) is a paper wedge of angle pi + turn.
    const double paper = kPi + turn;
    if (paper < kMinPaperAngleDeg * kPi / 180.0)
      return ThinFeature{ThinFeature::Kind::Graze, e.a, e.a, paper * 180.0 / kPi};
  }
  return std::nullopt;
}

}  // namespace jz::pattern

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

namespace {

// The edges of a polygon set swept along x, each pair near enough tried for a bridge (two
// polygons) or a neck (a double normal within one polygon); then the paper wedges.
class ThinFeatureSearch {
 public:
  ThinFeatureSearch(const geom2::PolygonSet& set, double minFeature)
      : set_(set), minFeature_(minFeature), loops_(set.size()) {}

  std::optional<ThinFeature> run() {
    if (auto shard = collectEdges()) return shard;
    if (auto thin = sweep()) return thin;
    return graze();
  }

 private:
  // Every loop's edges; a polygon smaller than a shard is the answer at once.
  std::optional<ThinFeature> collectEdges() {
    const double shardArea = 0.25 * minFeature_ * minFeature_;
    double scale = 0;
    for (std::uint32_t pi = 0; pi < set_.size(); ++pi) {
      const geom2::Polygon& poly = set_[pi];
      if (geom2::area(poly) < shardArea && !poly.outer.empty())
        return ThinFeature{ThinFeature::Kind::Shard, poly.outer[0], poly.outer[0], geom2::area(poly)};
      loops_[pi].push_back(&poly.outer);
      for (const geom2::Loop& h : poly.holes) loops_[pi].push_back(&h);
      for (std::uint32_t li = 0; li < loops_[pi].size(); ++li) {
        const geom2::Loop& l = *loops_[pi][li];
        const auto n = std::uint32_t(l.size());
        for (std::uint32_t i = 0; i < n; ++i) {
          const Vec2 &a = l[i], &b = l[(i + 1) % n];
          edges_.push_back({a, b, pi, li, i, n, std::min(a.x, b.x), std::max(a.x, b.x),
                            std::min(a.y, b.y), std::max(a.y, b.y)});
          scale = std::max({scale, std::abs(a.x), std::abs(a.y)});
        }
      }
    }
    eps_ = 1e-9 * std::max(scale, minFeature_);
    return std::nullopt;
  }

  // Discrete double-normal test (see the header): the pair (v, q), v a vertex and q its closest
  // point on a nearby edge f, is a double normal when u = (q − v)/|q − v| lies in the normal
  // cone of the boundary at v (between the normals of v's two edges) and −u in the normal cone
  // at q (perpendicular to f if q is inside f, between f's and its neighbour's normals if q is an
  // endpoint). A sampled smooth strip keeps such a pair near its narrowest cross-section (the
  // cones at vertices have the width of the turning angle there); straight-sided wedges have
  // none. kSlack only absorbs rounding.
  static constexpr double kSlack = 1e-9;

  Vec2 dirOf(const Edge& e, std::uint32_t k) const {
    const geom2::Loop& l = *loops_[e.poly][e.loop];
    const Vec2 d = l[(k + 1) % e.loopSize] - l[k % e.loopSize];
    return d / glm::length(d);
  }
  // u in the cone at the vertex between edge k−1 (incoming) and edge k (outgoing) of e's loop.
  bool coneAtVertex(const Edge& e, std::uint32_t k, const Vec2& u) const {
    return glm::dot(u, dirOf(e, k + e.loopSize - 1)) >= -kSlack && glm::dot(u, dirOf(e, k)) <= kSlack;
  }
  bool coneOnEdge(const Edge& f, const Vec2& q, const Vec2& u) const {
    if (glm::length(q - f.a) <= eps_) return coneAtVertex(f, f.index, u);
    if (glm::length(q - f.b) <= eps_) return coneAtVertex(f, f.index + 1, u);
    return std::abs(glm::dot(u, dirOf(f, f.index))) <= kSlack;
  }
  std::pair<Vec2, Vec2> edgeAt(const Edge& e, std::uint32_t k) const {
    const geom2::Loop& l = *loops_[e.poly][e.loop];
    return {l[k % e.loopSize], l[(k + 1) % e.loopSize]};
  }

  // Vertex k of e's loop against edge f (same polygon); returns the distance if a double normal.
  double doubleNormal(const Edge& e, std::uint32_t k, const Vec2& v, const Edge& f, Vec2& q) const {
    if (e.loop == f.loop) {
      const std::uint32_t n = e.loopSize, kk = k % n;
      if (f.index == kk || (f.index + 1) % n == kk) return -1;  // v is an endpoint of f
    }
    q = geom2::closestPointOnSegment(v, f.a, f.b);
    const double d = glm::length(q - v);
    if (d >= minFeature_) return -1;
    if (d <= eps_) return d;
    const Vec2 u = (q - v) / d;
    if (!coneAtVertex(e, k, u) || !coneOnEdge(f, q, -u)) return -1;
    // A true neck is a local minimum of the width: both neighbours of v are at least as far
    // from the other side (edges f-2..f+2). In a wedge the neighbour towards the apex is
    // nearer, which rejects the spurious double normals that sampling creates in sharp horns.
    const geom2::Loop& la = *loops_[e.poly][e.loop];
    const std::uint32_t na = e.loopSize;
    for (std::uint32_t nb : {(k + na - 1) % na, (k + 1) % na}) {
      const Vec2& w = la[nb];
      for (std::uint32_t j = f.index + f.loopSize - 2; j <= f.index + f.loopSize + 2; ++j) {
        const auto [a, b] = edgeAt(f, j);
        if (geom2::pointSegmentDistance(w, a, b) < d - eps_) return -1;
      }
    }
    return d;
  }

  // The nearest bridge or neck over the pairs of edges within minFeature (a sweep along x).
  std::optional<ThinFeature> sweep() const {
    std::vector<std::uint32_t> order(edges_.size());
    std::iota(order.begin(), order.end(), 0u);
    std::sort(order.begin(), order.end(),
              [&](std::uint32_t x, std::uint32_t y) { return edges_[x].loX < edges_[y].loX; });
    std::optional<ThinFeature> best;
    std::vector<std::uint32_t> active;
    for (std::uint32_t idx : order) {
      const Edge& e = edges_[idx];
      std::erase_if(active, [&](std::uint32_t j) { return edges_[j].hiX + minFeature_ < e.loX; });
      for (std::uint32_t j : active) tryPair(e, edges_[j], best);
      active.push_back(idx);
    }
    return best;
  }
  void tryPair(const Edge& e, const Edge& f, std::optional<ThinFeature>& best) const {
    if (f.loY > e.hiY + minFeature_ || e.loY > f.hiY + minFeature_) return;
    if (e.poly == f.poly && e.loop == f.loop) {
      const std::uint32_t n = e.loopSize;
      if ((e.index + 1) % n == f.index || (f.index + 1) % n == e.index || e.index == f.index)
        return;  // adjacent edges share a vertex
    }
    if (e.poly != f.poly) {
      Vec2 p, q;
      const double d = geom2::segmentSegmentDistance(e.a, e.b, f.a, f.b, p, q);
      if (d < minFeature_ && (!best || d < best->distance)) best = ThinFeature{ThinFeature::Kind::Bridge, p, q, d};
      return;
    }
    const std::pair<const Edge*, const Edge*> roles[2] = {{&e, &f}, {&f, &e}};
    for (const auto& [g, h] : roles) {
      for (std::uint32_t end = 0; end < 2; ++end) {
        const Vec2 v = end ? g->b : g->a;
        Vec2 q;
        const double d = doubleNormal(*g, g->index + end, v, *h, q);
        if (d >= 0 && (!best || d < best->distance)) best = ThinFeature{ThinFeature::Kind::Neck, v, q, d};
      }
    }
  }

  // Paper wedges at reflex vertices of the cut.
  std::optional<ThinFeature> graze() const {
    for (const Edge& e : edges_) {
      const Vec2 din = glm::normalize(e.a - (*loops_[e.poly][e.loop])[(e.index + e.loopSize - 1) % e.loopSize]);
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

  const geom2::PolygonSet& set_;
  double minFeature_;
  double eps_ = 0;
  std::vector<Edge> edges_;
  std::vector<std::vector<const geom2::Loop*>> loops_;  // each polygon's outer loop, then its holes
};

}  // namespace

std::optional<ThinFeature> findThinFeature(const geom2::PolygonSet& set, double minFeature) {
  return ThinFeatureSearch(set, minFeature).run();
}

}  // namespace jz::pattern

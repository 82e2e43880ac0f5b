#include "geom2/polygon.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <numeric>
#include <vector>

namespace jz::geom2 {

double signedArea(const Loop& loop) {
  double a = 0;
  const std::size_t n = loop.size();
  for (std::size_t i = 0; i < n; ++i) a += cross2(loop[i], loop[(i + 1) % n]);
  return 0.5 * a;
}

double area(const Polygon& polygon) {
  double a = std::abs(signedArea(polygon.outer));
  for (const Loop& h : polygon.holes) a -= std::abs(signedArea(h));
  return a;
}

double area(const PolygonSet& set) {
  double a = 0;
  for (const Polygon& p : set) a += area(p);
  return a;
}

std::size_t loopCount(const PolygonSet& set) {
  std::size_t n = 0;
  for (const Polygon& p : set) n += 1 + p.holes.size();
  return n;
}

bool isSimple(const Loop& loop) {
  const std::size_t n = loop.size();
  if (n < 3) return false;
  const Box2 box = bounds(loop);
  const double scale = std::max(box.hi.x - box.lo.x, box.hi.y - box.lo.y);
  if (!(scale > 0)) return false;
  const double eps = 1e-14 * scale * scale;  // tolerance on cross products (area units)
  for (std::size_t i = 0; i < n; ++i)
    if (glm::length(loop[(i + 1) % n] - loop[i]) <= 1e-12 * scale) return false;
  // Only edges whose closed boxes overlap can meet (segmentsIntersect reports a crossing or an
  // end on the other segment, both inside its box): a sweep over the edges in x order tests
  // those pairs alone, O(n log n) for the loops patterns make instead of all n^2 / 2 pairs
  // (this test runs on every motif and composed outline; all pairs took most of fuzz_pattern's time).
  std::vector<std::uint32_t> order(n);
  std::iota(order.begin(), order.end(), 0u);
  auto lo = [&](std::size_t e) { return std::min(loop[e].x, loop[(e + 1) % n].x); };
  auto hi = [&](std::size_t e) { return std::max(loop[e].x, loop[(e + 1) % n].x); };
  std::sort(order.begin(), order.end(), [&](std::uint32_t a, std::uint32_t b) { return lo(a) < lo(b); });
  std::vector<std::uint32_t> active;
  for (std::uint32_t i : order) {
    const Vec2 &a = loop[i], &b = loop[(i + 1) % n];
    const double x0 = lo(i);
    std::erase_if(active, [&](std::uint32_t j) { return hi(j) < x0; });
    const double y0 = std::min(a.y, b.y), y1 = std::max(a.y, b.y);
    for (std::uint32_t j : active) {
      const std::size_t d = i > j ? i - j : j - i;
      if (d == 1 || d == n - 1) continue;  // adjacent edges share a vertex
      const Vec2 &c = loop[j], &e = loop[(j + 1) % n];
      if (std::max(c.y, e.y) < y0 || std::min(c.y, e.y) > y1) continue;
      if (segmentsIntersect(a, b, c, e, eps)) return false;
    }
    active.push_back(i);
  }
  return true;
}

bool touchesItself(const Polygon& polygon) {
  std::vector<Vec2> pts(polygon.outer.begin(), polygon.outer.end());
  for (const Loop& h : polygon.holes) pts.insert(pts.end(), h.begin(), h.end());
  std::sort(pts.begin(), pts.end(), [](const Vec2& a, const Vec2& b) { return a.x < b.x || (a.x == b.x && a.y < b.y); });
  return std::adjacent_find(pts.begin(), pts.end()) != pts.end();
}

bool contains(const Loop& loop, const Vec2& p) {
  bool inside = false;
  const std::size_t n = loop.size();
  for (std::size_t i = 0, j = n - 1; i < n; j = i++) {
    const Vec2 &a = loop[i], &b = loop[j];
    if ((a.y > p.y) != (b.y > p.y) && p.x < (b.x - a.x) * (p.y - a.y) / (b.y - a.y) + a.x)
      inside = !inside;
  }
  return inside;
}

bool contains(const Polygon& polygon, const Vec2& p) {
  if (!contains(polygon.outer, p)) return false;
  for (const Loop& h : polygon.holes)
    if (contains(h, p)) return false;
  return true;
}

bool contains(const PolygonSet& set, const Vec2& p) {
  for (const Polygon& poly : set)
    if (contains(poly, p)) return true;
  return false;
}

Box2 bounds(const Loop& loop) {
  Box2 b;
  for (const Vec2& p : loop) b.extend(p);
  return b;
}

Box2 bounds(const PolygonSet& set) {
  Box2 b;
  for (const Polygon& poly : set)
    for (const Vec2& p : poly.outer) b.extend(p);
  return b;
}

double radiusAboutOrigin(const PolygonSet& set) {
  double r = 0;
  for (const Polygon& poly : set)
    for (const Vec2& p : poly.outer) r = std::max(r, glm::length(p));
  return r;
}

PolygonSet transformed(const PolygonSet& set, double scale, double rotation,
                       const Vec2& translation) {
  PolygonSet out = set;
  auto map = [&](Loop& loop) {
    for (Vec2& p : loop) p = translation + scale * rotate2(p, rotation);
  };
  for (Polygon& poly : out) {
    map(poly.outer);
    for (Loop& h : poly.holes) map(h);
  }
  if (scale < 0) {  // a reflection flips orientation; restore the convention
    for (Polygon& poly : out) {
      std::reverse(poly.outer.begin(), poly.outer.end());
      for (Loop& h : poly.holes) std::reverse(h.begin(), h.end());
    }
  }
  return out;
}

PolygonSet mirroredX(const PolygonSet& set) {
  PolygonSet out = set;
  auto map = [](Loop& loop) {
    for (Vec2& p : loop) p.x = -p.x;
    std::reverse(loop.begin(), loop.end());
  };
  for (Polygon& poly : out) {
    map(poly.outer);
    for (Loop& h : poly.holes) map(h);
  }
  return out;
}

}  // namespace jz::geom2

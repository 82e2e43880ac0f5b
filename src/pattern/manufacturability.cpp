#include "pattern/manufacturability.h"

#include <algorithm>
#include <cstdio>
#include <limits>

#include "core/number_text.h"
#include "geom2/predicates.h"

namespace jz::pattern {
namespace {

struct Edge {
  Vec2 a, b;
  std::size_t piece;
  double loX, hiX;
};

std::string fmt(double v) { return formatNumber(v, 4); }

std::string at(const Vec2& p) {
  char buf[96];
  std::snprintf(buf, sizeof buf, "(%.4g, %.4g)", p.x, p.y);
  return buf;
}

}  // namespace

ManufacturabilityReport checkManufacturability(const geom2::PolygonSet& cut, double minWidth) {
  ManufacturabilityReport r;
  r.minWidth = minWidth;
  // Islands: every hole of a cut piece is paper enclosed by the cut.
  for (std::size_t i = 0; i < cut.size(); ++i)
    for (const geom2::Loop& h : cut[i].holes) {
      const geom2::Box2 b = geom2::bounds(h);
      r.islands.push_back({i, 0.5 * (b.lo + b.hi), std::abs(geom2::signedArea(h))});
    }
  // Narrowest bridge: closest pair of boundary edges of two different pieces, by a sweep in x
  // whose window shrinks to the best distance found so far.
  std::vector<Edge> edges;
  for (std::size_t i = 0; i < cut.size(); ++i) {
    auto addLoop = [&](const geom2::Loop& l) {
      for (std::size_t k = 0; k < l.size(); ++k) {
        const Vec2& a = l[k];
        const Vec2& b = l[(k + 1) % l.size()];
        edges.push_back({a, b, i, std::min(a.x, b.x), std::max(a.x, b.x)});
      }
    };
    addLoop(cut[i].outer);
    for (const auto& h : cut[i].holes) addLoop(h);
  }
  std::sort(edges.begin(), edges.end(), [](const Edge& x, const Edge& y) { return x.loX < y.loX; });
  double best = std::numeric_limits<double>::max();
  // Seed the window with the distance between first vertices of neighbouring pieces.
  for (std::size_t i = 1; i < cut.size(); ++i) {
    const double d = glm::length(cut[i].outer[0] - cut[i - 1].outer[0]);
    if (d < best) best = d;
  }
  Bridge bridge;
  bool found = false;
  for (std::size_t i = 0; i < edges.size(); ++i) {
    const Edge& e = edges[i];
    for (std::size_t j = i + 1; j < edges.size() && edges[j].loX <= e.hiX + best; ++j) {
      const Edge& f = edges[j];
      if (f.piece == e.piece) continue;
      const double loY = std::min(e.a.y, e.b.y), hiY = std::max(e.a.y, e.b.y);
      const double floY = std::min(f.a.y, f.b.y), fhiY = std::max(f.a.y, f.b.y);
      if (floY > hiY + best || loY > fhiY + best) continue;
      Vec2 p(0), q(0);
      const double d = geom2::segmentSegmentDistance(e.a, e.b, f.a, f.b, p, q);
      if (d < best || (!found && d <= best)) {
        best = d;
        bridge = {p, q, d, std::min(e.piece, f.piece), std::max(e.piece, f.piece)};
        found = true;
      }
    }
  }
  if (found) r.narrowestBridge = bridge;
  // Thin cut pieces and pinched paper within a piece. Grazing wedges are left alone: sharp
  // paper points are part of the craft (saw teeth), and a drawn design has them on purpose.
  if (minWidth > 0)
    if (auto t = findThinFeature(cut, minWidth);
        t && t->kind != ThinFeature::Kind::Graze && t->kind != ThinFeature::Kind::Bridge)
      r.thin = t;  // bridges between pieces are measured above
  return r;
}

std::string ManufacturabilityReport::problems() const {
  std::string out;
  auto add = [&](const std::string& s) { out += (out.empty() ? "" : "; ") + s; };
  if (!islands.empty()) {
    const Island& i = islands.front();
    add("the paper falls apart: " + std::to_string(islands.size()) + " island" +
        (islands.size() > 1 ? "s" : "") + " of paper enclosed by the cut (the first of area " +
        fmt(i.area) + " around " + at(i.at) + ")");
  }
  if (narrowestBridge && narrowestBridge->width < minWidth) {
    const Bridge& b = *narrowestBridge;
    add(b.width <= 0 ? "two holes touch at " + at(b.p) + " (no paper bridge between them)"
                     : "the narrowest paper bridge is " + fmt(b.width) + " wide at " +
                           at(0.5 * (b.p + b.q)) + ", less than the minimum width " + fmt(minWidth));
  }
  if (thin) add(thin->describe(minWidth));
  return out;
}

std::string ManufacturabilityReport::summary() const {
  std::string s = onePiece() ? "paper stays one piece" : "paper falls apart (" + std::to_string(islands.size()) + " islands)";
  if (narrowestBridge)
    s += "; narrowest bridge " + fmt(narrowestBridge->width) + " at " +
         at(0.5 * (narrowestBridge->p + narrowestBridge->q));
  s += "; minimum width " + fmt(minWidth);
  return s;
}

}  // namespace jz::pattern

#include "trim/cut_pattern.h"

#include <algorithm>
#include <cstdint>
#include <set>
#include <sstream>

#include "core/error.h"
#include "geom2/cdt.h"
#include "geom2/predicates.h"
#include "geom2/triangle_locator.h"
#include "surface/face_replacement.h"

namespace jz::trim {
namespace {

using geom2::Loop;

template <typename F>
void forEachLoop(const geom2::PolygonSet& set, F&& f) {
  for (const auto& poly : set) {
    f(poly.outer);
    for (const auto& h : poly.holes) f(h);
  }
}

// Segments in a uniform grid, for "which edges come near this box" (the pattern's edges
// near a chart triangle, the chart border near a pattern edge).
class EdgeGrid {
 public:
  EdgeGrid(std::vector<std::pair<Vec2, Vec2>> edges, double pad) : edges_(std::move(edges)) {
    for (const auto& [a, b] : edges_) box_.extend(a), box_.extend(b);
    if (box_.empty()) return;
    box_.lo -= Vec2(pad), box_.hi += Vec2(pad);
    const Vec2 size = glm::max(box_.hi - box_.lo, Vec2(1e-300));
    const double cells = std::max(1.0, double(edges_.size()));
    const double side = std::sqrt(size.x * size.y / cells);
    nx_ = std::clamp(int(std::ceil(size.x / std::max(side, 1e-300))), 1, 1024);
    ny_ = std::clamp(int(std::ceil(size.y / std::max(side, 1e-300))), 1, 1024);
    cell_ = Vec2(size.x / nx_, size.y / ny_);
    cells_.assign(std::size_t(nx_) * ny_, {});
    for (std::size_t i = 0; i < edges_.size(); ++i) {
      geom2::Box2 eb;
      eb.extend(edges_[i].first), eb.extend(edges_[i].second);
      forCells(eb, pad, [&](std::vector<int>& c) { c.push_back(int(i)); });
    }
  }
  [[nodiscard]] const geom2::Box2& box() const { return box_; }
  // Calls f(edge index) for the edges in the cells that box (padded) overlaps; an edge may
  // come more than once.
  template <typename F>
  void query(const geom2::Box2& b, double pad, F&& f) const {
    if (cells_.empty()) return;
    forCellsConst(b, pad, [&](const std::vector<int>& c) {
      for (int e : c) f(e, edges_[std::size_t(e)]);
    });
  }

 private:
  template <typename F>
  void forCells(const geom2::Box2& b, double pad, F&& f) {
    int x0, x1, y0, y1;
    range(b, pad, x0, x1, y0, y1);
    for (int y = y0; y <= y1; ++y)
      for (int x = x0; x <= x1; ++x) f(cells_[std::size_t(y) * nx_ + x]);
  }
  template <typename F>
  void forCellsConst(const geom2::Box2& b, double pad, F&& f) const {
    int x0, x1, y0, y1;
    range(b, pad, x0, x1, y0, y1);
    for (int y = y0; y <= y1; ++y)
      for (int x = x0; x <= x1; ++x) f(cells_[std::size_t(y) * nx_ + x]);
  }
  void range(const geom2::Box2& b, double pad, int& x0, int& x1, int& y0, int& y1) const {
    // Clamped as doubles: a pattern far out (or not finite) must not reach the conversion
    // to int, undefined beyond its range.
    auto cell = [](double v, int n) { return v >= 0 ? (v < n - 1 ? int(v) : n - 1) : 0; };
    x0 = cell(std::floor((b.lo.x - pad - box_.lo.x) / cell_.x), nx_);
    x1 = cell(std::floor((b.hi.x + pad - box_.lo.x) / cell_.x), nx_);
    y0 = cell(std::floor((b.lo.y - pad - box_.lo.y) / cell_.y), ny_);
    y1 = cell(std::floor((b.hi.y + pad - box_.lo.y) / cell_.y), ny_);
  }
  std::vector<std::pair<Vec2, Vec2>> edges_;
  geom2::Box2 box_;
  int nx_ = 1, ny_ = 1;
  Vec2 cell_{1};
  std::vector<std::vector<int>> cells_;
};

}  // namespace

struct ChartFit::Impl {
  const param::Chart& chart;
  geom2::TriangleLocator locator;
  std::vector<std::pair<int, int>> border;
  geom2::Box2 chartBox;
  Impl(const param::Chart& c, std::vector<std::pair<int, int>> b)
      : chart(c), locator(c.uv, c.triangles), border(std::move(b)) {
    for (const Vec2& p : c.uv) chartBox.extend(p);
  }
};

ChartFit::ChartFit(const param::Chart& chart) : impl_(std::make_unique<Impl>(chart, chart.borderEdges())) {}
ChartFit::ChartFit(const param::Chart& chart, std::vector<std::pair<int, int>> border)
    : impl_(std::make_unique<Impl>(chart, std::move(border))) {}
ChartFit::~ChartFit() = default;

std::string patternFitProblem(const param::Chart& chart, const geom2::PolygonSet& pattern,
                              double clearance) {
  return ChartFit(chart).problem(pattern, clearance);
}

std::string ChartFit::problem(const geom2::PolygonSet& pattern, double clearance, double scale) const {
  const param::Chart& chart = impl_->chart;
  const auto& border = impl_->border;
  // A zero clearance still keeps the pattern off the border: touching it would split a
  // border edge and the patch would no longer weld to its neighbours. (The scaled chart's box
  // is this one's times scale, exactly: rounding is monotone.)
  const geom2::Box2& box = impl_->chartBox;
  clearance = std::max(clearance, 1e-9 * glm::length(box.hi * scale - box.lo * scale));
  std::ostringstream why;
  std::size_t outside = 0, crossing = 0, tooClose = 0;
  // The border edges near each pattern edge (its box padded by the clearance) from a grid:
  // every pair that can be within the clearance or cross is among them, so the counts are
  // those of all pairs, in time proportional to the pattern and the border.
  std::vector<std::pair<Vec2, Vec2>> borderSegments;
  borderSegments.reserve(border.size());
  for (const auto& [u, v] : border) borderSegments.emplace_back(chart.uv[u] * scale, chart.uv[v] * scale);
  const EdgeGrid borderGrid(borderSegments, 0.0);
  std::vector<std::size_t> seen(border.size(), std::size_t(-1));
  std::size_t edgeIndex = 0;
  forEachLoop(pattern, [&](const Loop& loop) {
    for (std::size_t i = 0; i < loop.size(); ++i, ++edgeIndex) {
      const Vec2 a = loop[i], b = loop[(i + 1) % loop.size()];
      // A tolerance of round-off size: a vertex on an interior chart edge must not fall
      // between its two triangles (outside the chart, 1e-12 of its diagonal is still within
      // the clearance below, so nothing outside passes).
      if (scale == 1 ? !impl_->locator.locate(a, 1e-12) : !impl_->locator.containsScaled(a, scale, 1e-12)) ++outside;
      const geom2::Box2 eb{glm::min(a, b), glm::max(a, b)};
      borderGrid.query(eb, clearance, [&](int e, const std::pair<Vec2, Vec2>& cd) {
        if (seen[std::size_t(e)] == edgeIndex) return;
        seen[std::size_t(e)] = edgeIndex;
        const Vec2 c = cd.first, d = cd.second;
        if (geom2::pointSegmentDistance(a, c, d) <= clearance) ++tooClose;
        if (std::max(c.x, d.x) < eb.lo.x || std::min(c.x, d.x) > eb.hi.x ||
            std::max(c.y, d.y) < eb.lo.y || std::min(c.y, d.y) > eb.hi.y)
          return;
        if (geom2::segmentsIntersect(a, b, c, d)) ++crossing;
      });
    }
  });
  if (outside == 0 && crossing == 0 && tooClose == 0) return {};
  // Refused: the closest approach for the message, over all pairs.
  double closest = std::numeric_limits<double>::max();
  forEachLoop(pattern, [&](const Loop& loop) {
    for (const Vec2& a : loop)
      for (const auto& [c, d] : borderSegments) closest = std::min(closest, geom2::pointSegmentDistance(a, c, d));
  });
  why << "the pattern leaves its surface region (" << outside << " vertices outside, "
      << crossing << " edges crossing the region border, " << tooClose
      << " vertices closer than the clearance " << clearance << " to it; closest " << closest
      << ")";
  return why.str();
}

namespace {

// Closed segment-triangle contact in 2D, inflated by eps: conservative, so a triangle the
// pattern touches is never missed (a spare one costs only its retriangulation).
bool segmentTouchesTriangle(const Vec2& a, const Vec2& b, const Vec2& t0, const Vec2& t1,
                            const Vec2& t2, double eps) {
  auto inside = [&](const Vec2& p) {
    const double d = cross2(t1 - t0, t2 - t0);
    if (d == 0) return false;
    const double w1 = cross2(p - t0, t2 - t0) / d, w2 = cross2(t1 - t0, p - t0) / d;
    return w1 >= 0 && w2 >= 0 && w1 + w2 <= 1;
  };
  if (inside(a) || inside(b)) return true;
  const std::array<Vec2, 3> t{t0, t1, t2};
  for (int k = 0; k < 3; ++k) {
    const Vec2 c = t[k], d = t[(k + 1) % 3];
    if (geom2::segmentsIntersect(a, b, c, d)) return true;
    if (geom2::pointSegmentDistance(a, c, d) <= eps || geom2::pointSegmentDistance(b, c, d) <= eps ||
        geom2::pointSegmentDistance(c, a, b) <= eps || geom2::pointSegmentDistance(d, a, b) <= eps)
      return true;
  }
  return false;
}

// The one or two chart triangles on each edge, in an open-addressing table (charts reach
// 100k triangles; a node per edge would cost more than the rest of the plan).
class EdgeTriangles {
 public:
  // Of the triangles t with use[t] (an edge with one of them only is taken for a border).
  EdgeTriangles(const std::vector<std::array<int, 3>>& triangles, const std::vector<char>& use, std::size_t used) {
    std::size_t capacity = 64;
    while (capacity < 4 * used) capacity *= 2;
    mask_ = capacity - 1;
    keys_.assign(capacity, kEmpty);
    tris_.assign(capacity, {-1, -1});
    for (std::size_t t = 0; t < triangles.size(); ++t)
      if (use[t])
        for (int k = 0; k < 3; ++k) {
          auto& two = tris_[slot(key(triangles[t][k], triangles[t][(k + 1) % 3]), true)];
          (two[0] < 0 ? two[0] : two[1]) = int(t);
        }
  }
  // The triangles on edge ab (the second -1 on the border). Precondition: ab is an edge.
  [[nodiscard]] const std::array<int, 2>& at(int a, int b) const { return tris_[slot(key(a, b), false)]; }
  template <typename F>
  void forEachBorderEdge(F&& f) const {
    for (std::size_t i = 0; i < keys_.size(); ++i)
      if (keys_[i] != kEmpty && tris_[i][1] < 0) f(int(keys_[i] >> 32), int(keys_[i] & 0xffffffffu));
  }

 private:
  static constexpr std::uint64_t kEmpty = ~std::uint64_t(0);
  static std::uint64_t key(int a, int b) {
    return (std::uint64_t(std::uint32_t(std::min(a, b))) << 32) | std::uint32_t(std::max(a, b));
  }
  std::size_t slot(std::uint64_t k, bool insert) {
    std::size_t i = std::size_t((k * 0x9E3779B97F4A7C15ull) >> 32) & mask_;
    while (keys_[i] != k) {
      if (keys_[i] == kEmpty) {
        if (insert) keys_[i] = k;
        break;
      }
      i = (i + 1) & mask_;
    }
    return i;
  }
  [[nodiscard]] std::size_t slot(std::uint64_t k, bool) const {
    std::size_t i = std::size_t((k * 0x9E3779B97F4A7C15ull) >> 32) & mask_;
    while (keys_[i] != k && keys_[i] != kEmpty) i = (i + 1) & mask_;
    return i;
  }
  std::vector<std::uint64_t> keys_;
  std::vector<std::array<int, 2>> tris_;
  std::size_t mask_ = 0;
};

double triangleArea3(const std::array<Vec3, 3>& p) {
  return 0.5 * glm::length(glm::cross(p[1] - p[0], p[2] - p[0]));
}

// Tags of the band CDT's constraints: band border edges (bit 0) and pattern edges (bit 1)
// bound the two domains; the band border is chart border or an edge shared with an untouched
// piece.
constexpr std::uint32_t kBorder = 1, kPattern = 2;

// Step 1, the band: per chart triangle, whether a pattern edge touches it (closed, inflated by
// a round-off eps).
std::vector<char> bandTriangles(const param::Chart& chart, const geom2::PolygonSet& pattern) {
  const std::size_t nTri = chart.triangles.size();
  geom2::Box2 chartBox;
  for (const Vec2& p : chart.uv) chartBox.extend(p);
  const double eps = 1e-9 * glm::length(chartBox.hi - chartBox.lo);
  std::vector<std::pair<Vec2, Vec2>> patternEdges;
  forEachLoop(pattern, [&](const Loop& loop) {
    for (std::size_t i = 0; i < loop.size(); ++i)
      patternEdges.emplace_back(loop[i], loop[(i + 1) % loop.size()]);
  });
  const EdgeGrid grid(patternEdges, eps);
  std::vector<char> inBand(nTri, 0);
  std::vector<int> stamp(patternEdges.size(), -1);
  for (std::size_t t = 0; t < nTri; ++t) {
    const auto& tri = chart.triangles[t];
    const Vec2 a = chart.uv[tri[0]], b = chart.uv[tri[1]], c = chart.uv[tri[2]];
    geom2::Box2 tb;
    tb.extend(a), tb.extend(b), tb.extend(c);
    if (tb.hi.x < grid.box().lo.x || tb.lo.x > grid.box().hi.x || tb.hi.y < grid.box().lo.y ||
        tb.lo.y > grid.box().hi.y)
      continue;
    bool hit = false;
    grid.query(tb, eps, [&](int e, const std::pair<Vec2, Vec2>& seg) {
      if (hit || stamp[std::size_t(e)] == int(t)) return;
      stamp[std::size_t(e)] = int(t);
      const Vec2 lo = glm::min(seg.first, seg.second), hi = glm::max(seg.first, seg.second);
      if (hi.x < tb.lo.x - eps || lo.x > tb.hi.x + eps || hi.y < tb.lo.y - eps || lo.y > tb.hi.y + eps)
        return;
      hit = segmentTouchesTriangle(seg.first, seg.second, a, b, c, eps);
    });
    inBand[t] = hit;
  }
  return inBand;
}

// Step 2, the other triangles, in edge-connected pieces that no pattern edge touches: each
// piece is wholly inside the pattern or wholly outside; one centroid decides. Only triangles
// whose box meets the pattern's can be inside: the pieces are taken among those (a part of a
// piece is inside or outside as the whole is), and an edge to one of the others, whose box
// misses the pattern's, is never inside it. Chart border edges inside the pattern mean the
// pattern covers a hole of the region (a hole of the mesh or an earlier cut): not surface, so
// it cannot be cut there.
std::vector<char> insideTriangles(const param::Chart& chart, const geom2::PolygonSet& pattern,
                                  const std::vector<char>& inBand) {
  const std::size_t nTri = chart.triangles.size();
  const geom2::Box2 patternBox = geom2::bounds(pattern);
  std::vector<char> near(nTri, 0);
  std::size_t nearCount = 0;
  for (std::size_t t = 0; t < nTri; ++t) {
    const auto& tri = chart.triangles[t];
    geom2::Box2 tb;
    for (int k = 0; k < 3; ++k) tb.extend(chart.uv[std::size_t(tri[k])]);
    near[t] = !(tb.hi.x < patternBox.lo.x || tb.lo.x > patternBox.hi.x || tb.hi.y < patternBox.lo.y ||
                tb.lo.y > patternBox.hi.y);
    nearCount += near[t];
  }
  const EdgeTriangles edgeTris(chart.triangles, near, nearCount);
  edgeTris.forEachBorderEdge([&](int a, int b) {
    const Vec2 m = 0.5 * (chart.uv[std::size_t(a)] + chart.uv[std::size_t(b)]);
    if (patternBox.contains(m) && geom2::contains(pattern, m))
      throw Error(ErrorCode::PatternDoesNotFit,
                  "the pattern covers part of the surface outside its region (a hole in the mesh or an earlier cut)");
  });
  std::vector<char> inside(nTri, 0);
  std::vector<char> seen(nTri, 0);
  std::vector<int> stack;
  for (std::size_t s0 = 0; s0 < nTri; ++s0) {
    if (!near[s0] || inBand[s0] || seen[s0]) continue;
    const auto& t0 = chart.triangles[s0];
    const Vec2 c = (chart.uv[t0[0]] + chart.uv[t0[1]] + chart.uv[t0[2]]) / 3.0;
    const bool in = patternBox.contains(c) && geom2::contains(pattern, c);
    stack.assign(1, int(s0));
    seen[s0] = 1;
    while (!stack.empty()) {
      const int t = stack.back();
      stack.pop_back();
      inside[std::size_t(t)] = in;
      const auto& tri = chart.triangles[std::size_t(t)];
      for (int k = 0; k < 3; ++k) {
        const auto& two = edgeTris.at(tri[k], tri[(k + 1) % 3]);
        const int u = two[0] == t ? two[1] : two[0];
        if (u < 0 || inBand[std::size_t(u)] || seen[std::size_t(u)]) continue;
        seen[std::size_t(u)] = 1;
        stack.push_back(u);
      }
    }
  }
  return inside;
}

// The band as a chart of its own: its faces, local vertices (in chart order) and uv;
// bandIndexOut (if given) receives each chart vertex's band-local index, -1 off the band.
param::Chart bandChart(const param::Chart& chart, const std::vector<char>& inBand,
                       std::vector<int>* bandIndexOut = nullptr) {
  param::Chart band;
  std::vector<int> bandIndex(chart.vertices.size(), -1);  // chart-local -> band-local
  for (std::size_t t = 0; t < chart.triangles.size(); ++t) {
    if (!inBand[t]) continue;
    std::array<int, 3> local{};
    for (int k = 0; k < 3; ++k) {
      const int cv = chart.triangles[t][k];
      int& b = bandIndex[std::size_t(cv)];
      if (b < 0) {
        b = int(band.vertices.size());
        band.vertices.push_back(chart.vertices[std::size_t(cv)]);
        band.uv.push_back(chart.uv[std::size_t(cv)]);
      }
      local[k] = b;
    }
    band.faces.push_back(chart.faces[t]);
    band.triangles.push_back(local);
  }
  if (bandIndexOut) *bandIndexOut = std::move(bandIndex);
  return band;
}

// Step 3, the CDT input: band vertices first (band-local numbering), then pattern vertices;
// every band edge and every pattern edge a constraint. Tags: band border edges (kBorder:
// chart border or an edge shared with an untouched piece) and pattern edges (kPattern).
geom2::CdtInput cdtInput(const param::Chart& band, const geom2::PolygonSet& pattern) {
  geom2::CdtInput in;
  in.points = band.uv;
  std::vector<std::uint64_t> edges;
  edges.reserve(3 * band.triangles.size());
  for (const auto& t : band.triangles)
    for (int k = 0; k < 3; ++k) {
      const int a = t[k], b = t[(k + 1) % 3];
      edges.push_back((std::uint64_t(std::uint32_t(std::min(a, b))) << 32) | std::uint32_t(std::max(a, b)));
    }
  std::sort(edges.begin(), edges.end());
  // Sorted, each edge once; those that occur once are the band's border.
  for (std::size_t i = 0; i < edges.size();) {
    std::size_t j = i + 1;
    while (j < edges.size() && edges[j] == edges[i]) ++j;
    in.constraints.emplace_back(int(edges[i] >> 32), int(edges[i] & 0xffffffffu));
    in.tags.push_back(j - i == 1 ? kBorder : 0u);
    i = j;
  }
  forEachLoop(pattern, [&](const Loop& loop) {
    const int base = int(in.points.size());
    in.points.insert(in.points.end(), loop.begin(), loop.end());
    for (std::size_t i = 0; i < loop.size(); ++i) {
      in.constraints.emplace_back(base + int(i), base + int((i + 1) % loop.size()));
      in.tags.push_back(kPattern);
    }
  });
  return in;
}

// The band border must come through the CDT untouched, so the patch welds back; and no
// pattern face may touch a vertex of the region's own border.
void checkBorderKept(const param::Chart& chart, const std::vector<int>& bandIndex, const geom2::CdtInput& in,
                     const geom2::CdtResult& cdt) {
  for (std::size_t c = 0; c < in.constraints.size(); ++c)
    if (in.tags[c] == kBorder && !cdt.intact[c])
      throw Error(ErrorCode::PatternDoesNotFit,
                  "the pattern touches the border of its surface region (a border edge is split)");
  std::vector<char> regionBorderVertex(cdt.vertices.size(), 0);
  for (const auto& [a, b] : chart.borderEdges())
    for (const int v : {a, b})
      if (const int inBand = bandIndex[std::size_t(v)]; inBand >= 0)
        regionBorderVertex[std::size_t(cdt.pointVertex[std::size_t(inBand)])] = 1;
  for (std::size_t t = 0; t < cdt.triangles.size(); ++t)
    if ((cdt.parity[t] & kPattern) && (cdt.parity[t] & kBorder))
      for (int v : cdt.triangles[t])
        if (regionBorderVertex[std::size_t(v)])
          throw Error(ErrorCode::PatternDoesNotFit,
                      "the pattern touches the border of its surface region (at a border vertex)");
}

// Step 4, the vertices of the CDT as the mesh's: band vertices keep their mesh ids; new ones
// are numbered after the mesh's and placed through barycentric coordinates of the band
// triangle holding them (appended to rep.newVertices).
class CutVertices {
 public:
  CutVertices(const surface::Mesh& mesh, const param::Chart& band, const geom2::TriangleLocator& locator,
              const geom2::CdtResult& cdt, surface::FaceReplacement& rep)
      : mesh_(mesh), band_(band), locator_(locator), cdt_(cdt), rep_(rep), base_(int(mesh.vertexCount())),
        out_(cdt.vertices.size(), -1) {}

  int id(int v) {
    int& out = out_[std::size_t(v)];
    if (out >= 0) return out;
    const int src = cdt_.sourcePoint[std::size_t(v)];
    if (src >= 0 && src < int(band_.uv.size())) return out = band_.vertices[std::size_t(src)];
    const auto loc = locator_.locate(cdt_.vertices[std::size_t(v)], 1e-9);
    if (!loc) throw Error(ErrorCode::Internal, "cut: a vertex inside the region is in no chart triangle");
    // The exact point lies in the triangle or on its edges; the locator's coordinates are
    // those of the triangle's point nearest the rounded one.
    out = base_ + int(rep_.newVertices.size());
    rep_.newVertices.push_back(mesh_.pointAt(band_.faces[std::size_t(loc->triangle)], loc->bary));
    return out;
  }
  [[nodiscard]] Vec3 position(int id) const {
    return id >= base_ ? rep_.newVertices[std::size_t(id - base_)] : mesh_.position(id);
  }

 private:
  const surface::Mesh& mesh_;
  const param::Chart& band_;
  const geom2::TriangleLocator& locator_;
  const geom2::CdtResult& cdt_;
  surface::FaceReplacement& rep_;
  int base_;
  std::vector<int> out_;
};

// Steps 4 and 5: the band's CDT triangles outside the pattern become new faces of the plan
// (each with the band face it lies in as its source); those inside are dropped.
void addBandFaces(const surface::Mesh& mesh, const param::Chart& band, const geom2::CdtResult& cdt,
                  CutPlan& plan) {
  surface::FaceReplacement& rep = plan.replacement;
  const geom2::TriangleLocator locator(band.uv, band.triangles);
  CutVertices vertices(mesh, band, locator, cdt, rep);
  for (std::size_t t = 0; t < cdt.triangles.size(); ++t) {
    if (!(cdt.parity[t] & kBorder)) continue;  // outside the band (untouched or inside pieces)
    const auto& tri = cdt.triangles[t];
    const std::array<int, 3> out{vertices.id(tri[0]), vertices.id(tri[1]), vertices.id(tri[2])};
    if (cdt.parity[t] & kPattern) {
      ++plan.removedFaces;
      plan.removedArea += triangleArea3({vertices.position(out[0]), vertices.position(out[1]), vertices.position(out[2])});
      continue;
    }
    if (out[0] == out[1] || out[1] == out[2] || out[0] == out[2])
      throw Error(ErrorCode::PatternDoesNotFit,
                  "the pattern has features smaller than the mesh can hold here (a cut face "
                  "collapses when rounded); scale it up or refine the mesh");
    const Vec2 c = (cdt.vertices[std::size_t(tri[0])] + cdt.vertices[std::size_t(tri[1])] +
                    cdt.vertices[std::size_t(tri[2])]) / 3.0;
    const auto loc = locator.locate(c, 1e-9);
    if (!loc) throw Error(ErrorCode::Internal, "cut: a face inside the region is in no chart triangle");
    rep.newFaces.push_back(out);
    rep.newFaceSource.push_back(band.faces[std::size_t(loc->triangle)]);
    ++plan.keptFaces;
  }
}

}  // namespace

geom2::CdtInput bandCdtInput(const param::Chart& chart, const geom2::PolygonSet& pattern) {
  return cdtInput(bandChart(chart, bandTriangles(chart, pattern)), pattern);
}

CutPlan planCut(const surface::Mesh& mesh, const param::Chart& chart,
                const geom2::PolygonSet& pattern, const CutOptions& options) {
  JZ_ASSERT(chart.uv.size() == chart.vertices.size(), "chart has no uv");
  if (!options.fitChecked)
    if (const std::string problem = patternFitProblem(chart, pattern, options.clearance);
        !problem.empty())
      throw Error(ErrorCode::PatternDoesNotFit, problem);
  const std::size_t nTri = chart.triangles.size();
  CutPlan plan;
  plan.regionFaces = nTri;
  const std::vector<char> inBand = bandTriangles(chart, pattern);
  const std::vector<char> inside = insideTriangles(chart, pattern, inBand);
  std::vector<int> bandIndex;
  const param::Chart band = bandChart(chart, inBand, &bandIndex);
  plan.bandFaces = band.faces.size();
  for (std::size_t t = 0; t < nTri; ++t)
    if (inBand[t] || inside[t]) plan.replacement.remove.push_back(chart.faces[t]);
  for (std::size_t t = 0; t < nTri; ++t) {
    if (!inside[t]) continue;
    ++plan.insideFaces;
    ++plan.removedFaces;
    plan.removedArea += triangleArea3(mesh.facePositions(chart.faces[t]));
  }
  if (band.faces.empty()) return plan;  // nothing crosses: the pattern covers whole faces only
  const geom2::CdtInput in = cdtInput(band, pattern);
  const geom2::CdtResult cdt = geom2::constrainedDelaunay(in, options.cdtMethod);
  plan.cdtExact = cdt.method == geom2::CdtMethod::Exact;
  checkBorderKept(chart, bandIndex, in, cdt);
  addBandFaces(mesh, band, cdt, plan);
  return plan;
}

CutStats cutPatternInPlace(surface::Mesh& mesh, const param::Chart& chart,
                           const geom2::PolygonSet& pattern, const CutOptions& options,
                           std::vector<surface::FaceId>* faceSource) {
  CutPlan plan = planCut(mesh, chart, pattern, options);
  std::vector<surface::FaceId> source = surface::replaceFaces(mesh, plan.replacement);
  if (faceSource) *faceSource = std::move(source);
  return plan;
}

CutResult cutPattern(const surface::Mesh& mesh, const param::Chart& chart,
                     const geom2::PolygonSet& pattern, const CutOptions& options) {
  CutResult result;
  result.mesh = mesh;
  static_cast<CutStats&>(result) =
      cutPatternInPlace(result.mesh, chart, pattern, options, &result.faceSource);
  return result;
}

}  // namespace jz::trim

#include "scene/mirror_layout.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <unordered_map>

#include "core/number_text.h"
#include "param/chart_frame.h"
#include "param/lscm.h"
#include "scene/chart_policy.h"
#include "surface/region.h"
#include "surface/region_defects.h"
#include "surface/triangle_geometry.h"
#include "trim/cut_pattern.h"

namespace jz::scene {
namespace {

std::uint64_t cellKey(long long x, long long y, long long z) {
  auto bits = [](long long v) { return std::uint64_t(std::clamp<long long>(v, -(1 << 20), (1 << 20) - 1) + (1 << 20)); };
  return bits(x) << 42 | bits(y) << 21 | bits(z);
}

// Uniform grid over boxes (2D boxes have z = 0): each item is listed in every cell its box
// meets, in item order.
class BoxGrid {
 public:
  BoxGrid(const std::vector<Box3>& boxes) {
    Box3 all;
    double extent = 0;
    for (const Box3& b : boxes) {
      all.extend(b.lo), all.extend(b.hi);
      extent += glm::length(b.hi - b.lo);
    }
    lo_ = all.lo;
    h_ = std::max(boxes.empty() ? 1.0 : 1.5 * extent / double(boxes.size()), 1e-12 * (1 + all.diagonal()));
    diag_ = all.diagonal();
    for (std::size_t i = 0; i < boxes.size(); ++i) {
      const glm::dvec3 a = glm::floor((boxes[i].lo - lo_) / h_), b = glm::floor((boxes[i].hi - lo_) / h_);
      for (long long x = (long long)a.x; x <= (long long)b.x; ++x)
        for (long long y = (long long)a.y; y <= (long long)b.y; ++y)
          for (long long z = (long long)a.z; z <= (long long)b.z; ++z) cells_[cellKey(x, y, z)].push_back(i);
    }
  }
  // Items whose boxes may meet the cube of half side r around p (repeats possible).
  template <class F>
  void near(const Vec3& p, double r, F&& f) const {
    const glm::dvec3 a = glm::floor((p - r - lo_) / h_), b = glm::floor((p + r - lo_) / h_);
    for (long long x = (long long)a.x; x <= (long long)b.x; ++x)
      for (long long y = (long long)a.y; y <= (long long)b.y; ++y)
        for (long long z = (long long)a.z; z <= (long long)b.z; ++z)
          if (const auto it = cells_.find(cellKey(x, y, z)); it != cells_.end())
            for (std::size_t i : it->second) f(i);
  }
  [[nodiscard]] double cell() const { return h_; }
  [[nodiscard]] double diagonal() const { return diag_; }

 private:
  Vec3 lo_{0};
  double h_ = 1, diag_ = 0;
  std::unordered_map<std::uint64_t, std::vector<std::size_t>> cells_;
};

std::array<Vec3, 3> corners3(const surface::Mesh& mesh, const param::Chart& chart, std::size_t i) {
  const auto& t = chart.triangles[i];
  return {mesh.position(chart.vertices[std::size_t(t[0])]), mesh.position(chart.vertices[std::size_t(t[1])]),
          mesh.position(chart.vertices[std::size_t(t[2])])};
}

// Closest item to p by dist(i) (returns distance, index), searched in growing cubes: an item
// within r of p has its box in the cube of half side r.
template <class Dist>
std::pair<double, std::size_t> closest(const BoxGrid& grid, const Vec3& p, std::size_t count, Dist&& dist) {
  std::pair<double, std::size_t> best{std::numeric_limits<double>::max(), count};
  for (double r = grid.cell();; r *= 2) {
    grid.near(p, r, [&](std::size_t i) {
      const std::pair<double, std::size_t> c{dist(i), i};
      if (c < best) best = c;
    });
    if (best.first <= r || r > 4 * grid.diagonal() + 4 * grid.cell()) break;
  }
  if (best.second == count)  // p farther than the grid reaches: every item
    for (std::size_t i = 0; i < count; ++i) best = std::min(best, {dist(i), i});
  return best;
}

}  // namespace

SurfaceLayout liftLayout(const surface::Mesh& mesh, const param::Chart& chart, const geom2::PolygonSet& pattern) {
  const std::size_t n = chart.triangles.size();
  std::vector<Box3> boxes(n);
  for (std::size_t i = 0; i < n; ++i)
    for (int k = 0; k < 3; ++k) boxes[i].extend(Vec3(chart.uv[std::size_t(chart.triangles[i][k])], 0));
  const BoxGrid grid(boxes);
  // The chart triangle nearest to q (0 inside), as a flat triangle of the plane z = 0.
  auto lift = [&](const Vec2& q) {
    Vec3 bary;
    const auto [d, i] = closest(grid, Vec3(q, 0), n, [&](std::size_t t) {
      const auto& tri = chart.triangles[t];
      return surface::pointTriangleDistance(Vec3(q, 0), Vec3(chart.uv[std::size_t(tri[0])], 0),
                                            Vec3(chart.uv[std::size_t(tri[1])], 0), Vec3(chart.uv[std::size_t(tri[2])], 0));
    });
    const auto& tri = chart.triangles[i];
    surface::closestPointOnTriangle(Vec3(q, 0), Vec3(chart.uv[std::size_t(tri[0])], 0),
                                    Vec3(chart.uv[std::size_t(tri[1])], 0), Vec3(chart.uv[std::size_t(tri[2])], 0), &bary);
    const auto c = corners3(mesh, chart, i);
    return bary.x * c[0] + bary.y * c[1] + bary.z * c[2];
  };
  SurfaceLayout out;
  for (const geom2::Polygon& poly : pattern) {
    auto& rings = out.polygons.emplace_back();
    auto add = [&](const geom2::Loop& loop) {
      auto& ring = rings.emplace_back();
      ring.reserve(loop.size());
      for (const Vec2& q : loop) ring.push_back(lift(q));
    };
    add(poly.outer);
    for (const geom2::Loop& h : poly.holes) add(h);
  }
  return out;
}

MirroredLayout mirrorLayout(const surface::Mesh& mesh, const param::Chart& chart, const SurfaceLayout& layout,
                            const Vec3& planePoint, const Vec3& planeNormal, const Vec3& partnerAnchor) {
  auto reflect = [&](const Vec3& p) { return p - 2.0 * glm::dot(p - planePoint, planeNormal) * planeNormal; };
  const Vec3 shift = partnerAnchor - reflect(layout.anchor);
  const std::size_t n = chart.triangles.size();
  std::vector<Box3> boxes(n);
  for (std::size_t i = 0; i < n; ++i)
    for (const Vec3& c : corners3(mesh, chart, i)) boxes[i].extend(c);
  const BoxGrid grid(boxes);
  MirroredLayout out;
  auto place = [&](const Vec3& p) {
    const Vec3 r = reflect(p) + shift;
    const auto [d, i] = closest(grid, r, n, [&](std::size_t t) {
      const auto c = corners3(mesh, chart, t);
      return surface::pointTriangleDistance(r, c[0], c[1], c[2]);
    });
    out.worstOffSurface = std::max(out.worstOffSurface, d);
    const auto c = corners3(mesh, chart, i);
    Vec3 bary;
    surface::closestPointOnTriangle(r, c[0], c[1], c[2], &bary);
    return chart.pointAt(i, bary);
  };
  for (const auto& rings : layout.polygons) {
    geom2::Polygon poly;
    for (std::size_t k = 0; k < rings.size(); ++k) {
      geom2::Loop loop;
      loop.reserve(rings[k].size());
      for (const Vec3& p : rings[k]) loop.push_back(place(p));
      if (k == 0)
        poly.outer = std::move(loop);
      else
        poly.holes.push_back(std::move(loop));
    }
    // A reflection turns the surface's orientation: the loops come back reversed.
    if (geom2::signedArea(poly.outer) < 0) {
      std::reverse(poly.outer.begin(), poly.outer.end());
      for (auto& h : poly.holes) std::reverse(h.begin(), h.end());
    }
    out.pattern.push_back(std::move(poly));
  }
  return out;
}

std::optional<param::Chart> widenedChart(const surface::Mesh& mesh, const param::Chart& chart, int rings,
                                         surface::FaceId anchorFace, const Vec3& anchorBary, const Vec3& up,
                                         std::vector<surface::FaceId>& visited) {
  std::vector<surface::FaceId> faces = chart.faces;
  std::vector<char> in(mesh.faceCount(), 0);
  for (surface::FaceId f : faces) in[std::size_t(f)] = 1;
  std::vector<surface::FaceId> ring = faces;
  for (int r = 0; r < rings; ++r) {
    std::vector<surface::FaceId> next;
    for (surface::FaceId f : ring)
      for (surface::FaceId g : mesh.faceNeighbors(f))
        if (g != surface::kInvalid && !in[std::size_t(g)]) {
          in[std::size_t(g)] = 1;
          next.push_back(g);
        }
    faces.insert(faces.end(), next.begin(), next.end());
    visited.insert(visited.end(), next.begin(), next.end());
    ring = std::move(next);
  }
  surface::Region region{faces};
  if (surface::firstDefectVertex(mesh, region) || !surface::regionTopology(mesh, region).isPlanar()) return std::nullopt;
  surface::sortCanonically(mesh, faces);
  param::Chart wide = param::computeLscm(mesh, faces);
  const auto it = std::find(wide.faces.begin(), wide.faces.end(), anchorFace);
  param::ChartFrameOptions frame;
  frame.up = up;
  param::normalizeChart(mesh, wide,
                        it == wide.faces.end() ? param::ChartAnchor{0, Vec3(1.0 / 3)}
                                               : param::ChartAnchor{std::size_t(it - wide.faces.begin()), anchorBary},
                        frame);
  if (wide.flippedCount() > 0 || wide.borderCrossings() > 0 || wide.branchVertices() > 0) return std::nullopt;
  return wide;
}

void useMirrorImage(const surface::Mesh& mesh, const SurfaceLayout& original, const Vec3& planePoint,
                    const Vec3& planeNormal, const SurfaceAnchor& at, const Vec3& up, bool circle,
                    const ChartLimits& limits, PreparedPlacement& prep, std::vector<surface::FaceId>& visited) {
  PlaceReport& rep = prep.report;
  const Vec3 anchor3 = mesh.pointAt(at.face, at.bary);
  const double patternArea = original.patternArea > 0 ? original.patternArea : rep.patternArea;
  const double tolerance = 0.5 * std::max(rep.patternRadius, 1e-12);
  std::string problem;
  for (int rings = 0; rings <= 3 && problem.empty(); ++rings) {
    std::optional<param::Chart> wide;
    if (rings > 0) {
      wide = widenedChart(mesh, prep.chart, rings, at.face, at.bary, up, visited);
      if (!wide) {
        problem = "no wider region of it can be charted";
        break;
      }
    }
    const param::Chart& chart = wide ? *wide : prep.chart;
    MirroredLayout image = mirrorLayout(mesh, chart, original, planePoint, planeNormal, anchor3);
    if (image.worstOffSurface > tolerance) {
      problem = "its points lie up to " + formatNumber(image.worstOffSurface, 3) +
                " off the surface (half the pattern's radius is allowed)";
      break;
    }
    bool simple = true;
    for (const auto& poly : image.pattern) {
      simple = simple && geom2::isSimple(poly.outer);
      for (const auto& h : poly.holes) simple = simple && geom2::isSimple(h);
    }
    if (!simple) {
      problem = "a loop of it crosses itself on the partner's surface";
      break;
    }
    if (const std::string fit = trim::patternFitProblem(chart, image.pattern, prep.clearance); !fit.empty()) {
      if (rings == 3) problem = "it does not fit the partner's region: " + fit;
      continue;
    }
    // The hole it would cut, against the pattern's area as the original laid it out.
    param::PatternDistortion d = measurePattern(mesh, chart, image.pattern, anchor3);
    d.patternArea = patternArea;
    d.areaRatio = patternArea > 0 ? d.holeArea / patternArea : 0;
    if (const std::string why = guaranteeProblem(d, circle ? rep.patternRadius : 0, limits); !why.empty()) {
      problem = "its image breaks the guarantee: " + why;
      break;
    }
    if (wide) {
      prep.chart = std::move(*wide);
      rep.regionFaces = prep.chart.faces.size();
      rep.chartMethod = "lscm, region widened by " + std::to_string(rings) + (rings == 1 ? " ring" : " rings");
    }
    prep.patternInChart = std::move(image.pattern);
    rep.patternLoops = geom2::loopCount(prep.patternInChart);
    rep.patternVertices = 0;
    for (const auto& poly : prep.patternInChart) {
      rep.patternVertices += poly.outer.size();
      for (const auto& h : poly.holes) rep.patternVertices += h.size();
    }
    rep.patternArea = patternArea;
    setDistortionFigures(rep, d);
    if (!circle) rep.reach = 0;
    return;
  }
  // Not symmetric enough here: its own layout, a mirror image in its own chart.
  rep.note += (rep.note.empty() ? "" : "; ") +
              ("laid out in its own region, not as the mirror image of its original's layout (" + problem +
               "): the model is not symmetric enough there");
}

}  // namespace jz::scene

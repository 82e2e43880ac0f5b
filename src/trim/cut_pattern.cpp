#include "trim/cut_pattern.h"

#include <algorithm>
#include <map>
#include <set>
#include <sstream>

#include "core/error.h"
#include "geom2/cdt.h"
#include "geom2/triangle_locator.h"
#include "surface/face_replacement.h"

namespace jz::trim {
namespace {

using geom2::Loop;

// Chart border edges: edges used by one chart triangle.
std::vector<std::pair<int, int>> borderEdges(const param::Chart& chart) {
  std::map<std::pair<int, int>, int> count;
  for (const auto& t : chart.triangles)
    for (int k = 0; k < 3; ++k) {
      const int a = t[k], b = t[(k + 1) % 3];
      ++count[{std::min(a, b), std::max(a, b)}];
    }
  std::vector<std::pair<int, int>> out;
  for (const auto& [e, n] : count)
    if (n == 1) out.push_back(e);
  return out;
}

bool segmentsCross(const Vec2& a, const Vec2& b, const Vec2& c, const Vec2& d) {
  const double d1 = cross2(b - a, c - a), d2 = cross2(b - a, d - a);
  const double d3 = cross2(d - c, a - c), d4 = cross2(d - c, b - c);
  return ((d1 > 0) != (d2 > 0)) && ((d3 > 0) != (d4 > 0));
}

template <typename F>
void forEachLoop(const geom2::PolygonSet& set, F&& f) {
  for (const auto& poly : set) {
    f(poly.outer);
    for (const auto& h : poly.holes) f(h);
  }
}

}  // namespace

std::string patternFitProblem(const param::Chart& chart, const geom2::PolygonSet& pattern,
                              double clearance) {
  const geom2::TriangleLocator locator(chart.uv, chart.triangles);
  const auto border = borderEdges(chart);
  std::ostringstream why;
  std::size_t outside = 0, crossing = 0, tooClose = 0;
  double closest = std::numeric_limits<double>::max();
  forEachLoop(pattern, [&](const Loop& loop) {
    for (std::size_t i = 0; i < loop.size(); ++i) {
      const Vec2 a = loop[i], b = loop[(i + 1) % loop.size()];
      if (!locator.locate(a, 0.0)) ++outside;
      const geom2::Box2 eb{glm::min(a, b), glm::max(a, b)};
      for (const auto& [u, v] : border) {
        const Vec2 c = chart.uv[u], d = chart.uv[v];
        const double dist = geom2::pointSegmentDistance(a, c, d);
        closest = std::min(closest, dist);
        if (dist < clearance) ++tooClose;
        if (std::max(c.x, d.x) < eb.lo.x || std::min(c.x, d.x) > eb.hi.x ||
            std::max(c.y, d.y) < eb.lo.y || std::min(c.y, d.y) > eb.hi.y)
          continue;
        if (segmentsCross(a, b, c, d)) ++crossing;
      }
    }
  });
  if (outside == 0 && crossing == 0 && tooClose == 0) return {};
  why << "the pattern leaves its surface region (" << outside << " vertices outside, "
      << crossing << " edges crossing the region border, " << tooClose
      << " vertices closer than the clearance " << clearance << " to it; closest " << closest
      << ")";
  return why.str();
}

CutStats cutPatternInPlace(surface::Mesh& mesh, const param::Chart& chart,
                           const geom2::PolygonSet& pattern, const CutOptions& options,
                           std::vector<surface::FaceId>* faceSource) {
  JZ_ASSERT(chart.uv.size() == chart.vertices.size(), "chart has no uv");
  if (const std::string problem = patternFitProblem(chart, pattern, options.clearance);
      !problem.empty())
    throw Error(ErrorCode::PatternDoesNotFit, problem);

  // 1. CDT input: chart vertices first (index = chart local index), then pattern vertices.
  geom2::CdtInput in;
  in.points = chart.uv;
  {
    std::set<std::pair<int, int>> edges;
    for (const auto& t : chart.triangles)
      for (int k = 0; k < 3; ++k) {
        const int a = t[k], b = t[(k + 1) % 3];
        edges.insert({std::min(a, b), std::max(a, b)});
      }
    in.constraints.assign(edges.begin(), edges.end());
  }
  const int nChart = int(chart.uv.size());
  forEachLoop(pattern, [&](const Loop& loop) {
    const int base = int(in.points.size());
    in.points.insert(in.points.end(), loop.begin(), loop.end());
    for (std::size_t i = 0; i < loop.size(); ++i)
      in.constraints.emplace_back(base + int(i), base + int((i + 1) % loop.size()));
  });
  const geom2::CdtResult cdt = geom2::constrainedDelaunay(in);

  // 2./3. Vertices: region vertices keep their mesh ids; new ones are numbered after them.
  const geom2::TriangleLocator locator(chart.uv, chart.triangles);
  surface::FaceReplacement rep;
  rep.remove = chart.faces;
  const int base = int(mesh.vertexCount());
  std::vector<int> vertexOut(cdt.vertices.size(), -1);
  for (std::size_t v = 0; v < cdt.vertices.size(); ++v) {
    const int src = cdt.sourcePoint[v];
    if (src >= 0 && src < nChart) {
      vertexOut[v] = chart.vertices[src];
      continue;
    }
    const auto loc = locator.locate(cdt.vertices[v], 1e-7);
    if (!loc) continue;  // a hull vertex outside the region (only in discarded triangles)
    const auto p = mesh.facePositions(chart.faces[loc->triangle]);
    // Clamp tiny negative weights from intersections computed in floating point.
    Vec3 w = glm::max(loc->bary, Vec3(0));
    w /= (w.x + w.y + w.z);
    vertexOut[v] = base + int(rep.newVertices.size());
    rep.newVertices.push_back(w.x * p[0] + w.y * p[1] + w.z * p[2]);
  }
  auto position = [&](int id) {
    return id >= base ? rep.newVertices[std::size_t(id - base)] : mesh.position(id);
  };

  // 4. Faces: keep the CDT triangles of the region outside the pattern.
  CutStats stats;
  stats.regionFaces = chart.faces.size();
  const geom2::Box2 patternBox = geom2::bounds(pattern);
  for (const auto& t : cdt.triangles) {
    const Vec2 c = (cdt.vertices[t[0]] + cdt.vertices[t[1]] + cdt.vertices[t[2]]) / 3.0;
    const auto loc = locator.locate(c, 1e-9);
    if (!loc) continue;  // outside the region (convex hull fill) or in a hole of it
    const std::array<int, 3> out{vertexOut[t[0]], vertexOut[t[1]], vertexOut[t[2]]};
    JZ_ASSERT(out[0] >= 0 && out[1] >= 0 && out[2] >= 0, "CDT vertex without a source");
    if (patternBox.contains(c) && geom2::contains(pattern, c)) {
      ++stats.removedFaces;
      const Vec3 a = position(out[0]), b = position(out[1]), d = position(out[2]);
      stats.removedArea += 0.5 * glm::length(glm::cross(b - a, d - a));
      continue;
    }
    if (out[0] == out[1] || out[1] == out[2] || out[0] == out[2]) continue;
    rep.newFaces.push_back(out);
    rep.newFaceSource.push_back(chart.faces[loc->triangle]);
    ++stats.keptFaces;
  }
  std::vector<surface::FaceId> source = surface::replaceFaces(mesh, rep);
  if (faceSource) *faceSource = std::move(source);
  return stats;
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

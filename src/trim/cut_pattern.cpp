#include "trim/cut_pattern.h"

#include <algorithm>
#include <cstdint>
#include <set>
#include <sstream>

#include "core/error.h"
#include "geom2/cdt.h"
#include "geom2/triangle_locator.h"
#include "surface/face_replacement.h"

namespace jz::trim {
namespace {

using geom2::Loop;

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
  const auto border = chart.borderEdges();
  // A zero clearance still keeps the pattern off the border: touching it would split a
  // border edge and the patch would no longer weld to its neighbours.
  geom2::Box2 chartBox;
  for (const Vec2& p : chart.uv) chartBox.extend(p);
  clearance = std::max(clearance, 1e-9 * glm::length(chartBox.hi - chartBox.lo));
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
        if (dist <= clearance) ++tooClose;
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
  //    Tags: chart border edges (bit 0) and pattern edges (bit 1) bound the two domains.
  constexpr std::uint32_t kBorder = 1, kPattern = 2;
  geom2::CdtInput in;
  in.points = chart.uv;
  const auto border = chart.borderEdges();
  {
    std::set<std::pair<int, int>> edges;
    for (const auto& t : chart.triangles)
      for (int k = 0; k < 3; ++k) {
        const int a = t[k], b = t[(k + 1) % 3];
        edges.insert({std::min(a, b), std::max(a, b)});
      }
    const std::set<std::pair<int, int>> borderSet(border.begin(), border.end());
    for (const auto& e : edges) {
      in.constraints.push_back(e);
      in.tags.push_back(borderSet.count(e) ? kBorder : 0u);
    }
  }
  const int nChart = int(chart.uv.size());
  forEachLoop(pattern, [&](const Loop& loop) {
    const int base = int(in.points.size());
    in.points.insert(in.points.end(), loop.begin(), loop.end());
    for (std::size_t i = 0; i < loop.size(); ++i) {
      in.constraints.emplace_back(base + int(i), base + int((i + 1) % loop.size()));
      in.tags.push_back(kPattern);
    }
  });
  const geom2::CdtResult cdt = geom2::constrainedDelaunay(in);

  // The region border must come through untouched, so the patch welds back; and no part of
  // the pattern may lie outside the region (beyond its border or over a hole in it).
  for (std::size_t c = 0; c < in.constraints.size(); ++c)
    if (in.tags[c] == kBorder && !cdt.intact[c])
      throw Error(ErrorCode::PatternDoesNotFit,
                  "the pattern touches the border of its surface region (a border edge is split)");
  std::vector<char> borderVertex(cdt.vertices.size(), 0);
  for (const auto& [a, b] : border) borderVertex[cdt.pointVertex[a]] = borderVertex[cdt.pointVertex[b]] = 1;
  for (std::size_t t = 0; t < cdt.triangles.size(); ++t) {
    const bool inRegion = cdt.parity[t] & kBorder, inPattern = cdt.parity[t] & kPattern;
    if (inPattern && !inRegion)
      throw Error(ErrorCode::PatternDoesNotFit,
                  "the pattern covers part of the surface outside its region (a hole in the mesh or an earlier cut)");
    if (inPattern)
      for (int v : cdt.triangles[t])
        if (borderVertex[v])
          throw Error(ErrorCode::PatternDoesNotFit,
                      "the pattern touches the border of its surface region (at a border vertex)");
  }

  // 2./3. Vertices: region vertices keep their mesh ids; new ones are numbered after them
  //       and placed through barycentric coordinates of the chart triangle holding them.
  const geom2::TriangleLocator locator(chart.uv, chart.triangles);
  surface::FaceReplacement rep;
  rep.remove = chart.faces;
  const int base = int(mesh.vertexCount());
  std::vector<int> vertexOut(cdt.vertices.size(), -1);
  auto vertexId = [&](int v) {
    if (vertexOut[v] >= 0) return vertexOut[v];
    const int src = cdt.sourcePoint[v];
    if (src >= 0 && src < nChart) return vertexOut[v] = chart.vertices[src];
    const auto loc = locator.locate(cdt.vertices[v], 1e-9);
    JZ_ASSERT(loc.has_value(), "cut: a vertex inside the region is in no chart triangle");
    const auto p = mesh.facePositions(chart.faces[loc->triangle]);
    // Clamp round-off (the exact point lies in the triangle or on its edges).
    Vec3 w = glm::max(loc->bary, Vec3(0));
    w /= (w.x + w.y + w.z);
    vertexOut[v] = base + int(rep.newVertices.size());
    rep.newVertices.push_back(w.x * p[0] + w.y * p[1] + w.z * p[2]);
    return vertexOut[v];
  };
  auto position = [&](int id) {
    return id >= base ? rep.newVertices[std::size_t(id - base)] : mesh.position(id);
  };

  // 4. Faces: the region's CDT triangles outside the pattern are kept; those inside dropped.
  CutStats stats;
  stats.regionFaces = chart.faces.size();
  for (std::size_t t = 0; t < cdt.triangles.size(); ++t) {
    if (!(cdt.parity[t] & kBorder)) continue;  // outside the region or in a hole of it
    const auto& tri = cdt.triangles[t];
    const std::array<int, 3> out{vertexId(tri[0]), vertexId(tri[1]), vertexId(tri[2])};
    if (cdt.parity[t] & kPattern) {
      ++stats.removedFaces;
      const Vec3 a = position(out[0]), b = position(out[1]), d = position(out[2]);
      stats.removedArea += 0.5 * glm::length(glm::cross(b - a, d - a));
      continue;
    }
    JZ_ASSERT(out[0] != out[1] && out[1] != out[2] && out[0] != out[2], "cut: a kept face collapsed");
    const Vec2 c = (cdt.vertices[tri[0]] + cdt.vertices[tri[1]] + cdt.vertices[tri[2]]) / 3.0;
    const auto loc = locator.locate(c, 1e-9);
    JZ_ASSERT(loc.has_value(), "cut: a face inside the region is in no chart triangle");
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

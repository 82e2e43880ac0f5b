#include "app/pattern_overlay.h"

#include <algorithm>
#include <cmath>
#include <optional>

#include "geom2/cdt.h"
#include "geom2/triangle_locator.h"

namespace jz::app {
namespace {

constexpr std::size_t kMaxInteriorPoints = 20000;

// The pattern's loops as constraints, and interior points about one chart edge apart, so the
// flat triangles follow the surface.
geom2::CdtInput overlayCdtInput(const scene::PreparedPlacement& prep) {
  const param::Chart& chart = prep.chart;
  geom2::CdtInput in;
  auto addLoop = [&](const geom2::Loop& loop) {
    const int first = int(in.points.size());
    for (const Vec2& p : loop) in.points.push_back(p);
    const int n = int(loop.size());
    for (int i = 0; i < n; ++i) {
      in.constraints.push_back({first + i, first + (i + 1) % n});
      in.tags.push_back(1u);
    }
  };
  for (const auto& poly : prep.patternInChart) {
    addLoop(poly.outer);
    for (const auto& h : poly.holes) addLoop(h);
  }
  double chartArea = 0;
  for (std::size_t i = 0; i < chart.triangles.size(); ++i) chartArea += std::abs(chart.signedArea(i));
  const geom2::Box2 box = geom2::bounds(prep.patternInChart);
  double h = std::sqrt(2 * chartArea / double(chart.triangles.size()));
  const Vec2 size = box.hi - box.lo;
  if (h > 0 && size.x * size.y / (h * h) > double(kMaxInteriorPoints))
    h = std::sqrt(size.x * size.y / double(kMaxInteriorPoints));
  if (h > 0) {
    for (double y = box.lo.y + 0.5 * h; y < box.hi.y; y += h)
      for (double x = box.lo.x + 0.5 * h; x < box.hi.x; x += h) {
        const Vec2 p(x, y);
        // Keep a margin from the loops so no sliver triangles appear next to them.
        bool nearLoop = false;
        if (!geom2::contains(prep.patternInChart, p)) continue;
        for (const auto& poly : prep.patternInChart) {
          auto near = [&](const geom2::Loop& l) {
            for (std::size_t i = 0; i < l.size() && !nearLoop; ++i)
              if (geom2::pointSegmentDistance(p, l[i], l[(i + 1) % l.size()]) < 0.3 * h) nearLoop = true;
          };
          near(poly.outer);
          for (const auto& hl : poly.holes) near(hl);
        }
        if (!nearLoop) in.points.push_back(p);
      }
  }
  return in;
}

}  // namespace

PatternOverlay makePatternOverlay(const surface::Mesh& mesh, const scene::PreparedPlacement& prep) {
  PatternOverlay out;
  const param::Chart& chart = prep.chart;
  if (chart.triangles.empty() || prep.patternInChart.empty()) return out;
  const geom2::CdtResult cdt = geom2::constrainedDelaunay(overlayCdtInput(prep));

  const geom2::TriangleLocator locator(chart.uv, chart.triangles);
  auto lift = 0.01 * prep.report.patternRadius;
  std::vector<int> vertexOut(cdt.vertices.size(), -2);  // -2 unvisited, -1 outside the chart
  auto mapVertex = [&](int v) {
    if (vertexOut[v] != -2) return vertexOut[v];
    const auto loc = locator.locate(cdt.vertices[v], 1e-6);
    if (!loc) return vertexOut[v] = -1;
    const auto& t = chart.triangles[loc->triangle];
    Vec3 p(0);
    for (int k = 0; k < 3; ++k) p += loc->bary[k] * mesh.position(chart.vertices[t[k]]);
    p += lift * mesh.faceNormal(chart.faces[loc->triangle]);
    vertexOut[v] = int(out.soup.positions.size());
    out.soup.positions.push_back(glm::vec3(p));
    return vertexOut[v];
  };
  std::vector<char> covered(chart.faces.size(), 0);
  for (std::size_t t = 0; t < cdt.triangles.size(); ++t) {
    if (!(cdt.parity[t] & 1u)) continue;
    const auto& tri = cdt.triangles[t];
    const int a = mapVertex(tri[0]), b = mapVertex(tri[1]), c = mapVertex(tri[2]);
    if (a < 0 || b < 0 || c < 0) continue;
    const Vec2 centroid = (cdt.vertices[tri[0]] + cdt.vertices[tri[1]] + cdt.vertices[tri[2]]) / 3.0;
    const auto loc = locator.locate(centroid, 1e-6);
    if (!loc) continue;
    out.soup.triangles.push_back(glm::uvec3(a, b, c));
    out.faceOfTriangle.push_back(chart.faces[loc->triangle]);
    covered[loc->triangle] = 1;
    // The corners' triangles are under the pattern too.
    for (int k = 0; k < 3; ++k)
      if (const auto l = locator.locate(cdt.vertices[tri[k]], 1e-6)) covered[l->triangle] = 1;
  }
  for (std::size_t i = 0; i < covered.size(); ++i)
    if (covered[i]) out.chartFaces.push_back(i);
  return out;
}

ChartDistortion chartDistortion(const surface::Mesh& mesh, const param::Chart& chart,
                                const std::vector<std::size_t>& which) {
  ChartDistortion d;
  d.maxAngle = 1;
  d.minArea = std::numeric_limits<double>::max();
  d.maxArea = 0;
  double weighted = 0, weight = 0;
  auto visit = [&](std::size_t i) {
    const auto& t = chart.triangles[i];
    const Vec3 p0 = mesh.position(chart.vertices[t[0]]);
    const Vec3 e1 = mesh.position(chart.vertices[t[1]]) - p0;
    const Vec3 e2 = mesh.position(chart.vertices[t[2]]) - p0;
    const double l1 = glm::length(e1);
    const Vec3 n = glm::cross(e1, e2);
    if (l1 <= 0 || glm::length(n) <= 0) return;
    // The surface triangle in its own plane: q0 = 0, q1 = (|e1|, 0), q2 = (e2.x, e2.y).
    const Vec3 x = e1 / l1, y = glm::normalize(glm::cross(glm::normalize(n), x));
    const glm::dmat2 Q(Vec2(l1, 0), Vec2(glm::dot(e2, x), glm::dot(e2, y)));
    const glm::dmat2 U(chart.uv[t[1]] - chart.uv[t[0]], chart.uv[t[2]] - chart.uv[t[0]]);
    const glm::dmat2 J = U * glm::inverse(Q);
    // Singular values of a 2x2 matrix in closed form.
    const double a = J[0][0], b = J[1][0], c = J[0][1], e = J[1][1];
    const double s = a * a + b * b + c * c + e * e;
    const double det = std::abs(a * e - b * c);
    const double root = std::sqrt(std::max(0.0, s * s - 4 * det * det));
    const double s1 = std::sqrt(0.5 * (s + root)), s2 = std::sqrt(std::max(0.0, 0.5 * (s - root)));
    const double ratio = s2 > 0 ? s1 / s2 : std::numeric_limits<double>::infinity();
    const double area = 0.5 * glm::length(n);
    d.maxAngle = std::max(d.maxAngle, ratio);
    weighted += ratio * area;
    weight += area;
    d.minArea = std::min(d.minArea, s1 * s2);
    d.maxArea = std::max(d.maxArea, s1 * s2);
    ++d.faces;
  };
  if (which.empty())
    for (std::size_t i = 0; i < chart.triangles.size(); ++i) visit(i);
  else
    for (std::size_t i : which) visit(i);
  d.meanAngle = weight > 0 ? weighted / weight : 1;
  if (d.faces == 0) d.minArea = d.maxArea = 1;
  return d;
}

}  // namespace jz::app

#include "param/chart_frame.h"

#include <cmath>
#include <unordered_map>

#include "core/error.h"

namespace jz::param {

double chartScaleRatio(const surface::Mesh& mesh, const Chart& chart,
                       const std::vector<std::size_t>& chartFaces) {
  double a3 = 0, a2 = 0;
  for (std::size_t i : chartFaces) {
    a3 += chart.faceArea(mesh, i);
    a2 += std::abs(chart.signedArea(i));
  }
  return a2 > 0 ? std::sqrt(a3 / a2) : 1.0;
}

ChartFrame normalizeChart(const surface::Mesh& mesh, Chart& chart, const ChartAnchor& anchor,
                          const ChartFrameOptions& options) {
  JZ_ASSERT(anchor.chartFace < chart.faces.size(), "anchor face not in chart");
  JZ_ASSERT(chart.uv.size() == chart.vertices.size(), "chart has no uv");
  ChartFrame frame;

  // Orientation: LSCM preserves orientation up to a global mirror (the pins fix none).
  double total = 0;
  for (std::size_t i = 0; i < chart.triangles.size(); ++i) total += chart.signedArea(i);
  if (total < 0) {
    for (Vec2& p : chart.uv) p.x = -p.x;
    frame.reflected = true;
  }

  // Scale from faces near the anchor (conformal maps scale locally, so use a small patch).
  const auto anchorPos3 = chart.facePositions(mesh, anchor.chartFace);
  const Vec3 anchor3 = mesh.pointAt(chart.faces[anchor.chartFace], anchor.bary);
  std::vector<std::size_t> near{anchor.chartFace};
  if (options.scaleRadius > 0) {
    near.clear();
    for (std::size_t i = 0; i < chart.faces.size(); ++i) {
      const auto p = chart.facePositions(mesh, i);
      if (glm::length((p[0] + p[1] + p[2]) / 3.0 - anchor3) <= options.scaleRadius)
        near.push_back(i);
    }
    if (near.empty()) near.push_back(anchor.chartFace);
  } else {
    const auto& ft = chart.triangles[anchor.chartFace];
    for (std::size_t i = 0; i < chart.triangles.size(); ++i) {
      if (i == anchor.chartFace) continue;
      int shared = 0;
      for (int a : chart.triangles[i])
        for (int b : ft) shared += (a == b);
      if (shared == 2) near.push_back(i);
    }
  }
  frame.scale = options.keepScale ? 1.0 : chartScaleRatio(mesh, chart, near);

  // Rotation: push "up" through the anchor face's affine map (3D tangent plane -> chart).
  const Vec3 e1 = anchorPos3[1] - anchorPos3[0], e2 = anchorPos3[2] - anchorPos3[0];
  const Vec3 n = glm::normalize(glm::cross(e1, e2));
  Vec3 t = options.up - glm::dot(options.up, n) * n;
  if (glm::length(t) < 1e-9 * glm::length(options.up)) t = e1;  // up along the normal
  // Solve t = a e1 + b e2 in the plane (2x2 normal equations).
  const double g11 = glm::dot(e1, e1), g12 = glm::dot(e1, e2), g22 = glm::dot(e2, e2);
  const double r1 = glm::dot(t, e1), r2 = glm::dot(t, e2);
  const double det = g11 * g22 - g12 * g12;
  JZ_ASSERT(det > 0, "anchor face is degenerate");
  const double a = (r1 * g22 - r2 * g12) / det, b = (g11 * r2 - g12 * r1) / det;
  const auto& ft = chart.triangles[anchor.chartFace];
  const Vec2 d = a * (chart.uv[ft[1]] - chart.uv[ft[0]]) + b * (chart.uv[ft[2]] - chart.uv[ft[0]]);
  frame.rotation = kPi / 2 - std::atan2(d.y, d.x);

  const Vec2 origin = chart.pointAt(anchor.chartFace, anchor.bary);
  for (Vec2& p : chart.uv) p = frame.scale * rotate2(p - origin, frame.rotation);
  return frame;
}

}  // namespace jz::param

#include "param/distortion.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace jz::param {
namespace {

double loopSignedArea(const std::vector<Vec2>& loop) {
  double a = 0;
  for (std::size_t i = 0, n = loop.size(); i < n; ++i) a += cross2(loop[i], loop[(i + 1) % n]);
  return 0.5 * a;
}

// Clip polygon against the half-plane left of the directed line a->b.
void clipHalfPlane(const std::vector<Vec2>& in, const Vec2& a, const Vec2& b,
                   std::vector<Vec2>& out) {
  out.clear();
  const std::size_t n = in.size();
  if (n == 0) return;
  auto side = [&](const Vec2& p) { return cross2(b - a, p - a); };
  for (std::size_t i = 0; i < n; ++i) {
    const Vec2& p = in[i];
    const Vec2& q = in[(i + 1) % n];
    const double sp = side(p), sq = side(q);
    if (sp >= 0) out.push_back(p);
    if ((sp >= 0) != (sq >= 0)) out.push_back(p + (q - p) * (sp / (sp - sq)));
  }
}

}  // namespace

std::array<Vec2, 3> triangleInPlane(const std::array<Vec3, 3>& p) {
  const Vec3 e1 = p[1] - p[0], e2 = p[2] - p[0];
  const double len1 = glm::length(e1);
  if (!(len1 > 0)) return {Vec2(0), Vec2(0), Vec2(glm::length(e2), 0)};
  const Vec3 x = e1 / len1;
  const double along = glm::dot(e2, x);
  const double across = glm::length(glm::cross(e1, e2)) / len1;
  return {Vec2(0, 0), Vec2(len1, 0), Vec2(along, across)};
}

Jacobian2 affineJacobian(const std::array<Vec2, 3>& q, const std::array<Vec2, 3>& uv) {
  // J = U Q^-1 with Q = [q1-q0, q2-q0], U = [uv1-uv0, uv2-uv0] (columns).
  const Vec2 q1 = q[1] - q[0], q2 = q[2] - q[0];
  const Vec2 u1 = uv[1] - uv[0], u2 = uv[2] - uv[0];
  const double det = cross2(q1, q2);
  Jacobian2 j;
  if (!(std::abs(det) > 0)) return j;
  // Q^-1 = [[q2.y, -q2.x], [-q1.y, q1.x]] / det
  j.a = (u1.x * q2.y - u2.x * q1.y) / det;
  j.b = (-u1.x * q2.x + u2.x * q1.x) / det;
  j.c = (u1.y * q2.y - u2.y * q1.y) / det;
  j.d = (-u1.y * q2.x + u2.y * q1.x) / det;
  return j;
}

SingularValues singularValues(const Jacobian2& j) {
  const double e = 0.5 * (j.a + j.d), f = 0.5 * (j.a - j.d);
  const double g = 0.5 * (j.c + j.b), h = 0.5 * (j.c - j.b);
  const double q = std::hypot(e, h), r = std::hypot(f, g);
  return {q + r, q - r};
}

SingularValues faceSingularValues(const surface::Mesh& mesh, const Chart& chart, std::size_t i) {
  const auto& t = chart.triangles[i];
  const auto q = triangleInPlane(chart.facePositions(mesh, i));
  return singularValues(affineJacobian(q, {chart.uv[t[0]], chart.uv[t[1]], chart.uv[t[2]]}));
}

PatternDistortion patternDistortion(const surface::Mesh& mesh, const Chart& chart,
                                    const std::vector<geom2::LoopIndex>& loops, const Vec3& anchor3) {
  PatternDistortion d;
  for (const geom2::LoopIndex& l : loops) d.patternArea += loopSignedArea(l.points());
  geom2::Box2 all;
  for (const geom2::LoopIndex& l : loops)
    if (!l.box().empty()) all.extend(l.box().lo), all.extend(l.box().hi);
  d.minScale = std::numeric_limits<double>::infinity();
  std::vector<Vec2> poly, tmp;
  for (std::size_t i = 0; i < chart.triangles.size(); ++i) {
    const auto& t = chart.triangles[i];
    std::array<Vec2, 3> c{chart.uv[t[0]], chart.uv[t[1]], chart.uv[t[2]]};
    const Vec2 lo = glm::min(glm::min(c[0], c[1]), c[2]), hi = glm::max(glm::max(c[0], c[1]), c[2]);
    if (all.hi.x < lo.x || all.lo.x > hi.x || all.hi.y < lo.y || all.lo.y > hi.y) continue;  // no loop near
    const double chartArea = 0.5 * cross2(c[1] - c[0], c[2] - c[0]);
    if (!(std::abs(chartArea) > 0)) continue;  // a chart triangle of no area covers nothing
    const std::array<Vec2, 3> ccw = chartArea > 0 ? c : std::array<Vec2, 3>{c[0], c[2], c[1]};
    double covered = 0;
    double faceReach = 0;
    std::array<Vec3, 3> p3{};
    bool have3 = false;  // the 3D corners, read for a face the pattern covers only
    auto reachOf = [&](const Vec2& p) {
      // Barycentric coordinates in the (signed) chart triangle, then the 3D point.
      const double b1 = 0.5 * cross2(p - c[0], c[2] - c[0]) / chartArea;
      const double b2 = 0.5 * cross2(c[1] - c[0], p - c[0]) / chartArea;
      const Vec3 x = (1 - b1 - b2) * p3[0] + b1 * p3[1] + b2 * p3[2];
      faceReach = std::max(faceReach, glm::length(x - anchor3));
    };
    for (const geom2::LoopIndex& loop : loops) {
      const geom2::Box2& b = loop.box();
      if (b.empty() || b.hi.x < lo.x || b.lo.x > hi.x || b.hi.y < lo.y || b.lo.y > hi.y) continue;
      if (!loop.mayMeet(c)) {  // wholly inside the loop (whole triangle, the loop's sign) or outside
        if (!loop.contains((c[0] + c[1] + c[2]) / 3.0)) continue;
        covered += loop.orientation() * std::abs(chartArea);
        if (!have3) p3 = chart.facePositions(mesh, i), have3 = true;
        for (const Vec2& p : c) reachOf(p);
        continue;
      }
      // The first half-plane reads the loop itself, not a copy of it made for every face.
      const std::vector<Vec2>* in = &loop.points();
      for (int k = 0; k < 3 && !in->empty(); ++k) {
        clipHalfPlane(*in, ccw[k], ccw[(k + 1) % 3], tmp);
        poly.swap(tmp);
        in = &poly;
      }
      if (poly.size() < 3) continue;
      const double a = loopSignedArea(poly);
      if (a == 0) continue;
      covered += a;
      if (!have3) p3 = chart.facePositions(mesh, i), have3 = true;
      for (const Vec2& p : poly) reachOf(p);
    }
    // A pattern loop touching the triangle along an edge or at a point clips to zero area;
    // a face counts as covered when a positive share of it lies under the pattern.
    if (!(std::abs(covered) > 1e-12 * std::abs(chartArea))) continue;
    ++d.coveredFaces;
    d.holeArea += covered * chart.faceArea(mesh, i) / std::abs(chartArea);
    d.reach = std::max(d.reach, faceReach);
    const SingularValues s = faceSingularValues(mesh, chart, i);
    d.maxScale = std::max(d.maxScale, s.sigma1);
    d.minScale = std::min(d.minScale, s.sigma2);
    if (s.sigma2 > 0)
      d.maxAnisotropy = std::max(d.maxAnisotropy, s.sigma1 / s.sigma2);
    else
      d.maxAnisotropy = std::numeric_limits<double>::infinity(), ++d.foldedCovered;
  }
  if (d.coveredFaces == 0) d.minScale = 0;
  d.areaRatio = d.patternArea > 0 ? d.holeArea / d.patternArea : 0;
  return d;
}

PatternDistortion patternDistortion(const surface::Mesh& mesh, const Chart& chart,
                                    const std::vector<std::vector<Vec2>>& loops,
                                    const Vec3& anchor3) {
  std::vector<geom2::LoopIndex> indexed;
  indexed.reserve(loops.size());
  for (const auto& loop : loops) indexed.emplace_back(loop);
  return patternDistortion(mesh, chart, indexed, anchor3);
}

}  // namespace jz::param

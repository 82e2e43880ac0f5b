#include "surface/surface_curve.h"

#include <algorithm>
#include <cmath>
#include <unordered_set>

#include "core/error.h"
#include "core/natural_spline.h"
#include "core/number_text.h"
#include "surface/triangle_geometry.h"

namespace jz::surface {
namespace {

Vec3 pointOf(const Mesh& mesh, FaceId f, const Vec3& bary) { return mesh.pointAt(f, bary); }

bool shareVertex(const Mesh& mesh, FaceId a, FaceId b) {
  const auto va = mesh.faceVertices(a), vb = mesh.faceVertices(b);
  for (VertexId x : va)
    for (VertexId y : vb)
      if (x == y) return true;
  return false;
}

// Inserts located midpoints between consecutive samples until they share a face or an edge
// (or, when the curve runs exactly through a vertex, that vertex).
void connect(const Mesh& mesh, const SurfacePoint& a, const SurfacePoint& b, int depth,
             std::vector<SurfacePoint>& out, std::vector<FaceId>* visited, std::size_t index) {
  if (a.face == b.face || sharedEdge(mesh, a.face, b.face)[0] != kInvalid) {
    out.push_back(b);
    return;
  }
  const double gap = glm::length(a.position - b.position);
  if (depth >= 20 || gap < 1e-12) {
    if (shareVertex(mesh, a.face, b.face)) {
      out.push_back(b);
      return;
    }
    throw Error(ErrorCode::PatternDoesNotFit,
                "the curve jumps between samples " + std::to_string(index) + " and " +
                    std::to_string(index + 1) + " (no surface joins them)");
  }
  const Vec3 mid = 0.5 * (a.position + b.position);
  const SurfacePoint m = locateNear(mesh, a.face, mid, gap, visited);
  if (glm::length(m.position - mid) > gap)
    throw Error(ErrorCode::PatternDoesNotFit,
                "the curve jumps across a gap between samples " + std::to_string(index) +
                    " and " + std::to_string(index + 1));
  connect(mesh, a, m, depth + 1, out, visited, index);
  connect(mesh, m, b, depth + 1, out, visited, index);
}

SurfaceCurve finish(const Mesh& mesh, const std::vector<SurfacePoint>& located, bool closed,
                    std::vector<FaceId>* visited) {
  SurfaceCurve c;
  c.closed = closed;
  c.samples.push_back(located.front());
  for (std::size_t i = 1; i < located.size(); ++i)
    connect(mesh, c.samples.back(), located[i], 0, c.samples, visited, i - 1);
  if (closed && located.size() > 1) {
    // The closing segment, from the last sample back to the first (not repeated).
    std::vector<SurfacePoint> tail;
    connect(mesh, c.samples.back(), c.samples.front(), 0, tail, visited, located.size() - 1);
    tail.pop_back();
    c.samples.insert(c.samples.end(), tail.begin(), tail.end());
  }
  c.arcLength.resize(c.samples.size(), 0.0);
  for (std::size_t i = 1; i < c.samples.size(); ++i)
    c.arcLength[i] = c.arcLength[i - 1] + glm::length(c.samples[i].position - c.samples[i - 1].position);
  return c;
}

}  // namespace

double SurfaceCurve::length() const {
  if (samples.empty()) return 0;
  double l = arcLength.back();
  if (closed) l += glm::length(samples.front().position - samples.back().position);
  return l;
}

std::size_t SurfaceCurve::sampleAt(double s) const {
  JZ_ASSERT(!samples.empty(), "empty curve");
  const auto it = std::lower_bound(arcLength.begin(), arcLength.end(), s);
  if (it == arcLength.end()) return samples.size() - 1;
  const std::size_t i = std::size_t(it - arcLength.begin());
  if (i > 0 && s - arcLength[i - 1] < arcLength[i] - s) return i - 1;
  return i;
}

std::array<VertexId, 2> sharedEdge(const Mesh& mesh, FaceId a, FaceId b) {
  const auto n = mesh.faceNeighbors(a);
  const auto v = mesh.faceVertices(a);
  for (int k = 0; k < 3; ++k)
    if (n[k] == b && b != kInvalid) return {v[k], v[(k + 1) % 3]};
  return {kInvalid, kInvalid};
}

SurfacePoint locateNear(const Mesh& mesh, FaceId start, const Vec3& p, double radius,
                        std::vector<FaceId>* visited) {
  JZ_ASSERT(start >= 0 && std::size_t(start) < mesh.faceCount(), "start face out of range");
  {
    // At least the start face's own size: the face holding p may be round a vertex from it.
    const auto q = mesh.facePositions(start);
    for (int k = 0; k < 3; ++k) radius = std::max(radius, glm::length(q[k] - q[(k + 1) % 3]));
  }
  SurfacePoint best;
  double bestD = std::numeric_limits<double>::max();
  std::unordered_set<FaceId> seen{start};
  std::vector<FaceId> stack{start};
  while (!stack.empty()) {
    const FaceId f = stack.back();
    stack.pop_back();
    if (visited) visited->push_back(f);
    const auto q = mesh.facePositions(f);
    Vec3 bary;
    const Vec3 c = closestPointOnTriangle(p, q[0], q[1], q[2], &bary);
    const double d = glm::length(c - p);
    if (d < bestD || (d == bestD && f < best.face)) bestD = d, best = {f, bary, c};
    if (d > radius && f != start) continue;
    for (FaceId g : mesh.faceNeighbors(f))
      if (g != kInvalid && !mesh.isDeleted(g) && seen.insert(g).second) stack.push_back(g);
  }
  return best;
}

std::vector<Vec3> sampleSpline3(const std::vector<Vec3>& points, bool closed, double spacing,
                                std::vector<std::size_t>* controlSample) {
  JZ_ASSERT(points.size() >= 2 && spacing > 0, "spline needs 2 points and a spacing");
  const std::size_t n = points.size();
  std::vector<Vec3> y;
  std::size_t first = 0;  // index in y of points[0]
  if (closed) {
    // Periodic padding: three points either side make the ends' natural condition negligible.
    const std::size_t pad = std::min<std::size_t>(3, n);
    for (std::size_t i = 0; i < pad; ++i) y.push_back(points[(n - pad + i) % n]);
    first = pad;
    for (std::size_t i = 0; i <= n + pad; ++i) y.push_back(points[i % n]);
  } else {
    y = points;
  }
  const NaturalSpline<Vec3> spline(std::move(y));
  const std::vector<double>& t = spline.knots();
  std::vector<Vec3> out;
  const std::size_t segments = closed ? n : n - 1;
  for (std::size_t s = 0; s < segments; ++s) {
    const std::size_t i = first + s;
    if (controlSample) controlSample->push_back(out.size());
    const int k = std::max(1, int(std::ceil((t[i + 1] - t[i]) / spacing)));
    for (int j = 0; j < k; ++j) out.push_back(spline.atSegment(i, t[i] + (t[i + 1] - t[i]) * j / k));
  }
  if (!closed) {
    if (controlSample) controlSample->push_back(out.size());
    out.push_back(points.back());
  }
  return out;
}

SurfaceCurve sampleSurfaceCurve(const Mesh& mesh, const std::vector<SurfacePoint>& controls,
                                bool closed, const CurveOptions& options,
                                std::vector<FaceId>* visited) {
  const std::size_t need = closed ? 3 : 2;
  if (controls.size() < need)
    throw Error(ErrorCode::InvalidArgument, std::string(closed ? "a closed curve" : "a curve") +
                                                " needs at least " + std::to_string(need) +
                                                " points, got " + std::to_string(controls.size()));
  std::vector<SurfacePoint> ctrl = controls;
  double edgeSum = 0;
  int edgeCount = 0;
  for (std::size_t i = 0; i < ctrl.size(); ++i) {
    SurfacePoint& c = ctrl[i];
    if (c.face < 0 || std::size_t(c.face) >= mesh.faceCount() || mesh.isDeleted(c.face))
      throw Error(ErrorCode::InvalidArgument, "curve point " + std::to_string(i) + ": face " +
                                                  std::to_string(c.face) + " is not a face of the mesh");
    // Weights written with a few digits sum to 1 only roughly: normalized, the point lies
    // exactly in its face's plane.
    const double sum = c.bary.x + c.bary.y + c.bary.z;
    if (!(sum > 0) || c.bary.x < 0 || c.bary.y < 0 || c.bary.z < 0)
      throw Error(ErrorCode::InvalidArgument, "curve point " + std::to_string(i) + ": barycentric weights must be >= 0 with a positive sum");
    c.bary /= sum;
    c.position = pointOf(mesh, c.face, c.bary);
    const auto p = mesh.facePositions(c.face);
    for (int k = 0; k < 3; ++k, ++edgeCount) edgeSum += glm::length(p[k] - p[(k + 1) % 3]);
  }
  for (std::size_t i = 0; i < ctrl.size(); ++i) {
    const std::size_t j = (i + 1) % ctrl.size();
    if (j == 0 && !closed) break;
    if (glm::length(ctrl[i].position - ctrl[j].position) <= 1e-9 * (1 + glm::length(ctrl[i].position)))
      throw Error(ErrorCode::InvalidArgument, "curve points " + std::to_string(i) + " and " +
                                                  std::to_string(j) + " coincide");
  }
  const double spacing = options.spacing > 0 ? options.spacing : 0.25 * edgeSum / edgeCount;
  std::vector<Vec3> pos;
  for (const auto& c : ctrl) pos.push_back(c.position);
  std::vector<std::size_t> controlSample;
  const std::vector<Vec3> pts = sampleSpline3(pos, closed, spacing, &controlSample);
  std::vector<SurfacePoint> located;
  located.reserve(pts.size());
  std::size_t seg = 0;
  for (std::size_t j = 0; j < pts.size(); ++j) {
    while (seg + 1 < controlSample.size() && controlSample[seg + 1] <= j) ++seg;
    if (controlSample[seg] == j && seg < ctrl.size()) {  // the user's point itself
      located.push_back(ctrl[seg]);
      continue;
    }
    const SurfacePoint& prev = located.back();
    const double step = glm::length(pts[j] - prev.position);
    SurfacePoint s = locateNear(mesh, prev.face, pts[j], 2 * step + 2 * spacing, visited);
    const std::size_t next = (seg + 1) % ctrl.size();
    const double limit = options.maxOffSurface > 0
                             ? options.maxOffSurface
                             : 0.25 * glm::length(ctrl[next].position - ctrl[seg].position);
    if (glm::length(s.position - pts[j]) > limit)
      throw Error(ErrorCode::InvalidArgument,
                  "the curve between points " + std::to_string(seg) + " and " + std::to_string(next) +
                      " leaves the surface (a spline point is " + formatNumber(glm::length(s.position - pts[j])) +
                      " from the model); add a point between them");
    located.push_back(s);
  }
  try {
    return finish(mesh, located, closed, visited);
  } catch (const Error& e) {
    throw Error(ErrorCode::InvalidArgument, e.what());
  }
}

SurfaceCurve locatePolyline(const Mesh& mesh, FaceId start, const std::vector<Vec3>& points,
                            bool closed, double tolerance, std::vector<FaceId>* visited) {
  JZ_ASSERT(!points.empty(), "empty polyline");
  std::vector<SurfacePoint> located;
  located.reserve(points.size());
  const auto sp = mesh.facePositions(start);
  double startEdge = 0;
  for (int k = 0; k < 3; ++k) startEdge = std::max(startEdge, glm::length(sp[k] - sp[(k + 1) % 3]));
  const double reach = 1.5 * glm::length(points[0] - (sp[0] + sp[1] + sp[2]) / 3.0) + 2 * startEdge;
  for (std::size_t i = 0; i < points.size(); ++i) {
    SurfacePoint s;
    if (i == 0) {
      s = locateNear(mesh, start, points[0], reach, visited);
    } else {
      const double step = glm::length(points[i] - located.back().position);
      s = locateNear(mesh, located.back().face, points[i], 2 * step + tolerance, visited);
    }
    if (glm::length(s.position - points[i]) > tolerance)
      throw Error(ErrorCode::PatternDoesNotFit,
                  "curve sample " + std::to_string(i) + " is not on the surface (" +
                      formatNumber(glm::length(s.position - points[i])) +
                      " away): it lies in a hole cut by an earlier placement, or across a gap");
    located.push_back(s);
  }
  return finish(mesh, located, closed, visited);
}

std::vector<Vec3> curvePositions(const SurfaceCurve& c) {
  std::vector<Vec3> out;
  out.reserve(c.samples.size());
  for (const auto& s : c.samples) out.push_back(s.position);
  return out;
}

}  // namespace jz::surface

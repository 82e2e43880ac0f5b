#include "scene/mirror.h"

#include <cstdint>
#include <Eigen/Eigenvalues>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <cstdio>
#include <limits>
#include <unordered_map>

#include "core/log.h"
#include "core/number_text.h"
#include "surface/surface_curve.h"
#include "surface/triangle_geometry.h"

namespace jz::scene {
namespace {

std::string fmt(double v) { return formatNumber(v, 3); }

// Uniform grid over the vertices for nearest-vertex queries.
class VertexGrid {
 public:
  explicit VertexGrid(const surface::Mesh& m) : m_(m) {
    const Box3 b = m.bounds();
    lo_ = b.lo;
    hi_ = b.hi;
    const double n = std::max<double>(1.0, double(m.vertexCount()));
    h_ = std::max(b.diagonal() / std::cbrt(n), 1e-12);
    maxRing_ = int(std::ceil(b.diagonal() / h_)) + 1;
    for (std::size_t v = 0; v < m.vertexCount(); ++v) cells_[key(cell(m.position(int(v))))].push_back(int(v));
  }
  // Distance from p to the vertex nearest to p's closest point in the bounding box (exact
  // for p inside the box; for p outside, an upper bound that is good enough to rank planes).
  [[nodiscard]] double nearest(const Vec3& p) const {
    const Vec3 q = glm::clamp(p, lo_, hi_);
    const glm::ivec3 c = cell(q);
    double best = std::numeric_limits<double>::max();
    int bestV = -1;
    for (int r = 0; r <= maxRing_; ++r) {
      // Every vertex outside rings 0..r-1 is at least (r - 1) h from q.
      if (bestV >= 0 && best <= double(r - 1) * h_) break;
      for (int x = -r; x <= r; ++x)
        for (int y = -r; y <= r; ++y)
          for (int z = -r; z <= r; ++z) {
            if (std::max({std::abs(x), std::abs(y), std::abs(z)}) != r) continue;
            const auto it = cells_.find(key(c + glm::ivec3(x, y, z)));
            if (it == cells_.end()) continue;
            for (int v : it->second) {
              const double d = glm::length(m_.position(v) - q);
              if (d < best) best = d, bestV = v;
            }
          }
    }
    return bestV < 0 ? std::numeric_limits<double>::max() : glm::length(m_.position(bestV) - p);
  }

 private:
  [[nodiscard]] glm::ivec3 cell(const Vec3& p) const {
    const Vec3 q = glm::floor((p - lo_) / h_);
    return {int(std::clamp(q.x, -1e6, 1e6)), int(std::clamp(q.y, -1e6, 1e6)), int(std::clamp(q.z, -1e6, 1e6))};
  }
  // Cells are clamped to +-1e6 < 2^20 per axis: 21 bits each, one cell per key (the old
  // product overflowed a signed 64-bit integer, UBSan).
  static std::uint64_t key(const glm::ivec3& c) {
    auto bits = [](int v) { return std::uint64_t(v + (1 << 20)); };
    return bits(c.x) << 42 | bits(c.y) << 21 | bits(c.z);
  }
  const surface::Mesh& m_;
  Vec3 lo_{0}, hi_{0};
  double h_ = 1;
  int maxRing_ = 1;
  std::unordered_map<std::uint64_t, std::vector<int>> cells_;
};

Vec3 centroid(const surface::Mesh& m, surface::FaceId f) {
  const auto p = m.facePositions(f);
  return (p[0] + p[1] + p[2]) / 3.0;
}

// Vertices at an even stride: a mesh symmetric vertex for vertex maps each onto another.
std::vector<Vec3> samples(const surface::Mesh& m, std::size_t count) {
  std::vector<Vec3> out;
  const std::size_t n = m.vertexCount();
  if (n == 0) return out;
  const std::size_t stride = std::max<std::size_t>(1, n / std::max<std::size_t>(count, 1));
  for (std::size_t v = 0; v < n; v += stride) out.push_back(m.position(int(v)));
  return out;
}

// A drawn region's dense samples reflected and put back on the surface: the first by the
// closest point of the whole mesh, each next one by a local search from the previous one
// (the closest point lies within the distance to the previous projection). Returns the
// largest distance from a reflected sample to the surface.
double reflectSamples(const surface::Mesh& base, const MirrorPlane& plane, std::vector<Vec3>& samples) {
  double worst = 0;
  surface::FaceId prevFace = surface::kInvalid;
  Vec3 prev(0);
  for (Vec3& s : samples) {
    const Vec3 r = plane.reflect(s);
    double off = 0;
    if (prevFace == surface::kInvalid) {
      const SurfaceAnchor a = closestSurfacePoint(base, r, &off);
      prevFace = a.face;
      prev = base.pointAt(a.face, a.bary);
    } else {
      const surface::SurfacePoint sp = surface::locateNear(base, prevFace, r, 1.01 * glm::length(r - prev) + 1e-12);
      prevFace = sp.face;
      prev = sp.position;
      off = glm::length(r - prev);
    }
    worst = std::max(worst, off);
    s = prev;
  }
  return worst;
}

}  // namespace

double symmetryError(const surface::Mesh& base, const MirrorPlane& plane, std::size_t count) {
  const VertexGrid grid(base);
  const std::vector<Vec3> s = samples(base, count);
  if (s.empty()) return 0;
  double sum = 0;
  for (const Vec3& p : s) sum += grid.nearest(plane.reflect(p));
  return sum / double(s.size());
}

MirrorPlane resolveMirrorPlane(const MirrorSpec& spec, const surface::Mesh& base) {
  const double diag = base.bounds().diagonal();
  if (spec.plane == MirrorPlaneKind::Given) {
    const double len = glm::length(spec.normal);
    JZ_ASSERT(len > 0 && std::isfinite(len), "mirror.normal is checked by scene::validate");
    MirrorPlane p{spec.point, spec.normal / len, "the given plane", 0};
    p.symmetryError = symmetryError(base, p) / std::max(diag, 1e-300);
    return p;
  }
  // Area-weighted mean and covariance of the face centroids.
  double total = 0;
  Vec3 mean(0);
  for (std::size_t f = 0; f < base.faceCount(); ++f) {
    if (base.isDeleted(surface::FaceId(f))) continue;
    const double a = base.faceArea(surface::FaceId(f));
    total += a;
    mean += a * centroid(base, surface::FaceId(f));
  }
  if (!(total > 0)) throw Error(ErrorCode::InvalidArgument, "mirror: the mesh has no area");
  mean /= total;
  Eigen::Matrix3d cov = Eigen::Matrix3d::Zero();
  for (std::size_t f = 0; f < base.faceCount(); ++f) {
    if (base.isDeleted(surface::FaceId(f))) continue;
    const double a = base.faceArea(surface::FaceId(f));
    const Vec3 d = centroid(base, surface::FaceId(f)) - mean;
    const Eigen::Vector3d e(d.x, d.y, d.z);
    cov += a * e * e.transpose();
  }
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(cov / total);
  auto axis = [&](int i) {  // 0 = largest eigenvalue (eigen sorts ascending)
    const Eigen::Vector3d v = eig.eigenvectors().col(2 - i);
    return glm::normalize(Vec3(v.x(), v.y(), v.z()));
  };
  if (spec.plane == MirrorPlaneKind::Principal) {
    JZ_ASSERT(spec.axis >= 0 && spec.axis <= 2, "mirror.axis is checked by scene::validate");
    MirrorPlane p{mean, axis(spec.axis), "principal plane " + std::to_string(spec.axis) + " (normal to principal axis " + std::to_string(spec.axis) + ")", 0};
    p.symmetryError = symmetryError(base, p) / std::max(diag, 1e-300);
    return p;
  }
  MirrorPlane best;
  best.symmetryError = std::numeric_limits<double>::max();
  for (int i = 0; i < 3; ++i) {
    MirrorPlane p{mean, axis(i), "", 0};
    p.symmetryError = symmetryError(base, p) / std::max(diag, 1e-300);
    if (p.symmetryError < best.symmetryError) {
      best = p;
      best.how = "principal plane " + std::to_string(i) + " (auto: the most symmetric of the three, error " +
                 fmt(100 * p.symmetryError) + "% of the diagonal)";
    }
  }
  return best;
}

SurfaceAnchor closestSurfacePoint(const surface::Mesh& mesh, const Vec3& p, double* distance) {
  SurfaceAnchor best{surface::kInvalid, Vec3(1.0 / 3)};
  double bestD = std::numeric_limits<double>::max();
  for (std::size_t f = 0; f < mesh.faceCount(); ++f) {
    if (mesh.isDeleted(surface::FaceId(f))) continue;
    const auto q = mesh.facePositions(surface::FaceId(f));
    Vec3 bary;
    const double d = glm::length(p - surface::closestPointOnTriangle(p, q[0], q[1], q[2], &bary));
    if (d < bestD) bestD = d, best = {surface::FaceId(f), bary};
  }
  if (distance) *distance = bestD;
  return best;
}

PlacementRef ExpandedScene::documentRef(std::size_t k, const std::string& pattern) const {
  if (k >= origin.size()) return {k, false, pattern};
  return {origin[k].placement, origin[k].partner, pattern};
}

std::string ExpandedScene::name(std::size_t k) const { return documentRef(k).name(); }

std::string ExpandedScene::overlapCause(std::size_t k, const Error& e) const {
  if (k == 0 || k >= origin.size() || !origin[k].partner) return "";
  const std::size_t j = k - 1;  // expandPlacement puts the partner right after its original
  if (origin[j].partner || origin[j].placement != origin[k].placement) return "";
  const auto& blockers = e.context().blockers;
  if (std::none_of(blockers.begin(), blockers.end(), [&](const PlacementRef& b) { return b.index == j; })) return "";
  const auto& plane = planes[origin[k].placement];
  const double d = k < planeDistance.size() ? planeDistance[k] : 0;
  return "it overlaps its original, placement " + std::to_string(origin[k].placement) + ": its anchor is " +
         fmt(d) + " from the mirror plane" + (plane ? " (" + plane->how + ")" : "") +
         ", so the two cuts are " + fmt(2 * d) +
         " apart and meet; move the anchor farther from the plane or scale the pattern down";
}

Error ExpandedScene::toDocument(const Error& e) const {
  // A partner in its original's way says so first, before the engine's message.
  const auto& at = e.context().placement;
  const std::string cause = at ? overlapCause(at->index, e) : "";
  Error out = cause.empty() ? e : Error(e.code(), cause + "; " + e.message(), e.context());
  out.mapPlacements([this](const PlacementRef& r) { return documentRef(r.index, r.pattern); });
  return out;
}

void expandPlacement(ExpandedScene& x, const Placement& entry, std::size_t i, const SurfaceAnchor& a,
                     const surface::Mesh& base) {
  Placement p = entry;
  p.mirror.reset();
  if (!entry.mirror) {
    x.scene.placements.push_back(p);
    x.anchors.push_back(a);
    x.origin.push_back({i, false});
    x.planes.emplace_back();
    x.planeDistance.push_back(0);
    return;
  }
  const PlacementRef self{i, false, {}}, partner{i, true, {}};
  auto fail = [&](ErrorCode code, const std::string& what, const PlacementRef& who) {
    ErrorContext c;
    c.placement = who;
    throw Error(code, what, std::move(c));
  };
  MirrorPlane plane;
  try {
    plane = resolveMirrorPlane(*entry.mirror, base);
  } catch (Error& e) {
    e.atPlacement(self);
    throw;
  }
  const double diag = base.bounds().diagonal();
  if (a.face < 0 || std::size_t(a.face) >= base.faceCount())
    fail(ErrorCode::InvalidArgument, "anchor face " + std::to_string(a.face) + " is not a face of the mesh", self);
  const Vec3 point = base.pointAt(a.face, a.bary);
  const Vec3 reflected = plane.reflect(point);
  double off = 0;
  const SurfaceAnchor pa = closestSurfacePoint(base, reflected, &off);
  if (glm::length(reflected - point) < 1e-6 * diag)
    fail(ErrorCode::PatternDoesNotFit, "its anchor lies on the mirror plane (" + plane.how +
                                           "), so the partner would cut the same place; move the anchor off the "
                                           "plane or drop \"mirror\"",
         partner);
  if (off > 0.05 * diag)
    fail(ErrorCode::PatternDoesNotFit,
         "the mirrored anchor lies " + fmt(off) + " from the surface (" + fmt(100 * off / diag) +
             "% of the diagonal): the model is not symmetric about " + plane.how +
             "; give the plane (\"mirror\": {\"plane\": \"given\", ...})",
         partner);
  log::info("placement ", i, " (", p.pattern, "): mirrored in ", plane.how, " (point ", plane.point.x, " ", plane.point.y, " ",
            plane.point.z, ", normal ", plane.normal.x, " ", plane.normal.y, " ", plane.normal.z,
            "); partner anchor on face ", pa.face, ", ", off, " from the reflected point");
  Placement q = p;
  q.anchor.pixel.reset();
  q.anchor.surface = pa;
  // A drawn region (strip curve, boundary) is reflected too: its dense samples, put back on
  // the surface one by one; its surface control points likewise (pixel ones have no
  // partner on screen: the samples carry the partner's curve).
  if (p.region.mode == RegionMode::Strip || p.region.mode == RegionMode::Boundary) {
    const double curveOff = reflectSamples(base, plane, q.region.samples);
    if (curveOff > 0.05 * diag)
      fail(ErrorCode::PatternDoesNotFit,
           std::string("its mirrored ") + (p.region.mode == RegionMode::Strip ? "region.curve" : "region.boundary") +
               " runs up to " + fmt(curveOff) + " from the surface (" + fmt(100 * curveOff / diag) +
               "% of the diagonal): the model is not symmetric about " + plane.how,
           partner);
    for (auto* list : {&q.region.curve, &q.region.boundary}) {
      if (!list->empty() && list->front().pixel) {
        list->clear();
        continue;
      }
      for (Anchor& c : *list) {
        if (!c.surface) continue;
        c.surface = closestSurfacePoint(base, plane.reflect(base.pointAt(c.surface->face, c.surface->bary)));
      }
    }
  }
  q.rotationDeg = -p.rotationDeg;
  q.mirrored = !p.mirrored;
  q.mirrorOf = MirrorImage{plane.point, plane.normal};
  p.hasPartner = true;
  x.scene.placements.push_back(p);
  x.anchors.push_back(a);
  x.origin.push_back({i, false});
  x.scene.placements.push_back(q);
  x.anchors.push_back(pa);
  x.origin.push_back({i, true});
  x.planes.push_back(plane);
  const double d = std::abs(glm::dot(point - plane.point, plane.normal));
  x.planeDistance.push_back(d);
  x.planeDistance.push_back(d);
}

ExpandedScene expandMirrors(const Scene& doc, const surface::Mesh& base,
                            const std::vector<SurfaceAnchor>& anchors) {
  JZ_ASSERT(anchors.size() == doc.placements.size(), "one anchor per placement");
  ExpandedScene x;
  x.scene = doc;
  x.scene.placements.clear();
  for (std::size_t i = 0; i < doc.placements.size(); ++i)
    expandPlacement(x, doc.placements[i], i, anchors[i], base);
  return x;
}

}  // namespace jz::scene

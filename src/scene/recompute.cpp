#include "scene/recompute.h"

#include "core/error.h"
#include "surface/triangle_geometry.h"

namespace jz::scene {
namespace {

// Finds the anchor again in the current mesh: among the faces that came from the anchor's
// base face, the one closest to the anchor's 3D point.
SurfaceAnchor carryAnchor(const surface::Mesh& base, const surface::Mesh& current,
                          const std::vector<surface::FaceId>& faceSource, const SurfaceAnchor& a) {
  if (a.face < 0 || std::size_t(a.face) >= base.faceCount())
    throw Error(ErrorCode::InvalidArgument, "anchor face " + std::to_string(a.face) +
                                                " is not a face of the mesh (" +
                                                std::to_string(base.faceCount()) + " faces)");
  const auto bp = base.facePositions(a.face);
  const Vec3 point = a.bary.x * bp[0] + a.bary.y * bp[1] + a.bary.z * bp[2];
  SurfaceAnchor best{surface::kInvalid, Vec3(0)};
  double bestD = std::numeric_limits<double>::max();
  for (std::size_t f = 0; f < faceSource.size(); ++f) {
    if (faceSource[f] != a.face) continue;
    const auto p = current.facePositions(surface::FaceId(f));
    Vec3 bary;
    const double d = glm::length(point - surface::closestPointOnTriangle(point, p[0], p[1], p[2], &bary));
    if (d < bestD) bestD = d, best = {surface::FaceId(f), bary};
  }
  const double tol = 1e-9 * base.bounds().diagonal();
  if (best.face == surface::kInvalid || bestD > tol)
    throw Error(ErrorCode::PatternDoesNotFit, "its anchor lies in a hole cut by an earlier placement");
  return best;
}

}  // namespace

RecomputeResult recompute(const surface::Mesh& base, const Scene& scene,
                          const std::vector<SurfaceAnchor>& anchors,
                          const RecomputeOptions& recomputeOptions) {
  JZ_ASSERT(anchors.size() == scene.placements.size(), "one anchor per placement");
  RecomputeResult r;
  r.mesh = editableCopy(base);
  r.faceSource.resize(base.faceCount());
  for (std::size_t f = 0; f < base.faceCount(); ++f) r.faceSource[f] = surface::FaceId(f);
  PlaceOptions options;
  options.up = scene.camera.screenUp();
  for (std::size_t i = 0; i < scene.placements.size(); ++i) {
    const Placement& p = scene.placements[i];
    try {
      const SurfaceAnchor a = carryAnchor(base, r.mesh, r.faceSource, anchors[i]);
      if (recomputeOptions.distanceField) {
        const auto fp = r.mesh.facePositions(a.face);
        options.distance = recomputeOptions.distanceField(
            r.mesh, a.bary.x * fp[0] + a.bary.y * fp[1] + a.bary.z * fp[2]);
      }
      std::vector<surface::FaceId> step;
      r.reports.push_back(placePatternInPlace(r.mesh, p, a, options, &step));
      for (surface::FaceId& f : step) f = r.faceSource[f];
      r.faceSource = std::move(step);
    } catch (const Error& e) {
      throw Error(e.code(), "placement " + std::to_string(i) + " (" + p.pattern + "): " + e.what());
    }
  }
  return r;
}

surface::Mesh editableCopy(const surface::Mesh& base) {
  surface::Mesh m = base;
  // One reservation for the whole scene instead of a reallocation at the first cut.
  m.reserveForEdits(base.faceCount() / 8 + 1024);
  return m;
}

std::vector<std::optional<SurfaceAnchor>> surfaceAnchors(const Scene& scene) {
  std::vector<std::optional<SurfaceAnchor>> out;
  for (const auto& p : scene.placements) out.push_back(p.anchor.surface);
  return out;
}

}  // namespace jz::scene

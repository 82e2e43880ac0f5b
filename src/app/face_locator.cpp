#include "app/face_locator.h"

#include <algorithm>
#include <cmath>

#include "surface/triangle_geometry.h"

namespace jz::app {

FaceLocator::FaceLocator(const surface::Mesh& mesh) : mesh_(mesh) {
  box_ = mesh.bounds();
  const double diag = std::max(box_.diagonal(), 1e-12);
  slack_ = 1e-6 * diag;
  std::size_t live = std::max<std::size_t>(1, mesh.liveFaceCount());
  // About two faces per cell on a surface: cells of the mean edge length.
  const Vec3 size = box_.hi - box_.lo + Vec3(2 * slack_);
  double surfaceArea = 0;
  for (std::size_t f = 0; f < mesh.faceCount(); ++f)
    if (!mesh.isDeleted(surface::FaceId(f))) surfaceArea += mesh.faceArea(surface::FaceId(f));
  cellSize_ = std::max(std::sqrt(2 * surfaceArea / double(live)) * 1.5, diag * 1e-4);
  for (int k = 0; k < 3; ++k) n_[k] = std::clamp(int(std::ceil(size[k] / cellSize_)), 1, 512);
  cells_.assign(std::size_t(n_[0]) * n_[1] * n_[2], {});
  for (std::size_t f = 0; f < mesh.faceCount(); ++f) {
    if (mesh.isDeleted(surface::FaceId(f))) continue;
    const auto p = mesh.facePositions(surface::FaceId(f));
    Vec3 lo = glm::min(p[0], glm::min(p[1], p[2])) - Vec3(slack_);
    Vec3 hi = glm::max(p[0], glm::max(p[1], p[2])) + Vec3(slack_);
    int a[3], b[3];
    for (int k = 0; k < 3; ++k) {
      a[k] = std::clamp(int((lo[k] - box_.lo[k] + slack_) / cellSize_), 0, n_[k] - 1);
      b[k] = std::clamp(int((hi[k] - box_.lo[k] + slack_) / cellSize_), 0, n_[k] - 1);
    }
    for (int z = a[2]; z <= b[2]; ++z)
      for (int y = a[1]; y <= b[1]; ++y)
        for (int x = a[0]; x <= b[0]; ++x) cells_[cell(x, y, z)].push_back(surface::FaceId(f));
  }
}

std::size_t FaceLocator::cell(int x, int y, int z) const {
  return (std::size_t(z) * n_[1] + y) * n_[0] + x;
}

std::optional<scene::SurfaceAnchor> FaceLocator::locate(const Vec3& p) const {
  int c[3];
  for (int k = 0; k < 3; ++k) {
    const double t = (p[k] - box_.lo[k] + slack_) / cellSize_;
    if (t < 0 || t >= n_[k] + 1e-9) return std::nullopt;
    c[k] = std::clamp(int(t), 0, n_[k] - 1);
  }
  std::optional<scene::SurfaceAnchor> best;
  double bestD = std::numeric_limits<double>::max();
  for (surface::FaceId f : cells_[cell(c[0], c[1], c[2])]) {
    const auto q = mesh_.facePositions(f);
    Vec3 bary;
    const double d = glm::length(p - surface::closestPointOnTriangle(p, q[0], q[1], q[2], &bary));
    if (d < bestD) bestD = d, best = scene::SurfaceAnchor{f, bary};
  }
  if (!best || bestD > 1e3 * slack_) return std::nullopt;
  return best;
}

Vec3 anchorPoint(const surface::Mesh& mesh, const scene::SurfaceAnchor& a) {
  return mesh.pointAt(a.face, a.bary);
}

std::optional<scene::SurfaceAnchor> liveAnchor(const surface::Mesh& base, const surface::Mesh& live,
                                               const FaceLocator& liveLocator,
                                               const scene::SurfaceAnchor& anchor) {
  if (anchor.face < 0 || std::size_t(anchor.face) >= base.faceCount()) return std::nullopt;
  if (std::size_t(anchor.face) < live.faceCount() && !live.isDeleted(anchor.face) &&
      live.facePositions(anchor.face) == base.facePositions(anchor.face))
    return anchor;
  return liveLocator.locate(anchorPoint(base, anchor));
}

}  // namespace jz::app

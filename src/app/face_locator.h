#pragma once
// Finds the base-mesh face under a surface point. The viewer picks faces of the live (cut)
// mesh, but a placement's anchor is a face of the base mesh (scene::SurfaceAnchor): every live
// face lies inside one base face, so the base face closest to the picked point is its source.
// A uniform grid of face boxes makes a query O(1) on average instead of O(faces).
#include <optional>
#include <vector>

#include "scene/scene.h"
#include "surface/mesh.h"

namespace jz::app {

class FaceLocator {
 public:
  explicit FaceLocator(const surface::Mesh& mesh);
  /// The face nearest to p among the faces whose box (grown by a little) holds p, with p's
  /// barycentric coordinates on it; nullopt when no face is near.
  [[nodiscard]] std::optional<scene::SurfaceAnchor> locate(const Vec3& p) const;

 private:
  [[nodiscard]] std::size_t cell(int x, int y, int z) const;
  const surface::Mesh& mesh_;
  Box3 box_;
  int n_[3] = {1, 1, 1};
  double cellSize_ = 1;
  double slack_ = 0;
  std::vector<std::vector<surface::FaceId>> cells_;
};

/// anchor (a face of base) as a face of live with barycentric coordinates there: live face
/// anchor.face itself when it is still the same triangle, else the live face nearest to the
/// anchor's point (liveLocator over live). nullopt when it lies in a hole.
std::optional<scene::SurfaceAnchor> liveAnchor(const surface::Mesh& base, const surface::Mesh& live,
                                               const FaceLocator& liveLocator,
                                               const scene::SurfaceAnchor& anchor);

/// The point of a surface anchor on mesh.
Vec3 anchorPoint(const surface::Mesh& mesh, const scene::SurfaceAnchor& a);

}  // namespace jz::app

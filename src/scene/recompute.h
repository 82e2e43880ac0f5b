#pragma once
// Scene -> cut mesh from scratch: every placement in order, each cut into the result of the
// previous ones (a fresh scene::Engine). The reference the incremental engine is tested against.
#include <functional>
#include <vector>

#include "scene/place_pattern.h"
#include "scene/scene.h"

namespace jz::scene {

struct RecomputeResult {
  surface::Mesh mesh;
  std::vector<surface::FaceId> faceSource;  // result face -> base mesh face
  std::vector<PlaceReport> reports;         // one per placement
};

struct RecomputeOptions {
  /// Per placement: distances of the current mesh's faces from the anchor point, for region
  /// growth. Empty = the CPU twin per visited face (what the compute policy picks on
  /// lavapipe); the GPU kernel (gpu/gpu_face_distance.h) plugs in here on a real GPU.
  std::function<surface::FaceDistanceFn(const surface::Mesh&, const Vec3& centre)> distanceField;
};

/// anchors[i] is placement i's anchor on the *base* mesh (pixel anchors already resolved by
/// reverse projection). Anchors are carried through earlier cuts by the face-source map.
/// Throws jz::Error naming the placement ("placement 2 (eye1): ...") on failure; the base
/// mesh is never modified.
RecomputeResult recompute(const surface::Mesh& base, const Scene& scene,
                          const std::vector<SurfaceAnchor>& anchors,
                          const RecomputeOptions& options = {});

/// The working copy recompute cuts into: base with room reserved for the new faces, so the
/// in-place cuts append without reallocating the mesh's arrays (benchmarks use it too).
surface::Mesh editableCopy(const surface::Mesh& base);

}  // namespace jz::scene

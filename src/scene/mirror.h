#pragma once
// Mirrored placements: a placement that names a mirror plane is one entry in the
// document and two cuts on the model. Before the engine runs, expandMirrors turns the document
// into plain placements: each mirrored entry is followed by its partner, whose anchor is the
// entry's anchor point reflected in the plane and put back on the surface (closest point),
// whose rotation is mirrored (-rotation) and whose pattern is reflected (x -> -x). Editing the
// entry edits both, save/load keeps one entry, and errors name "placement 0 (mirror partner)"
// (ErrorContext::placement, moved to the document's numbering by ExpandedScene::toDocument).
//
// A strip or boundary placement's partner also gets its region's curve reflected: the dense
// samples (RegionSpec::samples) and surface control points, each put back on the surface
// (closest point), so that the partner's region lies along the reflected curve. The engine cuts
// a partner (Placement::mirrorOf) as its original's laid-out pattern reflected into the
// partner's region (scene/mirror_layout.h), whatever the region kind; its own layout
// (x -> -x, -rotation, below) is what previews and the readouts on the base mesh use.
//
// Why x -> -x with -rotation is the mirror image: the chart frame at an anchor is (right, up)
// with up the camera's screen up projected on the tangent plane and right = up x normal. A
// reflection R keeps up (when the plane contains it, as a left-right plane does) and maps the
// outward normal to the partner's outward normal, but R(a) x R(b) = -R(a x b): the partner's
// right is -R(right). So R(u right + v up) = -u right' + v up', and R Rot(t) = Rot(-t) R.
#include <optional>
#include <string>
#include <vector>

#include "core/error.h"
#include "scene/scene.h"
#include "surface/mesh.h"

namespace jz::scene {

struct MirrorPlane {
  Vec3 point{0};
  Vec3 normal{1, 0, 0};      // unit
  std::string how;           // e.g. "principal plane 2 of 3 (auto: most symmetric, error 0.3% of the diagonal)"
  double symmetryError = 0;  // symmetryError() / the bounding box diagonal
  [[nodiscard]] Vec3 reflect(const Vec3& p) const {
    return p - 2.0 * glm::dot(p - point, normal) * normal;
  }
};

/// The plane of spec (checked by scene::validate) on base. Given: spec.point and spec.normal
/// (normalized). Principal: through the area centroid, normal to principal axis spec.axis of
/// the area-weighted covariance of the surface (0 = largest spread). Auto: the principal
/// plane with the smallest symmetry error (a symmetry detection restricted to the principal
/// planes: mean distance from reflected vertices to the nearest vertex).
MirrorPlane resolveMirrorPlane(const MirrorSpec& spec, const surface::Mesh& base);

/// Mean distance (model units) from up to `samples` reflected vertices (an even stride) to the
/// nearest vertex of base: 0 for a mesh that is symmetric about the plane vertex for vertex.
double symmetryError(const surface::Mesh& base, const MirrorPlane& plane, std::size_t samples = 400);

/// Closest point of the mesh to p (every live face; O(faces)).
SurfaceAnchor closestSurfacePoint(const surface::Mesh& mesh, const Vec3& p, double* distance = nullptr);

struct PlacementOrigin {
  std::size_t placement = 0;  // index in the document
  bool partner = false;       // the mirror partner of that placement
};

struct ExpandedScene {
  Scene scene;                             // plain placements only (no mirror set)
  std::vector<SurfaceAnchor> anchors;      // one per expanded placement, on the base mesh
  std::vector<PlacementOrigin> origin;     // one per expanded placement
  std::vector<std::optional<MirrorPlane>> planes;  // one per document placement
  /// One per expanded placement: a mirrored entry's (and its partner's) anchor distance from
  /// the mirror plane, model units; 0 for the others.
  std::vector<double> planeDistance;
  /// Expanded placement k as the document numbers it (pattern as given).
  [[nodiscard]] PlacementRef documentRef(std::size_t k, const std::string& pattern = {}) const;
  /// "placement 3" or "placement 3 (mirror partner)".
  [[nodiscard]] std::string name(std::size_t expanded) const;
  /// When expanded placement k is a mirror partner and e (the engine's, in the expanded
  /// numbering) names its own original among the placements in its way, the cause a user can
  /// act on: "it overlaps its original, placement i: its anchor is 0.012 from the mirror
  /// plane ..."; empty otherwise.
  [[nodiscard]] std::string overlapCause(std::size_t k, const Error& e) const;
  /// e with the placements it names (the engine's: the failing one and those in its way)
  /// moved from the expanded numbering to the document's, and a partner's overlapCause put
  /// first in its message; its other fields as they were.
  [[nodiscard]] Error toDocument(const Error& e) const;
};

/// Appends document placement i (entry, its anchor on base) to x: itself, and its partner
/// when it names a mirror plane (x.planes gets one entry either way). Throws jz::Error whose
/// context names the entry ("placement i: ...") or its partner ("placement i (mirror
/// partner): ...") when the plane cannot be found, or the reflected anchor or region is far
/// from the surface (the model is not symmetric about the plane) or the anchor lies on the
/// plane; x is as it was then.
void expandPlacement(ExpandedScene& x, const Placement& entry, std::size_t i, const SurfaceAnchor& anchor,
                     const surface::Mesh& base);

/// anchors[i]: document placement i's anchor on base (pixel anchors resolved). Every entry
/// through expandPlacement; throws as it does.
ExpandedScene expandMirrors(const Scene& doc, const surface::Mesh& base,
                            const std::vector<SurfaceAnchor>& anchors);

}  // namespace jz::scene

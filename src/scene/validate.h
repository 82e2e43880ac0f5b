#pragma once
// The one gate of the document: every check of a scene's values that needs no mesh, made in
// one place for every way a document is made (the scene reader, the viewer's edits, the Python
// module through the reader, scenes built in code). The reader calls it as it reads, so that a
// file's error names the file and the key before any mesh is loaded; the engine calls it on
// each placement it has not seen, so that a scene built in code is held to the same rules.
// What passes becomes a ValidPlacement: the form every later stage takes (the engine,
// preparePlacement, the pattern's input), none of which checks these values again.
//
// What the reader alone checks is the file's shape: JSON types, unknown keys, keys that go
// only with another ("region.width" only with mode strip) and keys a file must give (an
// anchor; the engine takes anchors resolved, so a scene built in code need not have one).
//
// Errors are jz::Error(InvalidArgument) with the key path as a field (ErrorContext::key),
// relative to the placement ("scale", "region.k", "params.n"); validate(const Scene&) and
// the engine add the placement's index, the reader the file.
#include <string>

#include "pattern/param_schema.h"
#include "scene/scene.h"
#include "surface/strip_region.h"
#include "view/camera.h"

namespace jz::scene {

class ValidPlacement;

/// Checks p's values: a known pattern; each given parameter known, finite, in its range and
/// whole if a count; an SVG file only with pattern "svg", which needs one (or its design);
/// the mirror's axis (0, 1, 2) or given plane (a finite point, a non-zero normal); finite
/// points, and none with a drawn region; an anchor that is one pixel or one surface point
/// (face >= 0, barycentric weights >= 0 summing to 1); scale > 0; finite rotation; the
/// region's values (circle: k in [1, 10]; strip: a pattern that follows a curve, width > 0,
/// >= 2 curve points; boundary: >= 3 points and no distance; curve points all of one kind; a
/// region given by its resolved samples alone, as a mirror partner is, needs no points).
/// With camera, pixels lie in its viewport. Throws jz::Error(InvalidArgument) whose context
/// has the key below the placement.
ValidPlacement validate(const Placement& p, const Camera* camera = nullptr);

/// A placement that passed validate, with its parameters resolved against its pattern's
/// schema. Made only by validate.
class ValidPlacement {
 public:
  [[nodiscard]] const Placement& placement() const { return placement_; }
  [[nodiscard]] const pattern::PatternInfo& info() const { return *info_; }
  /// Every parameter of the pattern: the given ones (in range, counts whole) and defaults.
  [[nodiscard]] const pattern::Params& params() const { return params_; }
  /// The distance region growth measures: the mode's default resolved (Euclidean for
  /// circles, geodesic for strips; boundaries do not measure one).
  [[nodiscard]] surface::RegionDistance distance() const { return distance_; }
  /// True when the region is not the paper's Euclidean circle: a strip, a drawn boundary or
  /// a geodesic circle (scene/curve_placement.h builds those).
  [[nodiscard]] bool drawnOrGeodesic() const {
    return placement_.region.mode != RegionMode::Circle || distance_ == surface::RegionDistance::Geodesic;
  }

 private:
  friend ValidPlacement validate(const Placement& p, const Camera* camera);
  ValidPlacement() = default;
  Placement placement_;
  const pattern::PatternInfo* info_ = nullptr;
  pattern::Params params_;
  surface::RegionDistance distance_ = surface::RegionDistance::Euclidean;
};


/// An anchor's values: one pixel or one surface point, not both (neither: no anchor, which
/// only a file must give); a finite pixel; face >= 0; barycentric weights >= 0 that sum to 1.
/// The key is below the anchor ("face", "barycentric"; none for the pair): Error::under
/// says where it sits.
void validate(const Anchor& a);

/// A placement's scale (an animation key's too): > 0 and finite. Throws like validate,
/// without key.
void validateScale(double scale);

/// One parameter value of pattern info as a placement's params.NAME (an animation key's
/// value too): known, finite, in range, whole for a count. Throws like validate, without key.
void validateParam(const pattern::PatternInfo& info, const std::string& name, double value);

/// The camera's values: viewport [16, 16384] pixels, fov_deg in (1, 170), 0 < near < far, eye
/// not on target, up not along the view. Keys "camera.width", "camera.fov_deg", ...
void validate(const Camera& camera);

/// The whole document: its camera, then each placement with the camera (the error names the
/// placement by index, e.g. key path "placements[0].scale").
void validate(const Scene& s);

}  // namespace jz::scene

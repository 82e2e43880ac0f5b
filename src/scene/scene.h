#pragma once
// The document: a base mesh plus an ordered list of placements. The cut mesh is a function of
// these (docs/architecture.md), so save/load, undo and animation share one mechanism;
// scene::Engine gets from one document to the next by re-cutting only what changed.
#include <algorithm>
#include <filesystem>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "core/math.h"
#include "surface/mesh.h"
#include "view/camera.h"
#include "view/look.h"

namespace jz::pattern {
struct SvgDesign;
}

namespace jz::scene {

/// A screen-space anchor: pixel (x = column, y = row from the top) of the scene camera's
/// viewport. Resolved by reverse projection through the depth buffer (render module).
struct PixelAnchor {
  double x = 0;
  double y = 0;
  bool operator==(const PixelAnchor&) const = default;
};

/// A surface anchor: a face of the base mesh and barycentric coordinates in it, relative to
/// the face's vertices in surface::Mesh::faceVertices' order (the one `jianzhi pick` prints).
struct SurfaceAnchor {
  surface::FaceId face = 0;
  Vec3 bary{1.0 / 3.0};
  bool operator==(const SurfaceAnchor&) const = default;
};

struct Anchor {
  std::optional<PixelAnchor> pixel;      // exactly one of the two is set
  std::optional<SurfaceAnchor> surface;
  bool operator==(const Anchor&) const = default;
};

/// How the surface region is found (§4):
///  - Circle (§4.1): faces within T = k * pattern radius of the anchor;
///  - Strip (§4.2, Fig. 8): faces within width/2 of a curve drawn on the model (its points
///    in `curve`); the pattern's central line (crescent-bars) or spline (free-line) is the
///    curve's image in the chart; the anchor (default: the curve's first point) only says
///    where on the model the curve is looked up;
///  - Boundary (§4.2, Fig. 4b): faces inside a closed curve (`boundary`) around the seed
///    face, which is the placement's anchor; crescent-region fills the region's chart.
enum class RegionMode { Circle, Strip, Boundary };

/// How a circle or strip region measures distance: the paper's 3D distance, or along the
/// surface (heat method); ModeDefault is Euclidean for circles and geodesic for strips
/// (docs/regions.md says why).
enum class RegionDistance { ModeDefault, Euclidean, Geodesic };

/// The plane of a mirrored pair (scene/mirror.h): Auto, of the model's three principal planes
/// (through its area centroid), the one it is most symmetric about; Principal, the plane whose
/// normal is principal axis `axis` (0 = the axis of largest spread); Given, the plane through
/// point with normal.
enum class MirrorPlaneKind { Auto, Principal, Given };

/// The names scene files use ("circle", "geodesic", "auto", ...); RegionDistance::ModeDefault
/// has none (the key is left out).
std::string_view toString(RegionMode m);
std::string_view toString(RegionDistance d);
std::string_view toString(MirrorPlaneKind k);
std::optional<RegionMode> regionModeNamed(std::string_view name);
std::optional<RegionDistance> regionDistanceNamed(std::string_view name);
std::optional<MirrorPlaneKind> mirrorPlaneNamed(std::string_view name);

/// Curve points are pixels of the scene camera or surface points, like anchors (all of one
/// kind per curve).
struct RegionSpec {
  RegionMode mode = RegionMode::Circle;
  double k = 1.5;  // circle: T = k * pattern radius (the paper's k * l_e / 2), in [1, 10]
  double width = 0;               // strip: w_g, model units
  std::vector<Anchor> curve;      // strip: >= 2 points of the central line
  std::vector<Anchor> boundary;   // boundary: >= 3 points of the closed boundary
  RegionDistance distance = RegionDistance::ModeDefault;  // circle and strip
  /// The camera whose pixels curve, boundary and a pixel seed (the anchor) are; empty = the
  /// scene's camera. A boundary can so be drawn from where it is visible.
  std::optional<Camera> camera;
  /// Filled when the scene is applied (render/stroke_resolver.h, scene/curve_resolution.h), not
  /// read from or written to files: the dense samples of curve / boundary, 3D points on the
  /// base mesh. Placement finds them again on the cut mesh by position.
  std::vector<Vec3> samples;
  bool operator==(const RegionSpec&) const = default;
};

/// The plane a mirror partner reflects its original in (scene/mirror.h; unit normal).
struct MirrorImage {
  Vec3 point{0}, normal{1, 0, 0};
  bool operator==(const MirrorImage&) const = default;
};

struct MirrorSpec {
  MirrorPlaneKind plane = MirrorPlaneKind::Auto;
  int axis = 0;                  // Principal: 0, 1 or 2
  Vec3 point{0}, normal{1, 0, 0};  // Given: a point of the plane and its (non-zero) normal
  bool operator==(const MirrorSpec&) const = default;
};

/// One entry of the document as written: scene/validate.h checks it (the scene reader and the
/// engine both call it) and resolves it into the form every later stage takes.
struct Placement {
  std::string pattern;                 // pattern id (pattern::allPatterns)
  std::map<std::string, double> params;  // as given; missing ones take the schema's defaults
  std::vector<Vec2> points;            // free-line control points etc., pattern units
  Anchor anchor;
  double scale = 1.0;                  // multiplies every length of the pattern
  double rotationDeg = 0.0;            // counter-clockwise as seen on screen
  RegionSpec region;
  /// Pattern "svg": the design file as written in the scene (relative to the scene's folder)
  /// and its geometry, read with the scene (io/svg_reader.h).
  std::string svg;
  std::shared_ptr<const pattern::SvgDesign> svgDesign;
  /// Set: this placement and its mirror partner are one entry (scene/mirror.h expands it).
  std::optional<MirrorSpec> mirror;
  /// The pattern is reflected (x -> -x) before rotation: what a mirror partner gets.
  bool mirrored = false;
  /// Set by scene::expandMirrors, never read from or written to files. mirrorOf, on a mirror
  /// partner: the engine cuts, instead of its own layout of the pattern, the layout of its
  /// original (the placement before it) reflected in this plane (scene/mirror_layout.h).
  /// hasPartner, on the original: its layout is kept for the partner.
  std::optional<MirrorImage> mirrorOf;
  bool hasPartner = false;
  // Equality is what the engine uses to tell which placements an edit left alone (the
  // design compares by identity: a re-read file is a new design).
  bool operator==(const Placement&) const = default;
};

// Animation (paper §6): keyframed tracks on placements and the camera. The document at a time
// t is a static Scene (animate::evaluate); the tracks are plain data here so that save/load and
// undo treat them like the rest of the document.
enum class Interpolation {
  Step,    // the value of the last key at or before t
  Linear,  // straight between keys
  Smooth,  // cubic Hermite: Catmull-Rom tangents inside, zero at the ends; scalar tracks
           // limited by Fritsch-Carlson so they never overshoot their keys
};

enum class TrackKind {
  Param,        // placements[i].params.NAME
  Scale,        // placements[i].scale
  Rotation,     // placements[i].rotation_deg
  Anchor,       // placements[i].anchor: a surface point (face + barycentric per key)
  Visible,      // placements[i].visible: 1 shown, 0 hidden (always step)
  CameraEye,    // camera.eye
  CameraTarget, // camera.target
  CameraUp,     // camera.up
  CameraFov,    // camera.fov_deg
};

struct TrackKey {
  double t = 0;           // seconds, strictly increasing along a track
  Vec3 value{0};          // scalars in x; camera vectors in x, y, z; visibility 0 or 1
  SurfaceAnchor anchor;   // anchor tracks only
};

struct Track {
  TrackKind kind = TrackKind::Param;
  int placement = -1;     // placement index (placement tracks), -1 for the camera
  std::string param;      // parameter name (Param tracks)
  Interpolation interpolation = Interpolation::Linear;
  std::vector<TrackKey> keys;  // at least one
};

struct Animation {
  std::vector<Track> tracks;
  double duration = 0;  // seconds; 0 = the time of the last key
  [[nodiscard]] bool empty() const { return tracks.empty(); }
  /// duration if set, else the last key time over all tracks (0 without tracks).
  [[nodiscard]] double endTime() const {
    if (duration > 0) return duration;
    double end = 0;
    for (const auto& tr : tracks)
      if (!tr.keys.empty()) end = std::max(end, tr.keys.back().t);
    return end;
  }
};

struct Scene {
  std::filesystem::path meshPath;  // as written in the file (relative to the scene's folder)
  Camera camera;
  std::vector<Placement> placements;
  Animation animation;  // empty for a still scene
  /// How the cut model is drawn (and whether it is exported as the paper shell): part of the
  /// document, so saving keeps it. look.background as written (relative to the scene's
  /// folder, like meshPath); io::resolveLook finds it.
  Look look;
};

}  // namespace jz::scene

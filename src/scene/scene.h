#pragma once
// The document: a base mesh plus an ordered list of placements. The cut mesh is a function of
// these (DESIGN.md), so save/load, undo and animation share one mechanism; scene::Engine gets
// from one document to the next by re-cutting only what changed.
#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "core/camera.h"
#include "core/math.h"
#include "surface/mesh.h"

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

/// How the surface region is found (§4). Only the circular region (§4.1) so far.
struct RegionSpec {
  std::string mode = "circle";
  double k = 1.5;  // T = k * pattern radius (the paper's k * l_e / 2)
  bool operator==(const RegionSpec&) const = default;
};

struct Placement {
  std::string pattern;                 // pattern id (pattern::allPatterns)
  std::map<std::string, double> params;  // missing ones take the schema's defaults
  std::vector<Vec2> points;            // free-line control points etc., pattern units
  Anchor anchor;
  double scale = 1.0;                  // multiplies every length of the pattern
  double rotationDeg = 0.0;            // counter-clockwise as seen on screen
  RegionSpec region;
  // Equality is what the engine uses to tell which placements an edit left alone.
  bool operator==(const Placement&) const = default;
};

struct Scene {
  std::filesystem::path meshPath;  // as written in the file (relative to the scene's folder)
  Camera camera;
  std::vector<Placement> placements;
};

}  // namespace jz::scene

#pragma once
// The document: a base mesh plus an ordered list of placements. The cut mesh is always
// recomputed from these (DESIGN.md), so save/load, undo and animation share one mechanism.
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
};

/// A surface anchor: a face of the base mesh and barycentric coordinates in it.
struct SurfaceAnchor {
  surface::FaceId face = 0;
  Vec3 bary{1.0 / 3.0};
};

struct Anchor {
  std::optional<PixelAnchor> pixel;      // exactly one of the two is set
  std::optional<SurfaceAnchor> surface;
};

/// How the surface region is found (§4). Only the circular region (§4.1) so far.
struct RegionSpec {
  std::string mode = "circle";
  double k = 1.5;  // T = k * pattern radius (the paper's k * l_e / 2)
};

struct Placement {
  std::string pattern;                 // pattern id (pattern::allPatterns)
  std::map<std::string, double> params;  // missing ones take the schema's defaults
  std::vector<Vec2> points;            // free-line control points etc., pattern units
  Anchor anchor;
  double scale = 1.0;                  // multiplies every length of the pattern
  double rotationDeg = 0.0;            // counter-clockwise as seen on screen
  RegionSpec region;
};

struct Scene {
  std::filesystem::path meshPath;  // as written in the file (relative to the scene's folder)
  Camera camera;
  std::vector<Placement> placements;
};

}  // namespace jz::scene

#pragma once
// The stroke tool (paper §4.2): a region drawn on the model for the next placement, a central
// line for a pattern that follows a curve (a strip), a closed boundary for one that fills a
// region. In one gesture (paper §7: one stroke): a left drag on the model with such a pattern
// chosen draws it freehand and places it when let go: a line as drawn, a boundary closed by
// itself, its seed the point inside it farthest from its edges. Point by point: D starts it,
// clicks add surface points, Enter finishes a line (the placement is made) or closes a
// boundary, after which a click places its seed; Esc drops it. While it is drawn point by
// point, the placement it would make is the session's draft.
#include <optional>
#include <string>
#include <vector>

#include "app/edit_context.h"
#include "app/screen_picker.h"

namespace jz::app {

/// Which drawn region pattern `id` takes: Strip (it follows a curve), Boundary (it fills an
/// outline), or Circle (a circle about its anchor, nothing drawn).
scene::RegionMode drawnRegionOf(const std::string& id);

class StrokeTool {
 public:
  enum class Kind { None, Strip, Boundary, Seed };

  [[nodiscard]] Kind kind() const { return kind_; }
  [[nodiscard]] bool active() const { return kind_ != Kind::None; }
  /// The points so far, on the base mesh and in world space (for drawing them).
  [[nodiscard]] const std::vector<scene::SurfaceAnchor>& points() const { return points_; }
  [[nodiscard]] const std::vector<Vec3>& world() const { return world_; }
  /// Whether the points are drawn as a closed loop (a boundary).
  [[nodiscard]] bool closed() const { return kind_ == Kind::Boundary || kind_ == Kind::Seed; }

  /// D: starts a stroke for ctx.next's pattern (nothing selected); a pattern that is not drawn
  /// says so in the status line.
  void start(EditContext& ctx);
  /// A click on the model: the next point, or (a closed boundary) the seed, which places it.
  void click(EditContext& ctx, const Pick& hit);
  /// Enter: a line of >= 2 points becomes a placement; a boundary of >= 3 points closes.
  void finish(EditContext& ctx);
  /// Esc: the stroke and its draft are dropped.
  void cancel(EditContext& ctx);
  /// Forgets the stroke (a new document).
  void reset() { *this = {}; }

  /// Whether a left drag that starts on the model (not on a placement) draws a region for the
  /// next placement: its pattern is drawn and no point-by-point stroke is under way.
  [[nodiscard]] static bool dragDraws(const EditContext& ctx);
  /// The freehand stroke: begun at the press, a point for every few frame pixels the cursor
  /// travels (hit: the surface there; framePx: where on the frame), placed when the drag ends
  /// (picker: to pick the boundary's seed inside it).
  void beginFreehand(EditContext& ctx, const Pick& hit, const Vec2& framePx);
  void freehandPoint(EditContext& ctx, const Pick& hit, const Vec2& framePx);
  void endFreehand(EditContext& ctx, ScreenPicker& picker);
  [[nodiscard]] bool freehand() const { return freehand_; }

  /// The placement the stroke so far would make: a strip along >= 2 points; a boundary of >= 3
  /// points around the surface point nearest to their centre (before the seed is clicked).
  [[nodiscard]] std::optional<scene::Placement> placement(EditContext& ctx) const;
  /// The session's draft made again from placement() (after a point, or an editor change).
  void updateDraft(EditContext& ctx);

 private:
  void place(EditContext& ctx, scene::Placement p, const std::string& how);

  Kind kind_ = Kind::None;
  std::vector<scene::SurfaceAnchor> points_;
  std::vector<Vec3> world_;
  bool freehand_ = false;
  std::vector<Vec2> screen_;  // freehand: each point on the frame
};

/// The indices of points a polyline keeps when simplified to within tolerance pixels
/// (Douglas-Peucker; closed: the polygon, its first point kept); first and last kept.
std::vector<std::size_t> simplifyPolyline(const std::vector<Vec2>& points, double tolerance, bool closed);
/// kept (sorted indices into world) and the points of world where the path leaves the 3D chord
/// between two kept neighbours by more than relative * that chord (Douglas-Peucker in 3D;
/// closed: also between the last and the first).
std::vector<std::size_t> keepSurfaceShape(const std::vector<Vec3>& world, const std::vector<std::size_t>& kept,
                                          double relative, bool closed);
/// The step of a drawn path (world[k] to world[k + 1]; the closing one not counted) longer than
/// both minJump and ten times the path's median step, the longest such: where the path left
/// one part of the model for another behind it. None for a path that runs on.
std::optional<std::size_t> depthJump(const std::vector<Vec3>& world, double minJump);
/// The point inside a simple polygon farthest from its edges (sampled on a grid, then refined
/// about the best sample); the centroid for a polygon too thin to sample.
Vec2 deepestInside(const std::vector<Vec2>& polygon);

}  // namespace jz::app

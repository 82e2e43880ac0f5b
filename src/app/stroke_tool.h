#pragma once
// The stroke tool (paper §4.2): a region drawn on the model for the next placement. D starts
// it for the chosen pattern: a central line for a pattern that follows a curve (a strip), a
// closed boundary for one that fills a region. Clicks add surface points; Enter finishes a
// line (the placement is made) or closes a boundary, after which a click places its seed;
// Esc drops it. While it is drawn, the placement it would make is the session's draft.
#include <optional>
#include <string>
#include <vector>

#include "app/edit_context.h"
#include "app/screen_picker.h"

namespace jz::app {

/// Which drawn region pattern `id` takes: "strip" (it follows a curve), "boundary" (it fills
/// an outline), or "" (a circle about its anchor, nothing drawn).
std::string drawnRegionOf(const std::string& id);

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
};

}  // namespace jz::app

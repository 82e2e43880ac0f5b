#pragma once
// The scale/rotate tool: a placement scaled (Ctrl) or rotated (Shift) by dragging across the
// screen, or the selected placement by wheel steps. A drag is one gesture from the value the
// placement had when grabbed; wheel steps are one gesture until the wheel pauses (or anything
// else happens), so a spin of the wheel is one undo step.
#include <chrono>
#include <cstddef>

#include "app/edit_context.h"

namespace jz::app {

class ScaleRotateTool {
 public:
  using Clock = std::chrono::steady_clock;
  enum class Mode { Scale, Rotate };
  static constexpr double kPixelsPerE = 150;          // a drag of 150 px to the right: x e
  static constexpr double kDegreesPerPixel = -0.5;    // to the right: clockwise
  static constexpr double kScalePerStep = 1.1;        // Ctrl+wheel, each step away: x1.1
  static constexpr double kDegreesPerStep = 5;        // Shift+wheel, each step away: +5
  static constexpr double kWheelGestureSeconds = 0.4; // a wheel gesture ends after this pause

  /// `start` scaled or rotated by a drag of dx pixels to the right (rotation in (-180, 180]).
  [[nodiscard]] static scene::Placement dragged(const scene::Placement& start, Mode mode, double dx);
  /// `p` after wheel steps with mods (Ctrl: scale, else rotate).
  [[nodiscard]] static scene::Placement wheeled(const scene::Placement& p, int mods, double steps);

  /// A drag of placement i (grabbed with value `start`, the session's gesture begun) dx pixels
  /// to the right of where it began: the preview shows it at the placement's current anchor.
  void drag(EditContext& ctx, std::size_t i, const scene::Placement& start, Mode mode, double dx);

  /// Wheel steps with mods at time now: with Ctrl or Shift and a placement selected, they
  /// scale or rotate it (true); otherwise they are not this tool's (false).
  bool wheel(EditContext& ctx, double steps, int mods, Clock::time_point now);
  /// Ends the wheel gesture (cuts the placement) when there is one.
  void endWheel(EditContext& ctx);
  [[nodiscard]] bool wheelActive() const { return wheelActive_; }
  [[nodiscard]] int wheelMods() const { return wheelMods_; }
  /// Whether the wheel has paused long enough at time now to end its gesture.
  [[nodiscard]] bool wheelPaused(Clock::time_point now) const { return wheelActive_ && now > wheelDeadline_; }

 private:
  bool wheelActive_ = false;
  int wheelMods_ = 0;
  Clock::time_point wheelDeadline_;
};

}  // namespace jz::app

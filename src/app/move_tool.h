#pragma once
// The move tool: a placement dragged across the model. Its anchor follows the cursor; a mirror
// partner grabbed moves the entry to the reflection of the cursor's point; a drawn region
// (strip or boundary) moves its anchor and every drawn point by the cursor's offset as seen
// on screen, each point picked again where it lands.
#include <cstddef>
#include <vector>

#include "app/edit_context.h"
#include "app/screen_picker.h"

namespace jz::app {

class MoveTool {
 public:
  /// Placement i, whose value was `start` when grabbed at window pixel `at` (the session's
  /// gesture is begun by the caller). partner: its mirror partner was grabbed.
  void begin(EditContext& ctx, const ScreenPicker& picker, std::size_t i, bool partner,
             const scene::Placement& start, const Vec2& at);
  /// The cursor at window pixel `at`: the gesture's preview follows it.
  void moveTo(EditContext& ctx, ScreenPicker& picker, const Vec2& at);
  /// Whether a drawn region's points move with the anchor (else the anchor alone moves).
  [[nodiscard]] bool movesDrawnPoints() const { return !strokeStart_.empty(); }

 private:
  void moveDrawnPoints(EditContext& ctx, ScreenPicker& picker, const Vec2& at);

  std::size_t placement_ = 0;
  bool partner_ = false;
  scene::Placement start_;
  Vec2 startPx_{0};
  // Where the anchor and the drawn points were on the frame when the drag began (frame
  // pixels); each move picks them again at these plus the cursor's offset.
  std::vector<Vec2> strokeStart_;
};

}  // namespace jz::app

#pragma once
// The input tools of the 3D view and what routes a frame's mouse input to them. A left press
// on a placement becomes, once the cursor travels 3 pixels, a move (MoveTool), or with Ctrl a
// scale and with Shift a rotation (ScaleRotateTool); elsewhere it orbits (Shift: pans) the
// view. A left press released where it began is a click: the stroke tool's point while a
// region is drawn (StrokeTool), else the place tool's (place_tool.h). Middle drags orbit
// (Shift: pan), right drags pan. The wheel zooms towards the point under the cursor, or with
// Ctrl/Shift scales/rotates the selected placement.
#include <chrono>
#include <cstddef>
#include <optional>

#include "app/edit_context.h"
#include "app/input_frame.h"
#include "app/move_tool.h"
#include "app/scale_rotate_tool.h"
#include "app/screen_picker.h"
#include "app/stroke_tool.h"
#include "app/view_camera.h"

namespace jz::app {

class ViewportTools {
 public:
  using Clock = std::chrono::steady_clock;
  static constexpr double kClickSlopPixels = 3;  // a press that travels less is a click

  /// One frame's mouse input at time now. overUi: ImGui wants the mouse (a press there starts
  /// nothing, the wheel scrolls the panel).
  void handle(EditContext& ctx, ScreenPicker& picker, ViewCamera& view, const InputFrame& in, bool overUi,
              Clock::time_point now);
  /// Ends the drag, the wheel gesture and the session's gesture (before a whole-document edit).
  void finishGestures(EditContext& ctx);
  /// Ends the wheel gesture (the script or the user did something else, or the wheel paused).
  void endWheelGesture(EditContext& ctx) { scaleRotate_.endWheel(ctx); }

  /// A drag or a wheel gesture is in progress.
  [[nodiscard]] bool busy() const { return drag_.active || scaleRotate_.wheelActive(); }
  [[nodiscard]] bool dragging() const { return drag_.active; }
  /// The view is being orbited or panned (the frame is drawn at the reduced size).
  [[nodiscard]] bool cameraDragging() const {
    return drag_.active && (drag_.kind == DragKind::Orbit || drag_.kind == DragKind::Pan);
  }
  [[nodiscard]] const ScaleRotateTool& scaleRotate() const { return scaleRotate_; }
  [[nodiscard]] StrokeTool& stroke() { return stroke_; }
  [[nodiscard]] const StrokeTool& stroke() const { return stroke_; }

 private:
  enum class DragKind { Pending, Orbit, Pan, Move, Scale, Rotate, Stroke };
  struct Drag {
    bool active = false;
    int button = 0;
    int mods = 0;
    Vec2 start{0}, last{0};
    DragKind kind = DragKind::Pending;
    std::optional<Pick> hit;               // under the press (left button)
    std::optional<std::size_t> placement;  // under the press (left button)
    bool partner = false;                  // the placement's mirror partner was grabbed
    scene::Placement startValue;
  };
  [[nodiscard]] bool editsPlacement() const {
    return drag_.kind == DragKind::Move || drag_.kind == DragKind::Scale || drag_.kind == DragKind::Rotate;
  }

  void press(EditContext& ctx, ScreenPicker& picker, int button, const InputFrame& in);
  void drag(EditContext& ctx, ScreenPicker& picker, ViewCamera& view, const InputFrame& in);
  void startPlacementDrag(EditContext& ctx, ScreenPicker& picker);
  void release(EditContext& ctx, ScreenPicker& picker);
  void wheel(EditContext& ctx, ScreenPicker& picker, ViewCamera& view, const InputFrame& in, Clock::time_point now);

  Drag drag_;
  bool prevDown_[3] = {false, false, false};
  Vec2 prevMouse_{0};
  MoveTool move_;
  ScaleRotateTool scaleRotate_;
  StrokeTool stroke_;
};

}  // namespace jz::app

#include "app/viewport_tools.h"

#include "app/edit_commands.h"
#include "app/place_tool.h"

namespace jz::app {

void ViewportTools::handle(EditContext& ctx, ScreenPicker& picker, ViewCamera& view, const InputFrame& in,
                           bool overUi, Clock::time_point now) {
  const bool pressBlocked = overUi && !drag_.active;
  for (int b = 0; b < 3; ++b) {
    const bool pressed = in.down[b] && !prevDown_[b];
    if (pressed && !pressBlocked && !drag_.active) press(ctx, picker, b, in);
  }
  if (drag_.active && in.mouse != prevMouse_) drag(ctx, picker, view, in);
  if (drag_.active && !in.down[drag_.button]) release(ctx, picker);
  if (in.wheel != 0 && !overUi) wheel(ctx, picker, view, in, now);
  for (int b = 0; b < 3; ++b) prevDown_[b] = in.down[b];
  prevMouse_ = in.mouse;
}

void ViewportTools::press(EditContext& ctx, ScreenPicker& picker, int button, const InputFrame& in) {
  endWheelGesture(ctx);
  drag_ = {};
  drag_.active = true;
  drag_.button = button;
  drag_.mods = in.mods;
  drag_.start = drag_.last = in.mouse;
  if (button == 0) {
    drag_.hit = picker.pick(ctx.session(), in.mouse);
    drag_.placement = picker.placementAt(ctx, in.mouse, &drag_.partner);
    if (drag_.placement) drag_.startValue = ctx.session().shown(*drag_.placement);
    drag_.kind = DragKind::Pending;
  } else if (button == 2) {
    drag_.kind = (in.mods & kModShift) ? DragKind::Pan : DragKind::Orbit;
  } else {
    drag_.kind = DragKind::Pan;
  }
}

void ViewportTools::startPlacementDrag(EditContext& ctx, ScreenPicker& picker) {
  drag_.kind = (drag_.mods & kModCtrl)    ? DragKind::Scale
               : (drag_.mods & kModShift) ? DragKind::Rotate
                                          : DragKind::Move;
  ctx.selected = drag_.placement;
  if (drag_.kind == DragKind::Move)
    move_.begin(ctx, picker, *drag_.placement, drag_.partner, drag_.startValue, drag_.start);
  ctx.session().beginGesture(*drag_.placement);
}

void ViewportTools::drag(EditContext& ctx, ScreenPicker& picker, ViewCamera& view, const InputFrame& in) {
  const Vec2 delta = in.mouse - drag_.last;
  if (drag_.kind == DragKind::Pending) {
    if (glm::length(in.mouse - drag_.start) < kClickSlopPixels) return;  // still a click
    if (drag_.placement) {
      startPlacementDrag(ctx, picker);
    } else if (drag_.button == 0 && drag_.hit && drag_.mods == 0 && !stroke_.active() && StrokeTool::dragDraws(ctx)) {
      // A drawn pattern chosen: the drag on the model is its region, in one stroke.
      drag_.kind = DragKind::Stroke;
      stroke_.beginFreehand(ctx, *drag_.hit, picker.toFrame(drag_.start));
    } else {
      drag_.kind = (drag_.mods & kModShift) ? DragKind::Pan : DragKind::Orbit;
    }
  }
  const double dx = (in.mouse - drag_.start).x;
  using Mode = ScaleRotateTool::Mode;
  switch (drag_.kind) {
    case DragKind::Orbit: view.orbit(delta.x, delta.y); break;
    case DragKind::Pan: view.pan(delta.x, delta.y); break;
    case DragKind::Move: move_.moveTo(ctx, picker, in.mouse); break;
    case DragKind::Scale: scaleRotate_.drag(ctx, *drag_.placement, drag_.startValue, Mode::Scale, dx); break;
    case DragKind::Rotate: scaleRotate_.drag(ctx, *drag_.placement, drag_.startValue, Mode::Rotate, dx); break;
    case DragKind::Stroke:
      if (const auto hit = picker.pick(ctx.session(), in.mouse)) stroke_.freehandPoint(ctx, *hit, picker.toFrame(in.mouse));
      break;
    case DragKind::Pending: break;
  }
  drag_.last = in.mouse;
}

void ViewportTools::release(EditContext& ctx, ScreenPicker& picker) {
  const Drag d = drag_;
  drag_ = {};
  if (d.kind == DragKind::Pending && d.button == 0 && ctx.pickPartnerFor) {
    // "partner here": the click gives the mirror plane (between the anchor and the click).
    const std::size_t i = *ctx.pickPartnerFor;
    ctx.pickPartnerFor.reset();
    if (!d.hit) {
      ctx.session().setMessage("that point is off the model: the mirror plane is as it was");
      return;
    }
    if (i < ctx.session().doc().placements.size()) mirrorOnto(ctx, i, anchorPoint(ctx.session().base(), d.hit->base));
  } else if (d.kind == DragKind::Pending && d.button == 0 && stroke_.active()) {
    if (d.hit)
      stroke_.click(ctx, *d.hit);
    else
      ctx.session().setMessage("drawing: that point is off the model (Esc cancels)");
  } else if (d.kind == DragKind::Pending && d.button == 0) {
    clickAt(ctx, d.hit, d.placement, d.start);
  } else if (d.kind == DragKind::Move || d.kind == DragKind::Scale || d.kind == DragKind::Rotate) {
    ctx.session().endGesture();
  } else if (d.kind == DragKind::Stroke) {
    stroke_.endFreehand(ctx, picker);
  }
}

void ViewportTools::wheel(EditContext& ctx, ScreenPicker& picker, ViewCamera& view, const InputFrame& in,
                          Clock::time_point now) {
  if (scaleRotate_.wheel(ctx, in.wheel, in.mods, now)) return;
  const auto hit = picker.pick(ctx.session(), in.mouse);
  view.zoom(in.wheel, hit ? std::optional<Vec3>(hit->point) : std::nullopt);
}

void ViewportTools::finishGestures(EditContext& ctx) {
  endWheelGesture(ctx);
  if (drag_.active && drag_.kind == DragKind::Stroke) stroke_.reset();  // a stroke not let go is dropped
  if (drag_.active && editsPlacement()) ctx.session().endGesture();
  drag_ = {};
  ctx.session().endGesture();
}

}  // namespace jz::app

#include "app/scale_rotate_tool.h"

#include <cmath>

#include "app/input_frame.h"

namespace jz::app {

scene::Placement ScaleRotateTool::dragged(const scene::Placement& start, Mode mode, double dx) {
  scene::Placement p = start;
  if (mode == Mode::Scale)
    p.scale = start.scale * std::exp(dx / kPixelsPerE);
  else
    p.rotationDeg = std::remainder(start.rotationDeg + kDegreesPerPixel * dx, 360.0);
  return p;
}

scene::Placement ScaleRotateTool::wheeled(const scene::Placement& start, int mods, double steps) {
  scene::Placement p = start;
  if (mods & kModCtrl)
    p.scale *= std::pow(kScalePerStep, steps);
  else
    p.rotationDeg = std::remainder(p.rotationDeg + kDegreesPerStep * steps, 360.0);
  return p;
}

void ScaleRotateTool::drag(EditContext& ctx, std::size_t i, const scene::Placement& start, Mode mode,
                           double dx) {
  scene::Placement p = dragged(start, mode, dx);
  p.anchor = ctx.session().shown(i).anchor;
  ctx.session().updateGesture(p);
}

bool ScaleRotateTool::wheel(EditContext& ctx, double steps, int mods, Clock::time_point now) {
  const auto i = ctx.selectedPlacement();
  if (!(mods & (kModCtrl | kModShift)) || !i) return false;
  EditSession& session = ctx.session();
  if (!wheelActive_) {
    session.beginGesture(*i);
    wheelActive_ = true;
    wheelMods_ = mods;
  }
  session.updateGesture(wheeled(session.shown(*i), mods, steps));
  wheelDeadline_ = now + std::chrono::milliseconds(int(kWheelGestureSeconds * 1000));
  return true;
}

void ScaleRotateTool::endWheel(EditContext& ctx) {
  if (!wheelActive_) return;
  wheelActive_ = false;
  ctx.session().endGesture();
}

}  // namespace jz::app

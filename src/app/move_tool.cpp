#include "app/move_tool.h"

#include <string>

#include "scene/place_pattern.h"

namespace jz::app {

void MoveTool::begin(EditContext& ctx, const ScreenPicker& picker, std::size_t i, bool partner,
                     const scene::Placement& start, const Vec2& at) {
  placement_ = i;
  partner_ = partner;
  start_ = start;
  startPx_ = at;
  strokeStart_.clear();
  if (start.region.mode == scene::RegionMode::Circle || partner) return;
  // The anchor and the points of the drawn line (or boundary) where the frame shows them now.
  EditSession& session = ctx.session();
  const surface::Mesh& base = session.base();
  auto screenOf = [&](const scene::Anchor& a) -> std::optional<Vec2> {
    std::optional<scene::SurfaceAnchor> s = a.surface;
    if (!s && a.pixel && ctx.resolvePixel)  // pixels of the region's own camera when it names one
      s = ctx.resolvePixel(base, start.region.camera ? *start.region.camera : session.doc().camera, *a.pixel);
    if (!s) return std::nullopt;
    const Vec3 q = picker.camera().project(anchorPoint(base, *s));
    return Vec2(q.x + 0.5, q.y + 0.5);
  };
  std::vector<Vec2> points;
  const auto anchor = screenOf(scene::Anchor{std::nullopt, session.anchorOf(i)});
  if (!anchor) return;
  points.push_back(*anchor);
  for (const scene::Anchor& a : start.region.mode == scene::RegionMode::Strip ? start.region.curve : start.region.boundary) {
    const auto q = screenOf(a);
    if (!q) return;  // moved as a plain anchor then
    points.push_back(*q);
  }
  strokeStart_ = std::move(points);
}

void MoveTool::moveTo(EditContext& ctx, ScreenPicker& picker, const Vec2& at) {
  if (movesDrawnPoints()) {
    moveDrawnPoints(ctx, picker, at);
    return;
  }
  EditSession& session = ctx.session();
  const auto hit = picker.pick(session, at);
  if (!hit) {
    session.setMessage("moving: the cursor is off the model");
    return;
  }
  scene::Placement p = session.shown(placement_);
  p.anchor = {};
  const auto& plane = session.states()[placement_].plane;
  if (partner_ && plane) {
    // The partner follows the cursor: the entry goes to the reflection of the point.
    const Vec3 q = plane->reflect(hit->point);
    auto a = session.baseLocator().locate(q);
    if (!a) a = scene::closestSurfacePoint(session.base(), q);
    p.anchor.surface = *a;
    session.updateGesture(p);
  } else {
    p.anchor.surface = hit->base;
    session.updateGesture(p, hit->live);
  }
}

void MoveTool::moveDrawnPoints(EditContext& ctx, ScreenPicker& picker, const Vec2& at) {
  // The line moves with the cursor as seen on screen, on the frame without the placement
  // (until that frame is drawn, the one on screen still shows its holes: wait for it).
  EditSession& session = ctx.session();
  if (picker.revision() != session.liveRevision()) return;
  const Vec2 d = picker.toFrame(at) - picker.toFrame(startPx_);
  std::vector<scene::SurfaceAnchor> moved;
  for (const Vec2& q : strokeStart_) {
    const auto hit = picker.pickOnFrame(session, q + d);
    if (!hit) {
      session.setMessage("moving: the drawn " + std::string(start_.region.mode == scene::RegionMode::Strip ? "line" : "boundary") +
                         " would leave the model there");
      return;
    }
    moved.push_back(hit->base);
  }
  scene::Placement p = session.shown(placement_);
  p.anchor = {std::nullopt, moved[0]};
  auto& points = p.region.mode == scene::RegionMode::Strip ? p.region.curve : p.region.boundary;
  for (std::size_t k = 0; k < points.size() && k + 1 < moved.size(); ++k) points[k] = {std::nullopt, moved[k + 1]};
  session.updateGesture(p);
}

}  // namespace jz::app

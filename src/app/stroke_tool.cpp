#include "app/stroke_tool.h"

#include "pattern/pattern_registry.h"
#include "scene/place_pattern.h"

namespace jz::app {

std::string drawnRegionOf(const std::string& id) {
  const pattern::PatternInfo& info = pattern::patternInfo(id);
  if (info.followsCurve()) return "strip";
  if (info.needsRegion) return "boundary";
  return "";
}

void StrokeTool::start(EditContext& ctx) {
  ctx.finishGestures();
  ctx.selected.reset();
  EditSession& session = ctx.session();
  const std::string mode = drawnRegionOf(ctx.next.pattern);
  if (mode.empty()) {
    session.setMessage("'" + ctx.next.pattern +
                       "' is not drawn: pick " +
                       pattern::patternList([](const pattern::PatternInfo& i) { return i.followsCurve(); }) +
                       " (a central line) or " +
                       pattern::patternList([](const pattern::PatternInfo& i) { return i.needsRegion; }) + " (a boundary)");
    return;
  }
  reset();
  session.setDraft(std::nullopt);
  kind_ = mode == "strip" ? Kind::Strip : Kind::Boundary;
  session.setMessage(mode == "strip" ? "drawing a central line: click points along it, Enter to finish, Esc to cancel"
                                     : "drawing a boundary: click points around the region, Enter to close it, Esc to cancel");
}

void StrokeTool::place(EditContext& ctx, scene::Placement p, const std::string& how) {
  scene::Scene next = ctx.session().doc();
  next.placements.push_back(p);
  const std::size_t i = next.placements.size() - 1;
  reset();
  ctx.session().commit(std::move(next), "placed '" + p.pattern + "' " + how + " as placement " + std::to_string(i));
  ctx.selected = i;
}

void StrokeTool::click(EditContext& ctx, const Pick& hit) {
  if (kind_ == Kind::Seed) {
    // The seed is the placement's anchor; the region is flood-filled from it.
    scene::Placement p = ctx.next;
    p.anchor = {};
    p.anchor.surface = hit.base;
    p.region.mode = scene::RegionMode::Boundary;
    p.region.curve.clear();
    p.region.boundary.clear();
    for (const auto& a : points_) p.region.boundary.push_back({std::nullopt, a});
    place(ctx, std::move(p), "in the drawn boundary");
    return;
  }
  points_.push_back(hit.base);
  world_.push_back(anchorPoint(ctx.session().base(), hit.base));
  ctx.session().setMessage(std::to_string(points_.size()) + " point(s); Enter to finish, Esc to cancel");
  updateDraft(ctx);
}

void StrokeTool::finish(EditContext& ctx) {
  EditSession& session = ctx.session();
  if (kind_ == Kind::Boundary) {
    if (points_.size() < 3) {
      session.setMessage("a boundary needs at least 3 points (" + std::to_string(points_.size()) + " so far)");
      return;
    }
    kind_ = Kind::Seed;
    session.setMessage("boundary closed: click the seed inside it");
    updateDraft(ctx);
    return;
  }
  if (kind_ != Kind::Strip) return;
  if (points_.size() < 2) {
    session.setMessage("a central line needs at least 2 points (" + std::to_string(points_.size()) + " so far)");
    return;
  }
  scene::Placement p = ctx.next;
  p.anchor = {};
  p.anchor.surface = points_.front();  // where the curve is looked up
  p.region.mode = scene::RegionMode::Strip;
  p.region.boundary.clear();
  p.region.curve.clear();
  for (const auto& a : points_) p.region.curve.push_back({std::nullopt, a});
  if (!(p.region.width > 0)) p.region.width = 0.05 * ctx.modelDiagonal();
  place(ctx, std::move(p), "along the drawn line");
}

void StrokeTool::cancel(EditContext& ctx) {
  reset();
  ctx.session().setDraft(std::nullopt);
  ctx.session().setMessage("drawing cancelled");
}

std::optional<scene::Placement> StrokeTool::placement(EditContext& ctx) const {
  const bool strip = kind_ == Kind::Strip;
  if (kind_ == Kind::None || points_.size() < (strip ? 2u : 3u)) return std::nullopt;
  scene::Placement p = ctx.next;
  p.anchor = {};
  p.region.curve.clear();
  p.region.boundary.clear();
  if (strip) {
    p.region.mode = scene::RegionMode::Strip;
    p.anchor.surface = points_.front();
    for (const auto& a : points_) p.region.curve.push_back({std::nullopt, a});
    if (!(p.region.width > 0)) p.region.width = 0.05 * ctx.modelDiagonal();
  } else {
    p.region.mode = scene::RegionMode::Boundary;
    Vec3 c(0);
    for (const Vec3& w : world_) c += w;
    c /= double(world_.size());
    EditSession& session = ctx.session();
    auto seed = session.baseLocator().locate(c);
    if (!seed) seed = scene::closestSurfacePoint(session.base(), c);
    p.anchor.surface = *seed;
    for (const auto& a : points_) p.region.boundary.push_back({std::nullopt, a});
  }
  return p;
}

void StrokeTool::updateDraft(EditContext& ctx) {
  // The stroke's pattern shown as the preview while it is drawn, with its readout; why it
  // cannot be placed (yet) goes to the status bar.
  EditSession& session = ctx.session();
  const auto p = placement(ctx);
  session.setDraft(p);
  if (p && session.draft() && !session.draft()->error.empty())
    session.setMessage(std::to_string(points_.size()) + " point(s), not placeable as drawn: " +
                       session.draft()->error + " (Enter, Esc)");
}

}  // namespace jz::app

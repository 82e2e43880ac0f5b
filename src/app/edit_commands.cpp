#include "app/edit_commands.h"

#include <string>

#include "app/animation_edit.h"
#include "app/editor_fields.h"
#include "pattern/param_schema.h"

namespace jz::app {

void undo(EditContext& ctx) {
  ctx.finishGestures();
  if (!ctx.session().undo()) ctx.session().setMessage("nothing to undo");
}

void redo(EditContext& ctx) {
  ctx.finishGestures();
  if (!ctx.session().redo()) ctx.session().setMessage("nothing to redo");
}

void removeSelected(EditContext& ctx) {
  const auto i = ctx.selectedPlacement();
  EditSession& session = ctx.session();
  if (!i) {
    session.setMessage("select a placement first (click on it)");
    return;
  }
  ctx.finishGestures();
  scene::Scene next = session.doc();
  const std::string what = next.placements[*i].pattern;
  next.placements.erase(next.placements.begin() + std::ptrdiff_t(*i));
  dropPlacementTracks(next, *i);  // its tracks go with it; later placements' are renumbered
  session.commit(std::move(next), "removed placement " + std::to_string(*i) + " (" + what + ")");
  ctx.selected.reset();
}

void setMirror(EditContext& ctx, std::size_t i, const std::optional<scene::MirrorSpec>& m) {
  ctx.finishGestures();
  EditSession& session = ctx.session();
  scene::Scene next = session.doc();
  next.placements[i].mirror = m;
  // The message is made before the commit: the document is moved into it.
  std::string what = std::string(m ? "mirrored" : "unmirrored") + " placement " + std::to_string(i) + " (" +
                     next.placements[i].pattern + ")";
  session.commit(std::move(next), std::move(what));
  if (m && i < session.states().size() && session.states()[i].plane)
    session.setMessage(session.message() + "; mirrored in " + session.states()[i].plane->how);
}

void toggleMirror(EditContext& ctx) {
  if (const auto i = ctx.selectedPlacement())
    setMirror(ctx, *i, ctx.session().doc().placements[*i].mirror ? std::nullopt : std::optional(scene::MirrorSpec{}));
  else
    ctx.next.mirror = ctx.next.mirror ? std::nullopt : std::optional(scene::MirrorSpec{});
}

namespace {

std::string seconds(double t) { return pattern::formatNumber(t) + " s"; }

}  // namespace

void keyValue(EditContext& ctx, std::size_t i, const TrackTarget& target) {
  ctx.finishGestures();
  EditSession& session = ctx.session();
  scene::Scene next = session.doc();
  scene::Placement shown = session.shown(i);
  if (target.kind == scene::TrackKind::Anchor) {
    const scene::SurfaceAnchor a = session.anchorOf(i);
    if (a.face < 0) {
      session.setMessage("placement " + std::to_string(i) + " has no anchor on the model to key");
      return;
    }
    shown.anchor = {std::nullopt, a};
  }
  const std::size_t tr = setKey(next, target, session.time(), shown, session.visible(i));
  const std::string what = "keyed " + trackLabel(next.animation.tracks[tr]) + " of placement " + std::to_string(i) +
                           " at t = " + seconds(session.time());
  session.commit(std::move(next), what);
}

void setPlacementVisible(EditContext& ctx, std::size_t i, bool visible) {
  ctx.finishGestures();
  EditSession& session = ctx.session();
  scene::Scene next = session.doc();
  setVisible(next, i, session.time(), visible);
  session.commit(std::move(next), std::string(visible ? "shown" : "hidden") + " placement " + std::to_string(i) +
                                      " from t = " + seconds(session.time()));
}

void moveKeyTo(EditContext& ctx, std::size_t tr, std::size_t k, std::optional<double> t) {
  ctx.finishGestures();
  EditSession& session = ctx.session();
  scene::Scene next = session.doc();
  if (tr >= next.animation.tracks.size() || k >= next.animation.tracks[tr].keys.size()) return;
  const std::string label = trackLabel(next.animation.tracks[tr]);
  const double from = next.animation.tracks[tr].keys[k].t;
  if (t) {
    if (*t == from) return;
    moveKey(next, tr, k, *t);
    session.commit(std::move(next), "moved the key of " + label + " from t = " + seconds(from) + " to " + seconds(*t));
  } else {
    removeKey(next, tr, k);
    session.commit(std::move(next), "removed the key of " + label + " at t = " + seconds(from));
  }
}

void setInterpolation(EditContext& ctx, std::size_t tr, scene::Interpolation mode) {
  ctx.finishGestures();
  EditSession& session = ctx.session();
  scene::Scene next = session.doc();
  if (tr >= next.animation.tracks.size() || next.animation.tracks[tr].interpolation == mode) return;
  if (next.animation.tracks[tr].kind == scene::TrackKind::Visible) return;  // always step
  next.animation.tracks[tr].interpolation = mode;
  const std::string label = trackLabel(next.animation.tracks[tr]);
  session.commit(std::move(next), "interpolation of " + label + " changed");
}

void setDuration(EditContext& ctx, double s) {
  ctx.finishGestures();
  EditSession& session = ctx.session();
  scene::Scene next = session.doc();
  if (next.animation.duration == s) return;
  next.animation.duration = std::max(0.0, s);
  session.commit(std::move(next), "animation duration " + (s > 0 ? seconds(s) : std::string("until its last key")));
}

void mirrorOnto(EditContext& ctx, std::size_t i, const Vec3& partner) {
  EditSession& session = ctx.session();
  const scene::SurfaceAnchor a = session.anchorOf(i);
  if (a.face < 0) return;
  const auto m = planeBetween(anchorPoint(session.base(), a), partner);
  if (!m) {
    session.setMessage("the partner cannot be the anchor itself: click elsewhere");
    return;
  }
  setMirror(ctx, i, m);
}

void setSceneCamera(EditContext& ctx, const Camera& view) {
  ctx.finishGestures();
  EditSession& session = ctx.session();
  scene::Scene next = session.doc();
  for (std::size_t i = 0; i < next.placements.size(); ++i)
    if (next.placements[i].anchor.pixel) {
      const scene::SurfaceAnchor a = session.anchorOf(i);
      if (a.face >= 0) next.placements[i].anchor = {std::nullopt, a};
    }
  next.camera = view;
  session.commit(std::move(next), "scene camera set from the view (patterns are oriented by it)");
}

}  // namespace jz::app

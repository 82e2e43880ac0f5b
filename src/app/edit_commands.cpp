#include "app/edit_commands.h"

#include <string>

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

#pragma once
// Edits of the whole document that the keys, the menu and the panels ask for: undo and redo,
// removing the selected placement, mirroring, and the document's camera taken from the view.
// Each ends the gestures in progress first and says what it did in the status line.
#include <cstddef>
#include <optional>

#include "app/animation_edit.h"
#include "app/edit_context.h"
#include "view/camera.h"

namespace jz::app {

/// Undo (redo) one edit, or say there is none.
void undo(EditContext& ctx);
void redo(EditContext& ctx);
/// Removes the selected placement, or says to select one.
void removeSelected(EditContext& ctx);
/// Mirrors placement i in m (scene/mirror.h), or unmirrors it (nullopt).
void setMirror(EditContext& ctx, std::size_t i, const std::optional<scene::MirrorSpec>& m);
/// M: mirrors or unmirrors the selected placement; with none selected, the next one.
void toggleMirror(EditContext& ctx);
/// A key of placement i's value `target` at the session's time, at the value shown now (a
/// track is made when there is none: app/animation_edit.h).
void keyValue(EditContext& ctx, std::size_t i, const TrackTarget& target);
/// Placement i shown or hidden from the session's time on (its visibility track keyed).
void setPlacementVisible(EditContext& ctx, std::size_t i, bool visible);
/// The key k of track tr moved to time t, or removed (t nullopt); one undo step each.
void moveKeyTo(EditContext& ctx, std::size_t tr, std::size_t k, std::optional<double> t);
/// Track tr's interpolation.
void setInterpolation(EditContext& ctx, std::size_t tr, scene::Interpolation mode);
/// The animation's duration (0: until its last key).
void setDuration(EditContext& ctx, double seconds);
/// "partner here": placement i mirrored in the plane between its anchor and `partner` (a
/// point on the base mesh).
void mirrorOnto(EditContext& ctx, std::size_t i, const Vec3& partner);

/// The document's camera becomes `view` (patterns are oriented by it); pixel anchors, which
/// belong to the old camera, are kept where they are as surface anchors.
void setSceneCamera(EditContext& ctx, const Camera& view);

}  // namespace jz::app

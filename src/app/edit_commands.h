#pragma once
// Edits of the whole document that the keys, the menu and the panels ask for: undo and redo,
// removing the selected placement, mirroring, and the document's camera taken from the view.
// Each ends the gestures in progress first and says what it did in the status line.
#include <cstddef>
#include <optional>

#include "app/edit_context.h"
#include "core/camera.h"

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
/// The document's camera becomes `view` (patterns are oriented by it); pixel anchors, which
/// belong to the old camera, are kept where they are as surface anchors.
void setSceneCamera(EditContext& ctx, const Camera& view);

}  // namespace jz::app

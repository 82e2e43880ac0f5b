#pragma once
// The place tool: a click (a press and release without a drag) in the 3D view. On a placement
// it selects it; on the model it places the next placement there; on the background it says
// why nothing happened. (A click while a region is drawn belongs to the stroke tool.)
#include <cstddef>
#include <optional>

#include "app/edit_context.h"
#include "app/screen_picker.h"

namespace jz::app {

/// Places ctx.next with its anchor at hit (one edit) and selects it; returns its index.
std::size_t placeAt(EditContext& ctx, const Pick& hit);

/// A click at window pixel `at`, where the press found `hit` on the model and `placement`
/// under the cursor (ScreenPicker::placementAt).
void clickAt(EditContext& ctx, const std::optional<Pick>& hit, std::optional<std::size_t> placement,
             const Vec2& at);

}  // namespace jz::app

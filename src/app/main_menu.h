#pragma once
// The main menu bar (File, Edit, View): each item names a viewer command (app/key_bindings.h),
// with its key shown beside it.
#include "app/edit_context.h"
#include "app/key_bindings.h"

namespace jz::app {

/// Draws the bar; the command of the item clicked this frame (Command::None if none).
CommandCall drawMainMenu(const EditContext& ctx);

}  // namespace jz::app

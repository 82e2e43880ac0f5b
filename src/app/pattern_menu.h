#pragma once
// The pattern menu panel: a thumbnail per pattern of the registry (app/pattern_thumbnail.h);
// a click makes it the next placement's pattern. The pattern of the placement being edited
// (the selected one, else the next one) is highlighted.
#include <string>

#include "app/edit_context.h"
#include "app/widget_rects.h"

namespace jz::app {

/// Whether the menu highlights pattern id.
[[nodiscard]] bool menuHighlights(const EditContext& ctx, const std::string& id);
void drawPatternMenu(EditContext& ctx, WidgetRects& rects);

}  // namespace jz::app

#pragma once
// The pattern menu panel: a thumbnail per pattern of the registry (app/pattern_thumbnail.h);
// a click makes it the next placement's pattern. The pattern of the placement being edited
// (the selected one, else the next one) is highlighted. Under each picture the pattern's whole
// id, wrapped at its hyphens (crescent-bars and crescent-region read apart); the tooltip has
// its title.
#include <functional>
#include <string>
#include <vector>

#include "app/edit_context.h"
#include "app/widget_rects.h"

namespace jz::app {

/// Whether the menu highlights pattern id.
[[nodiscard]] bool menuHighlights(const EditContext& ctx, const std::string& id);
void drawPatternMenu(EditContext& ctx, WidgetRects& rects);

/// The lines id is shown in under a picture `width` wide, text measured by `measure`: broken
/// after a hyphen where it does not fit (a part still too wide is broken between letters).
/// Nothing is dropped: the lines joined are id.
[[nodiscard]] std::vector<std::string> menuLabelLines(const std::string& id, float width,
                                                      const std::function<float(const std::string&)>& measure);
/// The width of a menu cell (a picture) at the current font scale; its label may be 8 pixels
/// wider.
[[nodiscard]] float menuCellWidth();

}  // namespace jz::app

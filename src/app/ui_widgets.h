#pragma once
// Dear ImGui pieces the panels share: a slider drawn from an EditorField, and the record of
// where the last widget was drawn (for a replay to click it, app/widget_rects.h).
#include <string>

#include "app/editor_fields.h"
#include "app/widget_rects.h"

namespace jz::app {

/// The last ImGui item under label, with a slider's range.
void recordItem(WidgetRects& rects, const std::string& label, double lo, double hi, bool logarithmic);

/// Draws f as a slider (clamped; integer, or float with f's format) and records it. value: the
/// slider's value after the frame; true when it moved. activated / deactivated: taken hold of,
/// let go this frame.
bool drawSlider(const EditorField& f, WidgetRects& rects, double& value, bool& activated, bool& deactivated);

}  // namespace jz::app

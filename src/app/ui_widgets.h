#pragma once
// Dear ImGui pieces the panels share: a slider drawn from an EditorField, and the record of
// where the last widget was drawn (for a replay to click it, app/widget_rects.h).
#include <string>

#include "app/editor_fields.h"
#include "app/widget_rects.h"

namespace jz::app {

/// The last ImGui item under label, with a slider's range.
void recordItem(WidgetRects& rects, const std::string& label, double lo, double hi, bool logarithmic);

/// A replay's exact value for the slider labelled label, taken by drawSlider on the frame that
/// slider is held (set before the panels are drawn, cleared after).
void scriptSliderValue(const std::string& label, double value);
void clearScriptedSliderValue();

/// Draws f as a slider (clamped; integer, or float with f's format) and records it. value: the
/// slider's value after the frame; true when it moved. activated / deactivated: taken hold of,
/// let go this frame. A scripted value (scriptSliderValue) replaces what the press set, clamped
/// to f's range like the slider's own.
/// reserve: width left for what is drawn on the slider's line before it (a key button).
bool drawSlider(const EditorField& f, WidgetRects& rects, double& value, bool& activated, bool& deactivated,
                float reserve = 0);

/// A key button's look: the value is not animated, is animated, has a key at this time.
enum class KeyMark { None, Animated, KeyHere };
/// The diamond before an animatable value (recorded as "key LABEL"); true when pressed.
bool drawKeyButton(const std::string& label, KeyMark mark, double time, WidgetRects& rects);
[[nodiscard]] float keyButtonWidth();

}  // namespace jz::app

#pragma once
// Where the panels drew their widgets this frame, by label, so a replay's "slider" and
// "button" steps can click them as a person would (app/replay_driver.h). Panels record each
// widget as they draw it (ui_widgets.h); the rectangles are in ImGui's coordinates (screen
// coordinates of the window, not framebuffer pixels).
#include <map>
#include <string>

#include "core/math.h"

namespace jz::app {

struct WidgetRect {
  Vec2 min{0};
  double frameWidth = 0, height = 0;  // the slider's frame (without its label)
  double lo = 0, hi = 1;              // a slider's range
  bool logarithmic = false;
  /// The part of its window the widget can be seen in (a panel that scrolls); empty when
  /// unknown (always seen).
  Vec2 visibleMin{0}, visibleMax{0};
};

/// Whether the middle of r (where a click lands) lies inside its window's visible part; else
/// the wheel steps (> 0: up) that bring it nearer.
[[nodiscard]] bool isVisible(const WidgetRect& r);
[[nodiscard]] double scrollTowards(const WidgetRect& r);

using WidgetRects = std::map<std::string, WidgetRect>;

/// Where to click in r to set a slider to value: where ImGui's slider puts value v
/// (imgui_widgets.cpp, SliderBehaviorT: the grab travels between padding + grab/2 from either
/// end of the frame); a button's centre for a rectangle that is not a slider's. grabMinSize:
/// ImGui's style (GrabMinSize).
[[nodiscard]] Vec2 sliderClickPoint(const WidgetRect& r, double value, double grabMinSize);
[[nodiscard]] Vec2 buttonClickPoint(const WidgetRect& r);

}  // namespace jz::app

#include "app/ui_widgets.h"

#include <imgui.h>

#include <algorithm>
#include <cmath>

namespace jz::app {

void recordItem(WidgetRects& rects, const std::string& label, double lo, double hi, bool logarithmic) {
  WidgetRect r;
  const ImVec2 mn = ImGui::GetItemRectMin(), mx = ImGui::GetItemRectMax();
  r.min = Vec2(mn.x, mn.y);
  r.height = mx.y - mn.y;
  r.frameWidth = std::min<double>(ImGui::CalcItemWidth(), mx.x - mn.x);
  r.lo = lo;
  r.hi = hi;
  r.logarithmic = logarithmic;
  rects[label] = r;
}

bool drawSlider(const EditorField& f, WidgetRects& rects, double& value, bool& activated, bool& deactivated) {
  bool changed = false;
  value = f.value;
  if (f.integer) {
    int v = int(std::lround(f.value));
    changed = ImGui::SliderInt(f.label.c_str(), &v, int(f.lo), int(f.hi), f.format.c_str(),
                               ImGuiSliderFlags_AlwaysClamp);
    if (changed) value = v;
  } else {
    float v = float(f.value);
    const ImGuiSliderFlags flags =
        f.logarithmic ? ImGuiSliderFlags_Logarithmic | ImGuiSliderFlags_AlwaysClamp : ImGuiSliderFlags_AlwaysClamp;
    changed = ImGui::SliderFloat(f.label.c_str(), &v, float(f.lo), float(f.hi), f.format.c_str(), flags);
    if (changed) value = v;
  }
  activated = ImGui::IsItemActivated();
  deactivated = ImGui::IsItemDeactivated();
  if (f.hasTooltip && ImGui::IsItemHovered()) ImGui::SetTooltip("%s", f.tooltip.c_str());
  recordItem(rects, f.label, f.lo, f.hi, f.logarithmic);
  return changed;
}

}  // namespace jz::app

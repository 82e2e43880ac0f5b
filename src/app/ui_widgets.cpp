#include "app/ui_widgets.h"

#include <imgui.h>

#include <algorithm>
#include <cmath>

namespace jz::app {
namespace {

struct Scripted {
  bool set = false;
  std::string label;
  double value = 0;
};
Scripted& scripted() {
  static Scripted s;  // ImGui's own state is as global: one UI per process
  return s;
}

}  // namespace

void scriptSliderValue(const std::string& label, double value) { scripted() = {true, label, value}; }
void clearScriptedSliderValue() { scripted() = {}; }

void recordItem(WidgetRects& rects, const std::string& label, double lo, double hi, bool logarithmic) {
  WidgetRect r;
  const ImVec2 mn = ImGui::GetItemRectMin(), mx = ImGui::GetItemRectMax();
  r.min = Vec2(mn.x, mn.y);
  r.height = mx.y - mn.y;
  r.frameWidth = std::min<double>(ImGui::CalcItemWidth(), mx.x - mn.x);
  r.lo = lo;
  r.hi = hi;
  r.logarithmic = logarithmic;
  // The window's visible inside (a panel that scrolls shows part of its content).
  const ImVec2 w = ImGui::GetWindowPos(), size = ImGui::GetWindowSize(), pad = ImGui::GetStyle().WindowPadding;
  r.visibleMin = Vec2(w.x + pad.x, w.y + pad.y);
  r.visibleMax = Vec2(w.x + size.x - pad.x, w.y + size.y - pad.y);
  rects[label] = r;
}

bool drawSlider(const EditorField& f, WidgetRects& rects, double& value, bool& activated, bool& deactivated,
                float reserve) {
  bool changed = false;
  value = f.value;
  if (reserve > 0) ImGui::SetNextItemWidth(ImGui::CalcItemWidth() - reserve);
  if (f.refused) ImGui::PushStyleColor(ImGuiCol_FrameBg, ImVec4(0.85f, 0.45f, 0.45f, 0.6f));  // refused as it is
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
  value = std::clamp(value, f.lo, f.hi);  // the float the slider holds may round past an end
  if (f.refused) ImGui::PopStyleColor();
  activated = ImGui::IsItemActivated();
  deactivated = ImGui::IsItemDeactivated();
  if (Scripted& s = scripted(); s.set && s.label == f.label && ImGui::IsItemActive()) {
    value = std::clamp(f.integer ? std::round(s.value) : s.value, f.lo, f.hi);
    changed = true;
    s = {};
  }
  if (f.hasTooltip && ImGui::IsItemHovered()) ImGui::SetTooltip("%s", f.tooltip.c_str());
  recordItem(rects, f.label, f.lo, f.hi, f.logarithmic);
  return changed;
}

float keyButtonWidth() { return ImGui::GetFrameHeight() * 0.75f; }

bool drawKeyButton(const std::string& label, KeyMark mark, double time, WidgetRects& rects) {
  const float w = keyButtonWidth(), h = ImGui::GetFrameHeight();
  const ImVec2 p0 = ImGui::GetCursorScreenPos();
  const bool pressed = ImGui::InvisibleButton(("key " + label).c_str(), ImVec2(w, h));
  const bool hovered = ImGui::IsItemHovered();
  recordItem(rects, "key " + label, 0, 1, false);
  ImDrawList* dl = ImGui::GetWindowDrawList();
  const ImVec2 c(p0.x + w / 2, p0.y + h / 2);
  const float r = w * 0.38f;
  const ImVec2 q[4] = {{c.x, c.y - r}, {c.x + r, c.y}, {c.x, c.y + r}, {c.x - r, c.y}};
  const ImU32 gold = IM_COL32(214, 160, 20, 255), grey = IM_COL32(150, 140, 130, 255);
  if (mark == KeyMark::KeyHere)
    dl->AddConvexPolyFilled(q, 4, gold);
  else
    dl->AddPolyline(q, 4, mark == KeyMark::Animated ? gold : (hovered ? IM_COL32(90, 80, 70, 255) : grey),
                    ImDrawFlags_Closed, 1.5f);
  if (hovered)
    ImGui::SetTooltip("%s %s at t = %.3g s", mark == KeyMark::KeyHere ? "set again the key of" : "key", label.c_str(), time);
  return pressed;
}

}  // namespace jz::app

#include "app/editor_panel.h"

#include <imgui.h>

#include "app/editor_fields.h"
#include "app/readout_panel.h"
#include "app/ui_widgets.h"
#include "core/error.h"
#include "pattern/pattern_registry.h"

namespace jz::app {
namespace {

void drawFields(const std::vector<EditorField>& fields, WidgetRects& rects, EditorEdit& e) {
  for (const EditorField& f : fields) {
    double v = 0;
    bool activated = false, deactivated = false;
    const bool changed = drawSlider(f, rects, v, activated, deactivated);
    if (changed) applyField(e.value, f, v);
    e.activated |= activated;
    e.deactivated |= deactivated;
    e.changed |= changed;
  }
}

// The region: a circle's mode (the only one a click makes), or the drawn region with a strip's
// width and, for the next placement, the button that starts drawing it (paper §4.2).
void drawRegion(EditContext& ctx, StrokeTool& stroke, WidgetRects& rects, bool editing, EditorEdit& e) {
  const std::string drawn = drawnRegionOf(e.value.pattern);
  if (drawn.empty()) {
    static const char* modes[] = {"circle"};
    int m = 0;
    ImGui::Combo("region mode", &m, modes, 1);
    return;
  }
  ImGui::Text("region: %s (drawn on the model)", drawn.c_str());
  if (drawn == "strip") drawFields({stripWidthField(e.value, ctx.modelDiagonal())}, rects, e);
  if (!editing) {
    if (ImGui::Button(stroke.active() ? "drawing... (Enter, Esc)" : "draw region (D)")) stroke.start(ctx);
    recordItem(rects, "draw region", 0, 1, false);
  }
}

// A mirrored entry: two cuts, the partner reflected in a plane of the model's principal axes
// (scene/mirror.h; "auto": the one it is most symmetric about). Editing it edits both.
void drawMirror(WidgetRects& rects, EditorEdit& e) {
  const scene::Placement& p = e.value;
  bool mirrored = p.mirror.has_value();
  e.mirror = p.mirror;
  if (ImGui::Checkbox("mirror", &mirrored)) e.mirror = mirrored ? std::optional(scene::MirrorSpec{}) : std::nullopt;
  if (ImGui::IsItemHovered()) ImGui::SetTooltip("cut a mirror image too (M)");
  recordItem(rects, "mirror", 0, 1, false);
  if (!mirrored || !p.mirror || mirrorChoice(*p.mirror) < 0) return;
  const int current = mirrorChoice(*p.mirror);
  for (int k = 0; k < 4; ++k) {
    if (k % 2) ImGui::SameLine();  // two to a row: the panel is narrow
    if (ImGui::RadioButton(kMirrorChoices[k], current == k) && current != k) e.mirror = mirrorOfChoice(k);
    if (ImGui::IsItemHovered())
      ImGui::SetTooltip(k == 0 ? "the principal plane the model is most symmetric about"
                               : "the plane normal to principal axis %d (0: largest spread)", k - 1);
    recordItem(rects, kMirrorChoices[k], 0, 1, false);
  }
}

}  // namespace

void drawEditorPanel(EditContext& ctx, StrokeTool& stroke, WidgetRects& rects) {
  const auto selected = ctx.selectedPlacement();
  EditorEdit e;
  e.value = ctx.shownPlacement();
  const pattern::PatternInfo* info = nullptr;
  try {
    info = &pattern::patternInfo(e.value.pattern);
  } catch (const Error&) {
  }
  if (selected)
    ImGui::Text("Placement %zu: %s", *selected, e.value.pattern.c_str());
  else
    ImGui::Text("Next placement: %s", e.value.pattern.c_str());
  if (info) {
    // The manufacturability check's two parameters (every pattern has them) under a header of
    // their own, closed: the pattern's own parameters first.
    std::vector<EditorField> own, check;
    for (EditorField& f : paramFields(e.value, *info))
      (f.label == "check" || f.label == "min_width" ? check : own).push_back(std::move(f));
    drawFields(own, rects, e);
    if (!check.empty() && ImGui::CollapsingHeader("manufacturability check")) drawFields(check, rects, e);
  }
  ImGui::Separator();
  drawFields(placementFields(e.value, ctx.defaultScale(e.value.pattern)), rects, e);
  drawRegion(ctx, stroke, rects, selected.has_value(), e);
  drawMirror(rects, e);
  if (applyEditorEdit(ctx, stroke, e)) return;
  if (!selected) {
    if (stroke.active())
      if (const auto& d = ctx.session().draft()) drawDraftReadout(*d);
    return;
  }
  drawPlacementReadout(ctx.session(), *selected);
}

}  // namespace jz::app

#include "app/editor_panel.h"

#include <imgui.h>

#include "app/editor_fields.h"
#include "app/readout_panel.h"
#include "app/ui_widgets.h"
#include "core/error.h"
#include "pattern/pattern_registry.h"

namespace jz::app {
namespace {

// The key button's look for target at the session's time.
KeyMark keyMarkOf(const EditSession& session, const TrackTarget& target) {
  const int tr = trackIndex(session.doc(), target);
  if (tr < 0) return KeyMark::None;
  for (const scene::TrackKey& k : session.doc().animation.tracks[std::size_t(tr)].keys)
    if (k.t == session.time()) return KeyMark::KeyHere;
  return KeyMark::Animated;
}

// The sliders; with a selected placement each animatable one has its key button before it.
void drawFields(EditContext& ctx, const std::vector<EditorField>& fields, WidgetRects& rects, EditorEdit& e) {
  const auto selected = ctx.selectedPlacement();
  for (const EditorField& f : fields) {
    const auto target = selected ? trackOf(f, *selected) : std::nullopt;
    if (target) {
      if (drawKeyButton(f.label, keyMarkOf(ctx.session(), *target), ctx.session().time(), rects)) e.key = target;
      ImGui::SameLine(0, 2);
    }
    double v = 0;
    bool activated = false, deactivated = false;
    const bool changed = drawSlider(f, rects, v, activated, deactivated, target ? keyButtonWidth() + 2 : 0);
    if (changed) applyField(e.value, f, v);
    e.activated |= activated;
    e.deactivated |= deactivated;
    e.changed |= changed;
  }
}

// The region: a circle's mode (the only one a click makes), or the drawn region with a strip's
// width and, for the next placement, the button that starts drawing it (paper §4.2).
void drawRegion(EditContext& ctx, StrokeTool& stroke, WidgetRects& rects, bool editing, EditorEdit& e) {
  const scene::RegionMode drawn = drawnRegionOf(e.value.pattern);
  if (drawn == scene::RegionMode::Circle) return;  // a circle about the anchor: its k is the region
  ImGui::Text("region: %s (drawn on the model)", std::string(scene::toString(drawn)).c_str());
  if (drawn == scene::RegionMode::Strip) drawFields(ctx, {stripWidthField(e.value, ctx.modelDiagonal())}, rects, e);
  if (!editing) {
    ImGui::PushTextWrapPos();
    ImGui::TextDisabled(drawn == scene::RegionMode::Strip ? "drag along the model to draw its line (one stroke)"
                                         : "drag around a region of the model to fill it (one stroke)");
    ImGui::PopTextWrapPos();
    if (ImGui::Button(stroke.active() ? "drawing... (Enter, Esc)" : "draw by points (D)")) stroke.start(ctx);
    recordItem(rects, "draw region", 0, 1, false);
  }
}

// A mirrored entry: two cuts, the partner reflected in a plane (scene/mirror.h): "auto" (the
// principal plane the model is most symmetric about), a principal plane, or a given one (a
// point and a normal, typed, or "partner here": the plane between the anchor and a click).
void drawMirror(EditContext& ctx, WidgetRects& rects, EditorEdit& e) {
  const scene::Placement& p = e.value;
  bool mirrored = p.mirror.has_value();
  e.mirror = p.mirror;
  if (ImGui::Checkbox("mirror", &mirrored)) e.mirror = mirrored ? std::optional(scene::MirrorSpec{}) : std::nullopt;
  if (ImGui::IsItemHovered()) ImGui::SetTooltip("cut a mirror image too (M)");
  recordItem(rects, "mirror", 0, 1, false);
  if (!mirrored || !p.mirror) return;
  const auto selected = ctx.selectedPlacement();
  const std::optional<scene::MirrorPlane> plane = selected ? ctx.session().states()[*selected].plane : std::nullopt;
  const int current = mirrorChoice(*p.mirror);
  for (int k = 0; k < kMirrorChoiceCount; ++k) {
    if (k % 2) ImGui::SameLine();  // two to a row: the panel is narrow
    if (ImGui::RadioButton(kMirrorChoices[k], current == k) && current != k) e.mirror = mirrorOfChoice(k, plane);
    if (ImGui::IsItemHovered())
      ImGui::SetTooltip(k == 0   ? "the principal plane the model is most symmetric about"
                        : k == 4 ? "a plane through a point, with a normal"
                                 : "the plane normal to principal axis %d (0: largest spread)",
                        k - 1);
    recordItem(rects, kMirrorChoices[k], 0, 1, false);
  }
  if (current == 4) {
    float point[3] = {float(p.mirror->point.x), float(p.mirror->point.y), float(p.mirror->point.z)};
    float normal[3] = {float(p.mirror->normal.x), float(p.mirror->normal.y), float(p.mirror->normal.z)};
    ImGui::InputFloat3("point", point, "%.4g");
    if (ImGui::IsItemDeactivatedAfterEdit()) {
      scene::MirrorSpec m = *p.mirror;
      m.point = Vec3(point[0], point[1], point[2]);
      e.mirror = m;
    }
    ImGui::InputFloat3("normal", normal, "%.4g");
    if (ImGui::IsItemDeactivatedAfterEdit() && glm::length(Vec3(normal[0], normal[1], normal[2])) > 0) {
      scene::MirrorSpec m = *p.mirror;
      m.normal = glm::normalize(Vec3(normal[0], normal[1], normal[2]));
      e.mirror = m;
    }
  }
  if (selected) {
    if (ImGui::Button("partner here")) e.pickPartner = true;
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("then click where the partner should be: the plane between it and the anchor");
    recordItem(rects, "partner here", 0, 1, false);
  }
  if (plane) {
    ImGui::PushTextWrapPos();
    ImGui::TextDisabled("%s", plane->how.c_str());
    ImGui::PopTextWrapPos();
  }
}

// The values that are not sliders but animated too: the anchor and the visibility.
void drawAnimatedExtras(EditContext& ctx, std::size_t i, WidgetRects& rects, EditorEdit& e) {
  const EditSession& session = ctx.session();
  const TrackTarget anchor{scene::TrackKind::Anchor, int(i), ""};
  if (drawKeyButton("anchor", keyMarkOf(session, anchor), session.time(), rects)) e.key = anchor;
  ImGui::SameLine(0, 2);
  // (Nothing here changes while the placement is dragged: the frame then redraws only the preview.)
  ImGui::AlignTextToFramePadding();
  ImGui::TextUnformatted(session.anchorOf(i).face >= 0 ? "anchor" : "anchor: off the model");
  if (ImGui::IsItemHovered()) ImGui::SetTooltip("where it is on the model: drag the placement to move it");
  ImGui::SameLine(0, 24);
  const TrackTarget visible{scene::TrackKind::Visible, int(i), ""};
  if (drawKeyButton("visible", keyMarkOf(session, visible), session.time(), rects)) e.key = visible;
  ImGui::SameLine(0, 2);
  bool shown = session.visible(i);
  if (ImGui::Checkbox("visible", &shown)) e.visible = shown;
  if (ImGui::IsItemHovered()) ImGui::SetTooltip("shown from this time on (a key of its visibility track)");
  recordItem(rects, "visible", 0, 1, false);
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
  if (info && ImGui::IsItemHovered()) ImGui::SetTooltip("%s", info->title.c_str());
  if (selected && !ctx.session().doc().animation.empty()) {
    ImGui::PushTextWrapPos();
    ImGui::TextDisabled("values at t = %s s (an edit of an animated value keys it)",
                        pattern::formatNumber(ctx.session().time()).c_str());
    ImGui::PopTextWrapPos();
  }
  if (info) {
    // Each slider offers the values accepted with the others as they are (not made again
    // while one is held: its own range depends on the others only). The manufacturability
    // check's two parameters (every pattern has them) under a header of their own, closed:
    // the pattern's own parameters first.
    std::vector<EditorField> own, check;
    for (EditorField& f : paramFields(e.value, *info, &ctx.ranges.of(e.value, ImGui::IsAnyItemActive())))
      (f.label == "check" || f.label == "min_width" ? check : own).push_back(std::move(f));
    drawFields(ctx, own, rects, e);
    if (!check.empty()) {
      const bool open = ImGui::CollapsingHeader("manufacturability check");
      recordItem(rects, "manufacturability check", 0, 1, false);  // a replay may open it
      if (open) drawFields(ctx, check, rects, e);
    }
  }
  ImGui::Separator();
  drawFields(ctx, placementFields(e.value, ctx.defaultScale(e.value.pattern)), rects, e);
  if (selected) drawAnimatedExtras(ctx, *selected, rects, e);
  drawRegion(ctx, stroke, rects, selected.has_value(), e);
  drawMirror(ctx, rects, e);
  if (applyEditorEdit(ctx, stroke, e)) return;
  if (!selected) {
    if (stroke.active())
      if (const auto& d = ctx.session().draft()) {
        const std::optional<scene::Placement> drawn = stroke.placement(ctx);
        drawDraftReadout(*d, drawn ? drawn->region : e.value.region);
      }
    return;
  }
  drawPlacementReadout(ctx.session(), *selected);
}

}  // namespace jz::app

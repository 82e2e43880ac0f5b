#include "app/editor_fields.h"

#include <algorithm>

#include "app/edit_commands.h"
#include "core/error.h"

namespace jz::app {

const char* const kMirrorChoices[4] = {"plane auto", "plane 0", "plane 1", "plane 2"};

std::vector<EditorField> paramFields(const scene::Placement& p, const pattern::PatternInfo& info) {
  const pattern::ParamValues values = [&] {
    try {
      return pattern::resolveParams(info, p.params).values();
    } catch (const Error&) {
      return pattern::defaultParams(info);
    }
  }();
  std::vector<EditorField> fields;
  for (const pattern::ParamSpec& spec : info.params) {
    EditorField f;
    f.target = EditorField::Target::Param;
    f.label = spec.name;
    f.value = values.at(spec.name);
    f.lo = spec.minValue;
    f.hi = spec.maxValue;
    f.integer = spec.integer;
    // The unit goes into the printf format ImGui shows: '%' doubled.
    f.format = spec.integer ? "%d " : "%.3f ";
    for (char c : spec.unit) {
      f.format += c;
      if (c == '%') f.format += '%';
    }
    f.hasTooltip = true;
    f.tooltip = spec.meaning;
    fields.push_back(std::move(f));
  }
  return fields;
}

std::vector<EditorField> placementFields(const scene::Placement& p, double s0) {
  using T = EditorField::Target;
  return {
      {T::Scale, "scale", p.scale, s0 / 20, s0 * 20, false, true, "%.4g", true,
       "model units per pattern unit (Ctrl+wheel, Ctrl+drag)"},
      {T::Rotation, "rotation", p.rotationDeg, -180, 180, false, false, "%.1f degrees", true,
       "counter-clockwise on screen (Shift+wheel, Shift+drag)"},
      {T::RegionK, "region k", p.region.k, 1.0, 5.0, false, false, "%.2f x radius", true,
       "surface region radius T = k x pattern radius (paper 4.1)"},
  };
}

EditorField stripWidthField(const scene::Placement& p, double diag) {
  return {EditorField::Target::StripWidth, "strip width", p.region.width > 0 ? p.region.width : 0.05 * diag,
          0.005 * diag, 0.3 * diag, false, true, "%.4g", false, ""};
}

void applyField(scene::Placement& p, const EditorField& f, double value) {
  switch (f.target) {
    case EditorField::Target::Param: p.params[f.label] = value; break;
    case EditorField::Target::Scale: p.scale = value; break;
    case EditorField::Target::Rotation: p.rotationDeg = value; break;
    case EditorField::Target::RegionK: p.region.k = value; break;
    case EditorField::Target::StripWidth: p.region.width = value; break;
  }
}

int mirrorChoice(const scene::MirrorSpec& m) {
  if (m.plane == scene::MirrorPlaneKind::Given) return -1;
  return m.plane == scene::MirrorPlaneKind::Auto ? 0 : 1 + m.axis;
}

scene::MirrorSpec mirrorOfChoice(int k) {
  scene::MirrorSpec m;
  m.plane = k == 0 ? scene::MirrorPlaneKind::Auto : scene::MirrorPlaneKind::Principal;
  m.axis = std::max(0, k - 1);
  return m;
}

bool applyEditorEdit(EditContext& ctx, StrokeTool& stroke, const EditorEdit& e) {
  const auto selected = ctx.selectedPlacement();
  scene::Placement p = e.value;
  if (e.mirror != p.mirror) {
    if (selected) {
      setMirror(ctx, *selected, e.mirror);
      return true;
    }
    p.mirror = e.mirror;
  }
  EditSession& session = ctx.session();
  if (!selected) {
    const bool changed = !samePlacement(ctx.next, p) || ctx.next.region.width != p.region.width;
    ctx.next = p;
    if (stroke.active() && changed && e.deactivated) stroke.updateDraft(ctx);  // the drawn region again
    return false;
  }
  if (e.activated) session.beginGesture(*selected);
  if (e.changed) {
    if (!session.gestureIndex()) session.beginGesture(*selected);
    session.updateGesture(p);
  }
  if (e.deactivated) session.endGesture();
  return false;
}

}  // namespace jz::app

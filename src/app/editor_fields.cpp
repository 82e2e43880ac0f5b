#include "app/editor_fields.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <regex>

#include "app/edit_commands.h"
#include "core/error.h"
#include "pattern/param_range.h"
#include "pattern/param_schema.h"

namespace jz::app {

const char* const kMirrorChoices[kMirrorChoiceCount] = {"plane auto", "plane 0", "plane 1", "plane 2", "plane given"};

bool isPatternLength(const std::string& unit) { return unit == "model units" || unit == "pattern units"; }

std::string shownText(const EditorField& f, double v) {
  char buf[160];
  if (f.integer)
    std::snprintf(buf, sizeof buf, f.format.c_str(), int(std::lround(v)));
  else
    std::snprintf(buf, sizeof buf, f.format.c_str(), v);
  return buf;
}

namespace {

// A printf format showing text as it is ('%' doubled).
std::string literal(const std::string& text) {
  std::string out;
  for (char c : text) {
    out += c;
    if (c == '%') out += '%';
  }
  return out;
}

}  // namespace

std::map<int, std::string> valueNames(const pattern::ParamSpec& spec) {
  if (!spec.integer) return {};
  std::map<int, std::string> names;
  static const std::regex named(R"((-?\d+) = ([A-Za-z][A-Za-z-]*))");
  for (auto it = std::sregex_iterator(spec.meaning.begin(), spec.meaning.end(), named); it != std::sregex_iterator(); ++it)
    names[std::stoi((*it)[1].str())] = (*it)[2].str();
  for (int v = int(std::lround(spec.minValue)); v <= int(std::lround(spec.maxValue)); ++v)
    if (!names.count(v)) return {};  // not every value named: a count with remarks
  return names;
}

std::vector<EditorField> paramFields(const scene::Placement& p, const pattern::PatternInfo& info,
                                     const AcceptedRanges* accepted) {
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
    f.hasTooltip = true;
    if (isPatternLength(spec.unit)) {
      // The schema's lengths are the pattern's (model units at scale 1): what the model gets
      // is the value times the placement's scale, shown beside it.
      char model[64];
      std::snprintf(model, sizeof model, "%.3g", f.value * p.scale);
      f.unit = "pattern units";
      f.format = "%.3f (model " + literal(model) + ")";
      f.tooltip = spec.meaning + "\nin pattern units; on the model x scale " + pattern::formatNumber(p.scale) +
                  " = " + model + " model units";
    } else if (const auto names = valueNames(spec); names.count(int(std::lround(f.value)))) {
      // A choice ("0 = off, 1 = warn, 2 = refuse"): the value's name, not a count.
      f.unit = spec.unit;
      f.format = "%d " + literal(names.at(int(std::lround(f.value))));
      f.tooltip = spec.meaning;
    } else {
      f.unit = spec.unit;
      f.format = (spec.integer ? "%d " : "%.3f ") + literal(spec.unit);
      f.tooltip = spec.meaning;
    }
    if (accepted && accepted->count(spec.name)) {
      // The slider offers what the pattern accepts with the other values as they are.
      const auto& ranges = accepted->at(spec.name);
      const std::string schema = pattern::formatNumber(spec.minValue) + " .. " + pattern::formatNumber(spec.maxValue);
      if (const auto r = pattern::rangeHolding(ranges, f.value)) {
        f.limited = r->lo > spec.minValue || r->hi < spec.maxValue;
        f.lo = r->lo;
        f.hi = r->hi;
        if (f.limited)
          f.tooltip += "\naccepted here: " + pattern::formatNumber(r->lo) + " .. " + pattern::formatNumber(r->hi) +
                       " with the other values as they are (the schema's range: " + schema + ")";
      } else {
        f.refused = true;
        std::string where;
        for (const auto& r : ranges)
          where += (where.empty() ? "" : ", ") + pattern::formatNumber(r.lo) + " .. " + pattern::formatNumber(r.hi);
        f.tooltip += "\nthis value is refused with the other values as they are; accepted: " +
                     (where.empty() ? std::string("none (change another value)") : where);
      }
    }
    fields.push_back(std::move(f));
  }
  return fields;
}

std::vector<EditorField> placementFields(const scene::Placement& p, double s0) {
  using T = EditorField::Target;
  std::vector<EditorField> fields = {
      {T::Scale, "scale", p.scale, s0 / 20, s0 * 20, false, true, "%.4g", "model units per pattern unit", true,
       "model units per pattern unit (Ctrl+wheel, Ctrl+drag)"},
      {T::Rotation, "rotation", p.rotationDeg, -180, 180, false, false, "%.1f degrees", "degrees", true,
       "counter-clockwise on screen (Shift+wheel, Shift+drag)"},
  };
  // k sizes a circle region only: a strip has its width, a boundary its outline.
  if (p.region.mode == scene::RegionMode::Circle)
    fields.push_back({T::RegionK, "region k", p.region.k, 1.0, 5.0, false, false, "%.2f x radius", "pattern radii",
                      true, "surface region radius T = k x pattern radius (paper 4.1)"});
  return fields;
}

EditorField stripWidthField(const scene::Placement& p, double diag) {
  return {EditorField::Target::StripWidth, "strip width", p.region.width > 0 ? p.region.width : 0.05 * diag,
          0.005 * diag, 0.3 * diag, false, true, "%.4g model units", "model units", true,
          "the strip's width on the model (model units)"};
}

void applyField(scene::Placement& p, const EditorField& f, double value) {
  switch (f.target) {
    case EditorField::Target::Param: p.params[f.label] = value; break;
    case EditorField::Target::Scale: p.scale = value; break;
    case EditorField::Target::Rotation: p.rotationDeg = value; break;
    case EditorField::Target::RegionK: p.region.k = value; break;
    case EditorField::Target::StripWidth: p.region.width = value; break;
    case EditorField::Target::Other: break;
  }
}

int mirrorChoice(const scene::MirrorSpec& m) {
  if (m.plane == scene::MirrorPlaneKind::Given) return 4;
  return m.plane == scene::MirrorPlaneKind::Auto ? 0 : 1 + m.axis;
}

scene::MirrorSpec mirrorOfChoice(int k, const std::optional<scene::MirrorPlane>& from) {
  scene::MirrorSpec m;
  if (k == 4) {
    m.plane = scene::MirrorPlaneKind::Given;
    if (from) {
      m.point = from->point;
      m.normal = from->normal;
    }
    return m;
  }
  m.plane = k == 0 ? scene::MirrorPlaneKind::Auto : scene::MirrorPlaneKind::Principal;
  m.axis = std::max(0, k - 1);
  return m;
}

std::optional<scene::MirrorSpec> planeBetween(const Vec3& a, const Vec3& b) {
  const Vec3 d = b - a;
  const double len = glm::length(d);
  if (!(len > 0)) return std::nullopt;
  scene::MirrorSpec m;
  m.plane = scene::MirrorPlaneKind::Given;
  m.point = 0.5 * (a + b);
  m.normal = d / len;
  return m;
}

std::optional<TrackTarget> trackOf(const EditorField& f, std::size_t i) {
  switch (f.target) {
    case EditorField::Target::Param: return TrackTarget{scene::TrackKind::Param, int(i), f.label};
    case EditorField::Target::Scale: return TrackTarget{scene::TrackKind::Scale, int(i), ""};
    case EditorField::Target::Rotation: return TrackTarget{scene::TrackKind::Rotation, int(i), ""};
    default: return std::nullopt;
  }
}

bool applyEditorEdit(EditContext& ctx, StrokeTool& stroke, const EditorEdit& e) {
  const auto selected = ctx.selectedPlacement();
  scene::Placement p = e.value;
  if (selected && e.key) {
    keyValue(ctx, *selected, *e.key);
    return true;
  }
  if (selected && e.visible) {
    setPlacementVisible(ctx, *selected, *e.visible);
    return true;
  }
  if (selected && e.pickPartner) {
    ctx.pickPartnerFor = selected;
    ctx.session().setMessage("click where the mirror partner should be: the plane between it and the anchor");
    return true;
  }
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

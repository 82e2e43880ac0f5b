#pragma once
// The editor panel's model: the sliders it shows for a placement, each with its label, range,
// format and tooltip, taken in this one place from the parameter schema (pattern/param_schema.h,
// the tables `jianzhi patterns` prints) and the placement's own fields; and what an edit in the
// panel does to the document. No ImGui here: editor_panel.cpp draws these.
#include <optional>
#include <string>
#include <vector>

#include "app/edit_context.h"
#include "app/stroke_tool.h"
#include "pattern/param_schema.h"

namespace jz::app {

struct EditorField {
  enum class Target { Param, Scale, Rotation, RegionK, StripWidth };
  Target target = Target::Param;
  std::string label;  // the slider's label (and a replay's name for it); a Param's name
  double value = 0, lo = 0, hi = 1;
  bool integer = false, logarithmic = false;
  std::string format;         // the printf format ImGui shows the value with
  bool hasTooltip = false;
  std::string tooltip;
};

/// One slider per parameter of info (the schema's range, unit and meaning), at p's values
/// (the defaults where p's cannot be resolved).
std::vector<EditorField> paramFields(const scene::Placement& p, const pattern::PatternInfo& info);
/// Scale (logarithmic, defaultScale / 20 .. x 20), rotation and the circle region's k.
std::vector<EditorField> placementFields(const scene::Placement& p, double defaultScale);
/// A strip's width (logarithmic, 0.5% .. 30% of the model's diagonal; 5% when unset).
EditorField stripWidthField(const scene::Placement& p, double modelDiagonal);
/// p with field f set to value.
void applyField(scene::Placement& p, const EditorField& f, double value);

/// The mirror plane choices the editor offers: "plane auto", then principal planes 0..2.
extern const char* const kMirrorChoices[4];
/// Which of kMirrorChoices m is (-1 for a given plane, which the editor does not offer).
[[nodiscard]] int mirrorChoice(const scene::MirrorSpec& m);
[[nodiscard]] scene::MirrorSpec mirrorOfChoice(int choice);

/// What the editor's widgets did in a frame.
struct EditorEdit {
  scene::Placement value;                  // the shown placement with the sliders' changes
  bool activated = false;                  // a slider was taken hold of
  bool deactivated = false;                // a slider was let go
  bool changed = false;                    // a slider moved
  std::optional<scene::MirrorSpec> mirror;  // the mirror wanted (value.mirror: as it was)
};

/// Applies an edit: to the selected placement, as one gesture from taking hold of a slider to
/// letting go (a mirror change is an edit of its own, and then true: the rest of the panel is
/// not drawn this frame); else to the next placement, whose drawn region's draft is made again
/// when a slider is let go.
bool applyEditorEdit(EditContext& ctx, StrokeTool& stroke, const EditorEdit& edit);

}  // namespace jz::app

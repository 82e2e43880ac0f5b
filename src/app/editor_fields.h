#pragma once
// The editor panel's model: the sliders it shows for a placement, each with its label, range,
// format and tooltip, taken in this one place from the parameter schema (pattern/param_schema.h,
// the tables `jianzhi patterns` prints) and the placement's own fields; and what an edit in the
// panel does to the document. No ImGui here: editor_panel.cpp draws these.
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "app/animation_edit.h"
#include "app/edit_context.h"
#include "app/param_ranges.h"
#include "app/stroke_tool.h"
#include "pattern/param_schema.h"

namespace jz::app {

struct EditorField {
  enum class Target { Param, Scale, Rotation, RegionK, StripWidth, Other };  // Other: not a placement's
  Target target = Target::Param;
  std::string label;  // the slider's label (and a replay's name for it); a Param's name
  double value = 0, lo = 0, hi = 1;
  bool integer = false, logarithmic = false;
  std::string format;         // the printf format ImGui shows the value with
  /// What the value is in: "pattern units" for a pattern's lengths (the model gets them times
  /// the placement's scale, which the format shows beside), else the schema's unit.
  std::string unit;
  bool hasTooltip = false;
  std::string tooltip;
  /// A parameter: its range is the part of the schema's the pattern accepts given the other
  /// parameters (limited), or its value is refused given them (refused: the schema's range).
  bool limited = false, refused = false;
};

/// Whether a schema unit is a length of the pattern (pattern units: model units at scale 1).
[[nodiscard]] bool isPatternLength(const std::string& schemaUnit);
/// The names an integer parameter's meaning gives every one of its values ("manufacturability
/// check: 0 = off, 1 = warn, 2 = refuse"); empty when some value has none.
[[nodiscard]] std::map<int, std::string> valueNames(const pattern::ParamSpec& spec);
/// The text a field shows for value v (its format applied).
[[nodiscard]] std::string shownText(const EditorField& f, double v);

/// One slider per parameter of info (the schema's range, unit and meaning), at p's values
/// (the defaults where p's cannot be resolved). A length shows its value in pattern units and
/// what it is on the model (times p.scale). With accepted (app/param_ranges.h), each range is
/// the one of the values the pattern accepts given the others that holds the value.
std::vector<EditorField> paramFields(const scene::Placement& p, const pattern::PatternInfo& info,
                                     const AcceptedRanges* accepted = nullptr);
/// Scale (logarithmic, defaultScale / 20 .. x 20), rotation and, for a circle region only, its k.
std::vector<EditorField> placementFields(const scene::Placement& p, double defaultScale);
/// A strip's width (logarithmic, 0.5% .. 30% of the model's diagonal; 5% when unset).
EditorField stripWidthField(const scene::Placement& p, double modelDiagonal);
/// p with field f set to value.
void applyField(scene::Placement& p, const EditorField& f, double value);

/// The mirror plane choices the editor offers, as a scene file allows them: "plane auto",
/// principal planes 0..2, and a given plane (a point and a normal).
inline constexpr int kMirrorChoiceCount = 5;
extern const char* const kMirrorChoices[kMirrorChoiceCount];
/// Which of kMirrorChoices m is.
[[nodiscard]] int mirrorChoice(const scene::MirrorSpec& m);
/// The spec of a choice; a given plane starts as `from` (the plane the entry has now).
[[nodiscard]] scene::MirrorSpec mirrorOfChoice(int choice, const std::optional<scene::MirrorPlane>& from = std::nullopt);
/// The given plane that mirrors point a onto point b: through their midpoint, normal along
/// b - a (what "partner here" makes of a click). nullopt when a and b are the same point.
[[nodiscard]] std::optional<scene::MirrorSpec> planeBetween(const Vec3& a, const Vec3& b);

/// The track a field's value would be keyed in (scale, rotation, a parameter), or nullopt for
/// one that is not animated (region k, strip width).
[[nodiscard]] std::optional<TrackTarget> trackOf(const EditorField& f, std::size_t placement);

/// What the editor's widgets did in a frame.
struct EditorEdit {
  scene::Placement value;                  // the shown placement with the sliders' changes
  bool activated = false;                  // a slider was taken hold of
  bool deactivated = false;                // a slider was let go
  bool changed = false;                    // a slider moved
  std::optional<scene::MirrorSpec> mirror;  // the mirror wanted (value.mirror: as it was)
  std::optional<TrackTarget> key;          // a key button was pressed: key this value now
  std::optional<bool> visible;             // the visibility was changed to this
  bool pickPartner = false;                // "partner here": the next click gives the plane
};

/// Applies an edit: to the selected placement, as one gesture from taking hold of a slider to
/// letting go (a mirror change, a key and a visibility change are edits of their own, and
/// then true: the rest of the panel is not drawn this frame); else to the next placement,
/// whose drawn region's draft is made again when a slider is let go.
bool applyEditorEdit(EditContext& ctx, StrokeTool& stroke, const EditorEdit& edit);

}  // namespace jz::app

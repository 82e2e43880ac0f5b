#pragma once
// The parameter schema: one table per pattern, the single source for scene-file validation,
// `jianzhi patterns`, the viewer's sliders and animation tracks.
#include <map>
#include <string>
#include <string_view>
#include <vector>

namespace jz::pattern {

struct ParamSpec {
  std::string name;     // identifier used in scene files and on the command line, e.g. "l_e"
  std::string meaning;  // one line for humans
  std::string unit;     // "model units", "degrees", "ratio", "count"
  double defaultValue = 0;
  double minValue = 0;  // inclusive
  double maxValue = 0;  // inclusive
  bool integer = false; // counts; resolveParams rounds these to the nearest whole number
};

/// What a pattern does with PatternInput::points; every use is optional. Stroke and
/// CentralLine are the patterns that follow a drawn curve (region mode strip, the viewer's
/// stroke); without points they build a default line.
enum class PointsUse {
  None,         // takes no points
  Stroke,       // the points are the pattern: a stroke through them (free-line)
  CentralLine,  // a spline the motifs are laid along (crescent-bars; the x axis without)
  Outline,      // a flat region outline, instead of a drawn one (crescent-region)
};

struct PatternInfo {
  std::string id, title, description;
  std::vector<ParamSpec> params;
  PointsUse points = PointsUse::None;
  bool needsRegion = false;  // uses PatternInput::region (crescent-region)
  /// What to change when the pattern's holes overlap or enclose paper, e.g. "make l_w or n
  /// smaller" (the manufacturability check's advice).
  std::string overlapAdvice;
  /// The rules between parameters that the build checks and refuses with a message, as
  /// formulas in the parameter names ("w_e >= gap + l_w: the crescents would overlap").
  /// Every pattern also keeps the manufacturability check (min_width) whatever its rules.
  std::vector<std::string> constraints;
  bool takesPoints() const { return points != PointsUse::None; }
  bool followsCurve() const { return points == PointsUse::Stroke || points == PointsUse::CentralLine; }
};

using ParamValues = std::map<std::string, double>;

class Params;

/// Defaults overridden by given, after checking every given value: an unknown name, a
/// non-finite value or a value outside [min, max] throws jz::Error(InvalidArgument) with e.g.
/// "pattern 'eye1': parameter 'l_e' = 5 is out of range [0.1, 3]". Integer parameters are
/// rounded to the nearest whole number (after the range check).
Params resolveParams(const PatternInfo& info, const ParamValues& given = {});

/// A pattern's parameters resolved against its schema (resolveParams): every parameter
/// present, each in range, counts whole. Made only by resolveParams, so what holds one (the
/// pattern's builder, a placement checked by scene/validate.h) checks none of it again.
class Params {
 public:
  /// None: the builders take the schema's defaults of the pattern they build.
  Params() = default;
  [[nodiscard]] bool empty() const { return pattern_.empty(); }
  /// The pattern whose schema these follow.
  [[nodiscard]] const std::string& pattern() const { return pattern_; }
  [[nodiscard]] const ParamValues& values() const { return values_; }
  /// A parameter of the schema (asking for another is a bug).
  [[nodiscard]] double operator[](std::string_view name) const;
  /// True when the caller gave this parameter (it did not take the default).
  [[nodiscard]] bool given(std::string_view name) const;
  bool operator==(const Params&) const = default;

 private:
  friend Params resolveParams(const PatternInfo& info, const ParamValues& given);
  std::string pattern_;
  ParamValues values_;
  std::vector<std::string> given_;  // sorted
};

/// Checks one given value as resolveParams does: a parameter of info, finite, in [min, max];
/// throws jz::Error(InvalidArgument) with resolveParams' message otherwise.
void checkParam(const PatternInfo& info, const std::string& name, double value);

/// Looks up a parameter by name; nullptr if the pattern has none of that name.
const ParamSpec* findParam(const PatternInfo& info, std::string_view name);

/// Defaults of every parameter of info.
ParamValues defaultParams(const PatternInfo& info);

/// "%g"-style formatting used in every message and listing.
std::string formatNumber(double v);

}  // namespace jz::pattern

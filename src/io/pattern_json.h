#pragma once
// The pattern schema as JSON (`jianzhi patterns --json`), from the same tables as the text.
#include <nlohmann/json.hpp>

namespace jz::io {

/// [{"id", "title", "description", "points" ("none", "stroke", "central-line" or "outline"), "needsRegion",
///   "params": [{"name", "meaning", "unit", "default", "min", "max", "integer"}]}], in
/// jz::pattern::allPatterns() order, with each pattern's "constraints", "overlap_advice" and
/// "buildable_at_defaults". The last is searched (pattern::buildableRanges: a few hundred
/// pattern builds in all); buildableRanges = false leaves it out, for a caller that only needs
/// the parameter table (the Blender add-on's properties, made when it loads).
nlohmann::json patternsJson(bool buildableRanges = true);

}  // namespace jz::io

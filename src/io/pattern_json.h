#pragma once
// The pattern schema as JSON (`jianzhi patterns --json`), from the same tables as the text.
#include <nlohmann/json.hpp>

namespace jz::io {

/// [{"id", "title", "description", "points" ("none", "stroke", "central-line" or "outline"), "needsRegion",
///   "params": [{"name", "meaning", "unit", "default", "min", "max", "integer"}]}], in
/// jz::pattern::allPatterns() order.
nlohmann::json patternsJson();

}  // namespace jz::io

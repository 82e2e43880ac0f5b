#pragma once
// The preview of an SVG design as a pattern (`jianzhi patterns --svg design.svg`): the cut as
// the gallery draws it (red sheet, white cut-outs, islands red), the anchor marked with a
// cross, the narrowest paper bridge circled, and the check's summary underneath.
#include <string>

#include "pattern/svg_pattern.h"

namespace jz::io {

/// SVG text of the preview; title goes on top (the design's file name).
std::string svgPatternPreview(const pattern::SvgPatternResult& r, const std::string& title);

}  // namespace jz::io

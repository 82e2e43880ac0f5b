#pragma once
// Reads the geometry of an SVG design (a paper-cut drawn in an illustration program or made
// for a cutting plotter) for pattern "svg". The document is parsed by tinyxml2 (Debian's
// libtinyxml2); the path-data and transform grammars are pattern/svg_design.h's. This file
// only reads: io/svg.h writes the gallery's SVGs.
//
// Read: path, rect (rounded corners too), circle, ellipse, polygon, polyline, line, inside
// svg / g / a / switch with transform attributes (nested), fill, fill-rule, display and
// visibility as attributes or in style="...". Not drawn, so skipped: defs, symbol, clipPath,
// mask, marker, pattern, gradients, metadata, title, desc, style sheets, editor namespaces.
// Refused with a message that says what to do: text (convert to paths), image (trace it),
// use (unlink the clone), lengths in units other than px.
#include <filesystem>
#include <string>

#include "pattern/svg_design.h"

namespace jz::io {

/// Throws jz::Error: IoError (cannot open), ParseError (not XML, not SVG, bad path data or
/// transform: "<file>:<line>: ..."), InvalidArgument (unsupported elements, "<file>:<line>:").
pattern::SvgDesign readSvgDesign(const std::filesystem::path& path);

/// The same from text; origin names it in messages (and becomes SvgDesign::source).
pattern::SvgDesign svgDesignFromText(const std::string& text, const std::string& origin);

}  // namespace jz::io

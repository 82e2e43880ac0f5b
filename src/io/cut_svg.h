#pragma once
// Cut files for a cutting machine (the paper-model workflow): one placement's flattened
// pattern as SVG in real units. Two Inkscape layers: "cut" holds the pattern's loops (every
// outer loop and hole: each is a line the blade follows), "score" the border of the
// placement's surface region as flattened in its chart (where the paper patch meets the rest
// of the model; scored, not cut). Chart coordinates are model units at the anchor
// (scene::preparePlacement), so lengths on the sheet are lengths on the model times
// mmPerUnit. Strokes only, no fills; cut red (#ff0000), score blue (#0000ff), the colours
// cutter software maps to operations.
#include <filesystem>
#include <string>
#include <vector>

#include "core/math.h"
#include "geom2/polygon.h"
#include "param/chart.h"

namespace jz::io {

struct CutSvgOptions {
  double mmPerUnit = 1.0;   // millimetres on the sheet per model unit (default: 1 unit = 1 mm)
  double marginMm = 5.0;    // empty border around the drawing
  double strokeMm = 0.1;    // hairline
};

/// The region border of chart as closed polylines (chart coordinates), one per border loop.
std::vector<std::vector<Vec2>> chartBorderLoops(const param::Chart& chart);

/// The SVG text. cut: pattern loops; score: polylines (closed). Throws
/// jz::Error(InvalidArgument) when mmPerUnit <= 0 or there is nothing to draw.
std::string cutSvg(const geom2::PolygonSet& cut, const std::vector<std::vector<Vec2>>& score,
                   const CutSvgOptions& options = {});

/// Writes cutSvg atomically.
void writeCutSvg(const std::filesystem::path& path, const geom2::PolygonSet& cut,
                 const std::vector<std::vector<Vec2>>& score, const CutSvgOptions& options = {});

}  // namespace jz::io

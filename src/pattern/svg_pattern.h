#pragma once
// An SVG design as a pattern ("pattern": "svg" in a scene; docs/svg-designs.md). The design's
// filled shapes are sampled to the placement's tolerance (model units), combined by their fill
// rules (nonzero, evenodd), unioned across shapes (overlaps are repaired, not refused), flipped to
// y up, scaled to the size asked for and centred on the anchor or on a given point; then the
// manufacturability check (pattern/manufacturability.h) warns or refuses.
#include <memory>
#include <string>
#include <vector>

#include "geom2/polygon.h"
#include "pattern/manufacturability.h"
#include "pattern/param_schema.h"
#include "pattern/pattern_input.h"
#include "pattern/svg_design.h"

namespace jz::pattern {

inline constexpr const char* kSvgPatternId = "svg";

/// The schema of "svg": size, width, centre, cx, cy, min_width, check.
const PatternInfo& svgPatternInfo();

/// The region the design fills, in SVG user units (y down), pairwise disjoint polygons with
/// outer loops of positive shoelace area in those coordinates. tolerance: max chord deviation,
/// user units of the document. Throws jz::Error(InvalidArgument) naming the shape (its id and
/// line) for a subpath that crosses itself, crossing subpaths of opposite direction under
/// nonzero, and "no closed shapes" when nothing is left to cut. notes receives what was
/// skipped (open subpaths, degenerate ones).
geom2::PolygonSet designRegion(const SvgDesign& design, double tolerance,
                               std::vector<std::string>* notes = nullptr);

struct SvgPatternResult {
  geom2::PolygonSet polygons;     // pattern units, y up, origin at the centre asked for
  geom2::Box2 svgBounds;          // of the filled region, SVG user units
  double unitsPerSvgUnit = 0;     // pattern units per SVG user unit
  Vec2 svgCentre{0};              // the SVG point that lands on the anchor
  ManufacturabilityReport check;  // in model units (pattern units x placement scale); points
                                  // in SVG user units
  std::vector<std::string> notes;
  [[nodiscard]] Vec2 toSvg(const Vec2& patternPoint) const {
    return {svgCentre.x + patternPoint.x / unitsPerSvgUnit, svgCentre.y - patternPoint.y / unitsPerSvgUnit};
  }
};

/// Builds the design in input.svg with input.params (resolved against svgPatternInfo(), or
/// none: its defaults) at the tolerance input.tolerance, and runs the check (in model units:
/// the pattern times input.scale). With check = 2
/// a failed check throws jz::Error(InvalidArgument, "pattern 'svg' (<file>): <problems>"); with
/// 1 it is logged as a warning. Throws when input.svg is empty.
SvgPatternResult buildSvgPatternDetailed(const PatternInput& input);

/// buildSvgPatternDetailed(input).polygons.
geom2::PolygonSet buildSvgPattern(const PatternInput& input);

}  // namespace jz::pattern

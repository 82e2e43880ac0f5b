#pragma once
// The named patterns: the public entry point of the pattern module.
//
//   const auto& info = jz::pattern::patternInfo("eye1");
//   jz::pattern::PatternInput in;  in.params = jz::pattern::resolveParams("eye1", {{"l_e", 1.2}});
//   jz::geom2::PolygonSet cut = jz::pattern::buildPattern("eye1", in);
//
// Units: lengths are pattern units (model units at placement scale 1); the origin is the
// pattern's anchor (for eye1 the centre of the cross); +x is screen right and +y screen up at
// the anchor. The placement applies scale and rotation afterwards.
#include <functional>
#include <string>
#include <string_view>
#include <vector>

#include "geom2/polygon.h"
#include "pattern/param_schema.h"
#include "pattern/pattern_input.h"

namespace jz::pattern {

/// The named patterns, in a stable order: eye1, eye2, nose, mouth, circular, sawtooth,
/// crescent-bars, crescent-region, free-line, flower, then the motifs on their own: crescent,
/// circle, triangle.
const std::vector<PatternInfo>& allPatterns();

/// Throws jz::Error(InvalidArgument, "unknown pattern 'x' (known: eye1, ...)").
const PatternInfo& patternInfo(std::string_view id);

/// resolveParams(patternInfo(id), given): defaults + range check (see param_schema.h).
Params resolveParams(std::string_view id, const ParamValues& given = {});

/// The pattern's motifs before composition plus its grey template lines, in pattern units.
PatternBuild buildPatternParts(std::string_view id, const PatternInput& input);

/// The composed pattern: motifs unioned (CGAL) into pairwise disjoint simple polygons, outer
/// loops counter-clockwise, holes clockwise. input.params are resolved for id (or none: its
/// defaults). Throws jz::Error(InvalidArgument, "pattern '<id>': ...") for missing
/// points/region, and for parameters that make pieces touch or leave paper bridges or slivers
/// thinner than the minimum feature (pattern/feature_check.h).
geom2::PolygonSet buildPattern(std::string_view id, const PatternInput& input);

/// Same as buildPattern with the parts already built (avoids building twice for drawings).
geom2::PolygonSet composePattern(std::string_view id, const PatternBuild& parts,
                                 const PatternInput& input);

/// The ids of the patterns keep accepts, in registry order, as a phrase for messages:
/// "sawtooth, crescent-bars and free-line".
std::string patternList(const std::function<bool(const PatternInfo&)>& keep);

/// Human-readable listing of every pattern and its parameters (`jianzhi patterns`).
std::string patternsText();

}  // namespace jz::pattern

#pragma once
// Are the holes the ones the pattern means? A paper-cut's motifs (§3) are each a hole with paper
// all around it; the union that composes a pattern would otherwise merge motifs that overlap
// into one hole without a word (a circular pattern with fat crescents cut as 2 holes instead of
// 8, and the star of paper between them falling out). Checked in the pattern's own units:
//  - before the union: no two motifs of different holes (PatternBuild::hole) overlap or touch;
//  - after it: no united hole encloses paper (an island, which falls out of the sheet), and
//    each hole's motifs join into one outline (the saw-tooth's teeth stand on its back).
// The width of the paper left between holes is feature_check.h's job.
#include <optional>
#include <string>

#include "geom2/polygon.h"
#include "pattern/pattern_input.h"

namespace jz::pattern {

/// Two motifs of different holes that overlap or touch, named, with where (pattern units):
/// "crescent 1 and crescent 2 overlap or touch near (0.1, 0.2)"; nothing if all are apart.
/// No CGAL: a box sweep and exact tests in double arithmetic (geom2::firstLoopsThatMeet).
std::optional<std::string> overlappingMotifs(const PatternBuild& parts);

/// The united set against what parts means: an island of paper inside a hole (its area and
/// where), or a hole whose motifs did not join (how many outlines against how many holes).
std::optional<std::string> unitedHolesProblem(const PatternBuild& parts, const geom2::PolygonSet& united);

/// The number of holes parts means (distinct PatternBuild::hole values, or one per loop).
std::size_t intendedHoles(const PatternBuild& parts);

}  // namespace jz::pattern

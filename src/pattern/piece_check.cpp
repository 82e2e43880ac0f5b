#include "pattern/piece_check.h"

#include <set>

#include "geom2/boolean.h"
#include "pattern/param_schema.h"

namespace jz::pattern {
namespace {

int holeOf(const PatternBuild& parts, std::size_t i) {
  return i < parts.hole.size() ? parts.hole[i] : -1 - int(i);  // unlisted: a hole of its own
}

std::string at(const Vec2& p) {
  std::string s = "(";  // appended, not "(" + temporary: GCC 12 warns falsely (-Wrestrict) on that
  s += formatNumber(p.x);
  s += ", ";
  s += formatNumber(p.y);
  s += ")";
  return s;
}

}  // namespace

std::size_t intendedHoles(const PatternBuild& parts) {
  std::set<int> holes;
  for (std::size_t i = 0; i < parts.loops.size(); ++i) holes.insert(holeOf(parts, i));
  return holes.size();
}

std::optional<std::string> overlappingMotifs(const PatternBuild& parts) {
  const auto met = geom2::firstLoopsThatMeet(
      parts.loops, [&](std::size_t i, std::size_t j) { return holeOf(parts, i) != holeOf(parts, j); });
  if (!met) return std::nullopt;
  const geom2::Box2 a = geom2::bounds(parts.loops[met->first]), b = geom2::bounds(parts.loops[met->second]);
  // The middle of the boxes' overlap: on or near where the two motifs meet.
  const Vec2 near = 0.5 * (glm::max(a.lo, b.lo) + glm::min(a.hi, b.hi));
  return parts.nameOf(met->first) + " and " + parts.nameOf(met->second) + " overlap or touch near " + at(near) +
         ": they would be cut as one hole, with no paper bridge between them";
}

std::optional<std::string> unitedHolesProblem(const PatternBuild& parts, const geom2::PolygonSet& united) {
  for (const geom2::Polygon& p : united)
    if (!p.holes.empty()) {
      const geom2::Box2 b = geom2::bounds(p.holes.front());
      return "the holes enclose an island of paper (area " + formatNumber(std::abs(geom2::signedArea(p.holes.front()))) +
             " near " + at(0.5 * (b.lo + b.hi)) + ") that would fall out of the sheet";
    }
  const std::size_t want = intendedHoles(parts);
  if (united.size() != want)
    return "the motifs make " + std::to_string(united.size()) + " holes where the pattern has " +
           std::to_string(want) + (united.size() > want ? " (a motif does not reach the one it belongs to)" : "");
  return std::nullopt;
}

}  // namespace jz::pattern

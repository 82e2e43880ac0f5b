#include "pattern/pattern_registry.h"

#include <cmath>
#include <cstdio>

#include "core/closest_name.h"
#include "core/error.h"
#include "geom2/boolean.h"
#include "pattern/eye.h"
#include "pattern/feature_check.h"
#include "core/log.h"
#include "pattern/common_params.h"
#include "pattern/named_patterns.h"
#include "pattern/piece_check.h"
#include "pattern/svg_pattern.h"

namespace jz::pattern {

void BuildContext::fail(const std::string& message) const {
  throw Error(ErrorCode::InvalidArgument, "pattern '" + id + "': " + message);
}

void BuildContext::requireWidth(double width, const std::string& what) const {
  if (width < minFeature)
    fail(what + " = " + formatNumber(width) + " is a sliver: thinner than the minimum feature " +
         "size " + formatNumber(minFeature));
}

namespace {

struct Entry {
  PatternInfo info;
  PatternBuilder build;
};

const std::vector<Entry>& registry() {
  static const std::vector<Entry> entries = [] {
    std::vector<Entry> e;
    e.push_back({eye1Info(), buildEye1});
    e.push_back({eye2Info(), buildEye2});
    e.push_back({noseInfo(), buildNose});
    e.push_back({mouthInfo(), buildMouth});
    e.push_back({circularInfo(), buildCircular});
    e.push_back({sawtoothInfo(), buildSawtooth});
    e.push_back({crescentBarsInfo(), buildCrescentBars});
    e.push_back({crescentRegionInfo(), buildCrescentRegion});
    e.push_back({freeLineInfo(), buildFreeLine});
    e.push_back({flowerInfo(), buildFlower});
    e.push_back({crescentInfo(), buildCrescent});
    e.push_back({circleInfo(), buildCircle});
    e.push_back({triangleInfo(), buildTriangle});
    // One manufacturability check for every pattern, with the same two parameters.
    for (Entry& x : e) {
      x.info.params.push_back(common::minWidth());
      x.info.params.push_back(common::check());
    }
    return e;
  }();
  return entries;
}

const Entry& entry(std::string_view id) {
  for (const Entry& e : registry())
    if (e.info.id == id) return e;
  // "svg" is a pattern too (a design file), though not in the registry's table.
  std::vector<std::string> known;
  for (const Entry& e : registry()) known.push_back(e.info.id);
  known.emplace_back(kSvgPatternId);
  throw Error(ErrorCode::InvalidArgument, "unknown pattern '" + std::string(id) + "'" + didYouMean(id, known) +
                                              " (known: " + choiceList(known, "and") + ")");
}

// The input's parameters for pattern info: resolved already, or the schema's defaults.
Params paramsFor(const PatternInfo& info, const PatternInput& input) {
  if (input.params.empty()) return resolveParams(info);
  JZ_ASSERT(input.params.pattern() == info.id,
            "parameters of pattern '" + input.params.pattern() + "' given to pattern '" + info.id + "'");
  return input.params;
}

BuildContext contextFor(const Entry& e, const PatternInput& input) {
  if (!(input.tolerance > 0) || !(input.minFeature >= 0))
    throw Error(ErrorCode::InvalidArgument, "pattern '" + e.info.id +
                                                "': tolerance must be positive and the minimum "
                                                "feature size non-negative");
  BuildContext ctx;
  ctx.id = e.info.id;
  ctx.params = paramsFor(e.info, input);
  ctx.input = &input;
  ctx.tol = input.tolerance;
  // min_width, when given, is a length of the pattern like the others; its default is the
  // caller's minimum feature (0.01 of a pattern unit for placements).
  ctx.minFeature = ctx.params.given("min_width") ? ctx.params["min_width"] : input.minFeature;
  return ctx;
}

}  // namespace

std::string patternList(const std::function<bool(const PatternInfo&)>& keep) {
  std::vector<std::string> ids;
  for (const Entry& e : registry())
    if (keep(e.info)) ids.push_back(e.info.id);
  std::string out;
  for (std::size_t i = 0; i < ids.size(); ++i)
    out += (i == 0 ? "" : i + 1 == ids.size() ? " and " : ", ") + ids[i];
  return out;
}

const std::vector<PatternInfo>& allPatterns() {
  static const std::vector<PatternInfo> infos = [] {
    std::vector<PatternInfo> v;
    for (const Entry& e : registry()) v.push_back(e.info);
    return v;
  }();
  return infos;
}

const PatternInfo& patternInfo(std::string_view id) {
  if (id == kSvgPatternId) return svgPatternInfo();  // not in allPatterns(): it needs a design
  return entry(id).info;
}

Params resolveParams(std::string_view id, const ParamValues& given) {
  return resolveParams(patternInfo(id), given);
}

PatternBuild buildPatternParts(std::string_view id, const PatternInput& input) {
  if (id == kSvgPatternId) {  // built whole (fill rules make holes); parts = its loops, to draw
    PatternBuild b;
    for (const geom2::Polygon& p : buildSvgPattern(input)) {
      b.loops.push_back(p.outer);
      b.loops.insert(b.loops.end(), p.holes.begin(), p.holes.end());
    }
    return b;
  }
  const Entry& e = entry(id);
  const BuildContext ctx = contextFor(e, input);
  // A pattern never silently ignores what it was given.
  if (!input.points.empty() && !e.info.takesPoints())
    ctx.fail("takes no points (" + patternList([](const PatternInfo& i) { return i.takesPoints(); }) + " do)");
  if (!input.region.empty() && !e.info.needsRegion) ctx.fail("takes no region outline");
  return e.build(ctx);
}

geom2::PolygonSet composePattern(std::string_view id, const PatternBuild& parts,
                                 const PatternInput& input) {
  if (id == kSvgPatternId) return buildSvgPattern(input);
  const Entry& e = entry(id);
  const BuildContext ctx = contextFor(e, input);
  // CGAL's Boolean operations require simple input polygons (invalid input is undefined
  // behaviour in release builds), so every motif is checked first.
  for (std::size_t i = 0; i < parts.loops.size(); ++i)
    if (parts.loops[i].size() < 3 || !geom2::isSimple(parts.loops[i]))
      ctx.fail("motif " + std::to_string(i + 1) + " of " + std::to_string(parts.loops.size()) +
               " is degenerate or crosses itself for these parameters");
  // The manufacturability check (params.check: 0 off, 1 warn, 2 refuse): the holes are the
  // pattern's holes (pattern/piece_check.h) and the paper between them is wide enough
  // (pattern/feature_check.h). Overlaps are looked for before the union, which would hide them.
  const int check = int(ctx["check"]);
  const std::string units =
      input.scale == 1.0 ? std::string(" (points and lengths in pattern units)")
                         : " (points and lengths in pattern units; placement scale " + formatNumber(input.scale) + ")";
  auto found = [&](const std::string& problem, const std::string& advice) {
    const std::string what = problem + units;
    if (check == 2)
      ctx.fail(what + (advice.empty() ? "; set" : "; " + advice + ", or set") +
               " params.check to 1 to cut anyway with a warning");
    if (input.warnings) input.warnings->push_back("pattern '" + ctx.id + "': " + what);
    else log::warn("pattern '", ctx.id, "': ", what);
  };
  if (check > 0)
    if (const auto overlap = overlappingMotifs(parts)) found(*overlap, e.info.overlapAdvice);
  geom2::PolygonSet set = geom2::unionOfLoops(parts.loops);
  if (set.empty()) ctx.fail("the parameters produce no cut at all");
  if (check > 0)
    if (const auto holes = unitedHolesProblem(parts, set)) found(*holes, e.info.overlapAdvice);
  // Thin features before the outlines' own test: pieces that touch make CGAL return pinched
  // outlines, and "touch" is the better message for them.
  const double threshold = featureThreshold(ctx.minFeature, ctx.tol);
  if (check > 0 && threshold > 0)
    if (const auto thin = findThinFeature(set, threshold))
      found(thin->describe(ctx.minFeature), "lower params.min_width");
  for (const geom2::Polygon& p : set) {
    if (!geom2::isSimple(p.outer)) ctx.fail("the motifs compose into a self-touching outline");
    for (const geom2::Loop& h : p.holes)
      if (!geom2::isSimple(h)) ctx.fail("the motifs compose into a self-touching hole");
  }
  return set;
}

geom2::PolygonSet buildPattern(std::string_view id, const PatternInput& input) {
  if (id == kSvgPatternId) return buildSvgPattern(input);
  return composePattern(id, buildPatternParts(id, input), input);
}

std::string patternsText() {
  std::string out;
  std::vector<PatternInfo> listed = allPatterns();
  listed.push_back(svgPatternInfo());
  for (const PatternInfo& p : listed) {
    out += p.id + " - " + p.title + "\n  " + p.description + "\n";
    if (p.id == kSvgPatternId) out += "  input: an SVG file (\"svg\": \"design.svg\" in the placement)\n";
    if (p.points == PointsUse::Stroke)
      out += "  input: control points of the stroke (pattern units; optional)\n";
    if (p.points == PointsUse::CentralLine)
      out += "  input: points of the central line (pattern units; optional, the x axis without)\n";
    if (p.points == PointsUse::Outline)
      out += "  input: region boundary polygon, the points (pattern units) or a drawn boundary; optional\n";
    for (const ParamSpec& s : p.params) {
      char buf[512];
      std::snprintf(buf, sizeof buf, "  %-10s %-10s [%s, %s] %s  %s\n", s.name.c_str(),
                    formatNumber(s.defaultValue).c_str(), formatNumber(s.minValue).c_str(),
                    formatNumber(s.maxValue).c_str(), s.unit.c_str(), s.meaning.c_str());
      out += buf;
    }
    out += "\n";
  }
  return out;
}

}  // namespace jz::pattern

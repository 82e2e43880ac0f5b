#include "io/pattern_json.h"

#include "pattern/default_ranges.h"
#include "pattern/pattern_registry.h"

namespace jz::io {

namespace {
const char* pointsUseName(pattern::PointsUse u) {
  switch (u) {
    case pattern::PointsUse::Stroke: return "stroke";
    case pattern::PointsUse::CentralLine: return "central-line";
    case pattern::PointsUse::Outline: return "outline";
    case pattern::PointsUse::None: break;
  }
  return "none";
}
}  // namespace

nlohmann::json patternsJson(bool buildableRanges) {
  nlohmann::json all = nlohmann::json::array();
  for (const pattern::PatternInfo& p : pattern::allPatterns()) {
    nlohmann::json params = nlohmann::json::array();
    for (const pattern::ParamSpec& s : p.params)
      params.push_back({{"name", s.name},
                        {"meaning", s.meaning},
                        {"unit", s.unit},
                        {"default", s.defaultValue},
                        {"min", s.minValue},
                        {"max", s.maxValue},
                        {"integer", s.integer}});
    // The rules between parameters, and where the default layout stops building.
    nlohmann::json entry = {{"id", p.id},
                            {"title", p.title},
                            {"description", p.description},
                            {"points", pointsUseName(p.points)},
                            {"needsRegion", p.needsRegion},
                            {"params", params},
                            {"constraints", p.constraints},
                            {"overlap_advice", p.overlapAdvice}};
    if (buildableRanges) {
      nlohmann::json buildable = nlohmann::json::object();
      for (const pattern::BuildableRange& r : pattern::buildableRanges(p))
        buildable[r.name] = {{"min", r.lo}, {"max", r.hi}, {"whole_range", r.whole}};
      entry["buildable_at_defaults"] = buildable;
    }
    all.push_back(std::move(entry));
  }
  return all;
}

}  // namespace jz::io

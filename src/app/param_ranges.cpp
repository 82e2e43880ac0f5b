#include "app/param_ranges.h"

#include "core/error.h"
#include "pattern/pattern_registry.h"
#include "pattern/svg_pattern.h"
#include "scene/place_pattern.h"
#include "scene/validate.h"

namespace jz::app {
namespace {

constexpr std::size_t kKept = 8;

bool sameBuild(const scene::Placement& a, const scene::Placement& b) {
  return a.pattern == b.pattern && a.params == b.params && a.points == b.points && a.scale == b.scale &&
         a.svgDesign == b.svgDesign;
}

}  // namespace

AcceptedRanges acceptedRanges(const scene::Placement& p) {
  AcceptedRanges out;
  if (p.pattern == pattern::kSvgPatternId) return out;
  pattern::PatternInput input;
  try {
    input = scene::patternInputFor(scene::validate(p));
  } catch (const Error& e) {
    if (!e.isUserError()) throw;
    return out;  // given values out of the schema's range: nothing to offer within
  }
  for (const pattern::ParamSpec& spec : pattern::patternInfo(p.pattern).params)
    out[spec.name] = pattern::acceptedValues(p.pattern, input, spec.name);
  return out;
}

const AcceptedRanges& ParamRanges::of(const scene::Placement& p, bool frozen) {
  if (frozen) return *last_;
  for (Entry& e : cache_)
    if (sameBuild(e.key, p)) return *(last_ = &e.ranges);
  if (cache_.size() >= kKept) cache_.erase(cache_.begin());
  cache_.push_back({p, acceptedRanges(p)});
  last_ = &cache_.back().ranges;
  return *last_;
}

}  // namespace jz::app

#include "pattern/param_schema.h"

#include <cmath>
#include <cstdio>

#include "core/closest_name.h"
#include "core/error.h"

namespace jz::pattern {

std::string formatNumber(double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%g", v);
  return buf;
}

const ParamSpec* findParam(const PatternInfo& info, std::string_view name) {
  for (const ParamSpec& p : info.params)
    if (p.name == name) return &p;
  return nullptr;
}

ParamValues defaultParams(const PatternInfo& info) {
  ParamValues v;
  for (const ParamSpec& p : info.params) v[p.name] = p.defaultValue;
  return v;
}

ParamValues resolveParams(const PatternInfo& info, const ParamValues& given) {
  ParamValues v = defaultParams(info);
  for (const auto& [name, value] : given) {
    const ParamSpec* spec = findParam(info, name);
    if (!spec) {
      std::vector<std::string> known;
      for (const ParamSpec& p : info.params) known.push_back(p.name);
      throw Error(ErrorCode::InvalidArgument, "pattern '" + info.id + "': unknown parameter '" + name + "'" +
                                                  didYouMean(name, known) + " (known: " + choiceList(known, "and") + ")");
    }
    if (!std::isfinite(value) || value < spec->minValue || value > spec->maxValue)
      throw Error(ErrorCode::InvalidArgument,
                  "pattern '" + info.id + "': parameter '" + name + "' = " + formatNumber(value) +
                      " is out of range [" + formatNumber(spec->minValue) + ", " +
                      formatNumber(spec->maxValue) + "]");
    v[name] = spec->integer ? std::round(value) : value;
  }
  return v;
}

}  // namespace jz::pattern

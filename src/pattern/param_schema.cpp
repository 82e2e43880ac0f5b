#include "pattern/param_schema.h"

#include <algorithm>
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

double Params::operator[](std::string_view name) const {
  const auto it = values_.find(std::string(name));
  JZ_ASSERT(it != values_.end(), "pattern '" + pattern_ + "' has no parameter '" + std::string(name) + "'");
  return it->second;
}

bool Params::given(std::string_view name) const {
  return std::binary_search(given_.begin(), given_.end(), name);
}

void checkParam(const PatternInfo& info, const std::string& name, double value) {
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
                    " is out of range [" + formatNumber(spec->minValue) + ", " + formatNumber(spec->maxValue) + "]");
}

Params resolveParams(const PatternInfo& info, const ParamValues& given) {
  Params out;
  out.pattern_ = info.id;
  out.values_ = defaultParams(info);
  for (const auto& [name, value] : given) {
    checkParam(info, name, value);
    out.values_[name] = findParam(info, name)->integer ? std::round(value) : value;
    out.given_.push_back(name);  // in order: given is a sorted map
  }
  return out;
}

}  // namespace jz::pattern

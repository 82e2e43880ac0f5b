#include "io/json_reader.h"

#include <cmath>

#include "core/closest_name.h"

namespace jz::io {

std::string joinKey(const std::string& path, const std::string& key) {
  return path.empty() ? key : path + "." + key;
}

void fail(const JsonWhere& w, const std::string& key, const std::string& what) {
  ErrorContext c;
  c.origin = w.origin;
  if (w.placement) c.placement = PlacementRef{*w.placement, false, {}};
  c.key = key;
  throw Error(w.code, what, std::move(c));
}

void rethrow(const JsonWhere& w, Error& e, const std::string& under) {
  e.under(under);
  if (w.placement) e.atPlacement({*w.placement, false, {}});
  e.inFile(w.origin);
  throw;
}

void checkKeys(const nlohmann::json& j, const JsonWhere& w, const std::string& path,
               const std::set<std::string>& allowed) {
  if (!j.is_object()) fail(w, path.empty() ? "(top level)" : path, "must be an object");
  for (const auto& [k, v] : j.items())
    if (!allowed.count(k)) {
      std::string known;
      for (const auto& a : allowed) known += (known.empty() ? "" : ", ") + a;
      fail(w, joinKey(path, k),
           "unknown key" + didYouMean(k, {allowed.begin(), allowed.end()}) + " (expected one of: " + known + ")");
    }
}

const nlohmann::json& required(const nlohmann::json& j, const JsonWhere& w, const std::string& path,
                               const std::string& key) {
  if (!j.contains(key)) fail(w, joinKey(path, key), "is required");
  return j[key];
}

double number(const nlohmann::json& j, const JsonWhere& w, const std::string& key) {
  if (!j.is_number()) fail(w, key, "must be a number");
  const double v = j.get<double>();
  if (!std::isfinite(v)) fail(w, key, "must be finite");
  return v;
}

Vec2 vec2(const nlohmann::json& j, const JsonWhere& w, const std::string& key) {
  if (!j.is_array() || j.size() != 2) fail(w, key, "must be an array of 2 numbers");
  return {number(j[0], w, key + "[0]"), number(j[1], w, key + "[1]")};
}

Vec3 vec3(const nlohmann::json& j, const JsonWhere& w, const std::string& key) {
  if (!j.is_array() || j.size() != 3) fail(w, key, "must be an array of 3 numbers");
  return {number(j[0], w, key + "[0]"), number(j[1], w, key + "[1]"), number(j[2], w, key + "[2]")};
}

}  // namespace jz::io

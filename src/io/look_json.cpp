#include "io/look_json.h"

#include <cmath>

#include "core/closest_name.h"
#include "core/error.h"

namespace jz::io {
namespace {

[[noreturn]] void fail(const std::string& origin, const std::string& key, const std::string& what) {
  throw Error(ErrorCode::InvalidArgument, origin + ": look." + key + ": " + what);
}

double number(const nlohmann::json& j, const std::string& origin, const std::string& key) {
  if (!j.is_number() || !std::isfinite(j.get<double>())) fail(origin, key, "must be a number");
  return j.get<double>();
}

}  // namespace

Look lookFromJson(const nlohmann::json& j, const std::string& origin) {
  if (!j.is_object()) throw Error(ErrorCode::InvalidArgument, origin + ": look: must be an object");
  Look look;
  for (const auto& [key, v] : j.items()) {
    if (key == "style") {
      const auto s = v.is_string() ? lookStyleFromString(v.get<std::string>()) : std::nullopt;
      if (!s)
        fail(origin, key, "must be one of \"paper\", \"flat2d\", \"shaded\", got " + v.dump() +
                              (v.is_string() ? didYouMean(v.get<std::string>(), {"paper", "flat2d", "shaded"}) : ""));
      look.style = *s;
    } else if (key == "background") {
      if (!v.is_string() || v.get<std::string>().empty())
        fail(origin, key, "must be the path of a PNG file (relative to the scene's folder)");
      look.background = v.get<std::string>();
    } else if (key == "outline") {
      if (!v.is_boolean()) fail(origin, key, "must be true or false");
      look.outline = v.get<bool>();
    } else if (key == "silhouette") {
      if (!v.is_boolean()) fail(origin, key, "must be true or false");
      look.silhouette = v.get<bool>();
    } else if (key == "thickness") {
      look.thickness = number(v, origin, key);
      if (look.thickness < 0) fail(origin, key, "must be >= 0 (model units; 0 = no shell)");
    } else if (key == "crease_deg") {
      look.creaseDeg = number(v, origin, key);
      if (!(look.creaseDeg >= 0 && look.creaseDeg <= 180)) fail(origin, key, "must be in [0, 180]");
    } else {
      fail(origin, key,
           "unknown key" + didYouMean(key, {"background", "crease_deg", "outline", "silhouette", "style", "thickness"}) +
               " (expected one of: background, crease_deg, outline, silhouette, style, thickness)");
    }
  }
  return look;
}

nlohmann::json lookToJson(const Look& look) {
  nlohmann::json j;
  j["style"] = std::string(toString(look.style));
  if (!look.background.empty()) j["background"] = look.background.generic_string();
  if (look.outline) j["outline"] = *look.outline;
  if (look.silhouette) j["silhouette"] = *look.silhouette;
  if (look.thickness > 0) j["thickness"] = look.thickness;
  j["crease_deg"] = look.creaseDeg;
  return j;
}

}  // namespace jz::io

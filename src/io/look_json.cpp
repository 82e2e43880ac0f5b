#include "io/look_json.h"

#include "core/closest_name.h"
#include "core/error.h"
#include "io/json_reader.h"

namespace jz::io {
Look lookFromJson(const nlohmann::json& j, const std::string& origin) {
  const JsonWhere w(origin);
  checkKeys(j, w, "look", {"background", "crease_deg", "outline", "silhouette", "style", "thickness"});
  Look look;
  for (const auto& [name, v] : j.items()) {
    const std::string key = "look." + name;
    if (name == "style") {
      const auto s = v.is_string() ? lookStyleFromString(v.get<std::string>()) : std::nullopt;
      if (!s)
        fail(w, key, "must be one of \"paper\", \"flat2d\", \"shaded\", got " + v.dump() +
                         (v.is_string() ? didYouMean(v.get<std::string>(), {"paper", "flat2d", "shaded"}) : ""));
      look.style = *s;
    } else if (name == "background") {
      if (!v.is_string() || v.get<std::string>().empty())
        fail(w, key, "must be the path of a PNG file (relative to the scene's folder)");
      look.background = v.get<std::string>();
    } else if (name == "outline") {
      if (!v.is_boolean()) fail(w, key, "must be true or false");
      look.outline = v.get<bool>();
    } else if (name == "silhouette") {
      if (!v.is_boolean()) fail(w, key, "must be true or false");
      look.silhouette = v.get<bool>();
    } else if (name == "thickness") {
      look.thickness = number(v, w, key);
      if (look.thickness < 0) fail(w, key, "must be >= 0 (model units; 0 = no shell)");
    } else if (name == "crease_deg") {
      look.creaseDeg = number(v, w, key);
      if (!(look.creaseDeg >= 0 && look.creaseDeg <= 180)) fail(w, key, "must be in [0, 180]");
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

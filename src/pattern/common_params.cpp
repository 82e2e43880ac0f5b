#include "pattern/common_params.h"

namespace jz::pattern::common {

ParamSpec crescentWidth(double defaultValue, std::string meaning) {
  return {"l_w", std::move(meaning), "model units", defaultValue, 0.002, 1.0};
}

ParamSpec camber(double defaultValue, std::string meaning) {
  return {"camber", std::move(meaning), "ratio", defaultValue, 0.0, 1.0};
}

ParamSpec gap(double defaultValue, std::string meaning) {
  return {"gap", std::move(meaning), "model units", defaultValue, 0.0, 0.5};
}

ParamSpec crescentLength(double defaultValue, std::string meaning) {
  return {"l_cs", std::move(meaning), "model units", defaultValue, 0.02, 3.0};
}

ParamSpec barSpacing(double defaultValue, std::string meaning) {
  return {"d_s", std::move(meaning), "model units", defaultValue, 0.01, 2.0};
}

ParamSpec direction(double defaultValue, std::string meaning) {
  return {"theta", std::move(meaning), "degrees", defaultValue, -360.0, 360.0};
}

ParamSpec toothWidth(double defaultValue, std::string meaning) {
  return {"w_t", std::move(meaning), "model units", defaultValue, 0.005, 0.5};
}

ParamSpec toothHeight(double defaultValue, std::string meaning) {
  return {"h_t", std::move(meaning), "model units", defaultValue, 0.005, 1.0};
}

ParamSpec check() {
  return {"check", "manufacturability check: 0 = off, 1 = warn, 2 = refuse", "count", 2, 0, 2, true};
}

ParamSpec minWidth() {
  return {"min_width", "narrowest paper bridge and hole allowed (0 = no width check)", "model units",
          0.01, 0.0, 0.2};
}

}  // namespace jz::pattern::common

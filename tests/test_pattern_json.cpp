// `jianzhi patterns` text and JSON come from the same schema.
#include <gtest/gtest.h>

#include "io/pattern_json.h"
#include "pattern/pattern_registry.h"

using namespace jz;

TEST(PatternListing, JsonMirrorsTheSchema) {
  const nlohmann::json j = io::patternsJson();
  const auto& all = pattern::allPatterns();
  ASSERT_TRUE(j.is_array());
  ASSERT_EQ(j.size(), all.size());
  for (std::size_t i = 0; i < all.size(); ++i) {
    EXPECT_EQ(j[i]["id"], all[i].id);
    EXPECT_EQ(j[i]["needsRegion"], all[i].needsRegion);
    EXPECT_EQ(j[i]["points"] == "none", !all[i].takesPoints()) << all[i].id;
    ASSERT_EQ(j[i]["params"].size(), all[i].params.size());
    for (std::size_t k = 0; k < all[i].params.size(); ++k) {
      const auto& p = j[i]["params"][k];
      const auto& s = all[i].params[k];
      EXPECT_EQ(p["name"], s.name);
      EXPECT_EQ(p["unit"], s.unit);
      EXPECT_EQ(p["default"].get<double>(), s.defaultValue);
      EXPECT_EQ(p["min"].get<double>(), s.minValue);
      EXPECT_EQ(p["max"].get<double>(), s.maxValue);
    }
  }
  // Round-trips through text.
  EXPECT_EQ(nlohmann::json::parse(j.dump()), j);
}

TEST(PatternListing, TextNamesEveryPatternAndParameter) {
  const std::string t = pattern::patternsText();
  for (const auto& p : pattern::allPatterns()) {
    EXPECT_NE(t.find(p.id + " - "), std::string::npos) << p.id;
    for (const auto& s : p.params) EXPECT_NE(t.find("  " + s.name + " "), std::string::npos);
  }
}

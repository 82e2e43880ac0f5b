// The "look" key of scene files (io/look_json.h): parsed strictly, errors name the key path,
// the background resolves against the scene's folder, a scene with a look still loads.
#include <gtest/gtest.h>

#include <fstream>

#include "core/error.h"
#include "io/look_json.h"
#include "io/scene_json.h"
#include "test_support.h"

using namespace jz;
using nlohmann::json;

namespace {

std::string errorOf(const json& j) {
  try {
    (void)io::lookFromJson(j, "s.json");
  } catch (const Error& e) {
    EXPECT_EQ(e.code(), ErrorCode::InvalidArgument);
    return e.what();
  }
  return "";
}

TEST(LookJson, ParsesEveryKeyAndRoundTrips) {
  const Look l = io::lookFromJson(
      json{{"style", "flat2d"}, {"background", "bg.png"}, {"outline", true}, {"thickness", 0.01},
           {"crease_deg", 30}},
      "s.json");
  EXPECT_EQ(l.style, LookStyle::Flat2d);
  EXPECT_EQ(l.background, "bg.png");
  EXPECT_EQ(l.outline, std::optional<bool>(true));
  EXPECT_DOUBLE_EQ(l.thickness, 0.01);
  EXPECT_DOUBLE_EQ(l.creaseDeg, 30);
  const Look back = io::lookFromJson(io::lookToJson(l), "s.json");
  EXPECT_EQ(back.style, l.style);
  EXPECT_EQ(back.background, l.background);
  EXPECT_EQ(back.outline, l.outline);
  EXPECT_DOUBLE_EQ(back.thickness, l.thickness);
  EXPECT_EQ(io::lookFromJson(json::object(), "s.json").style, LookStyle::Shaded);
}

TEST(LookJson, ErrorsNameTheKey) {
  EXPECT_NE(errorOf({{"style", "watercolour"}}).find("s.json: look.style"), std::string::npos);
  EXPECT_NE(errorOf({{"colour", "red"}}).find("look.colour: unknown key"), std::string::npos);
  EXPECT_NE(errorOf({{"outline", 1}}).find("look.outline"), std::string::npos);
  EXPECT_NE(errorOf({{"thickness", -0.1}}).find("look.thickness"), std::string::npos);
  EXPECT_NE(errorOf({{"crease_deg", 200}}).find("look.crease_deg"), std::string::npos);
  EXPECT_NE(errorOf({{"background", ""}}).find("look.background"), std::string::npos);
  EXPECT_NE(errorOf(json::array()).find("look"), std::string::npos);
}

TEST(LookJson, SceneWithALookLoadsAndResolvesTheBackground) {
  const auto dir = test::freshTempDir("look-json");
  json scene = {{"mesh", "m.obj"},
                {"camera", {{"eye", {0, 0, 3}}, {"target", {0, 0, 0}}, {"width", 64}, {"height", 48}}},
                {"look", {{"style", "paper"}, {"background", "bg/paper.png"}}}};
  std::ofstream(dir / "s.json") << scene.dump();
  EXPECT_NO_THROW(io::readScene(dir / "s.json"));
  const auto look = io::readSceneLook(dir / "s.json");
  ASSERT_TRUE(look.has_value());
  EXPECT_EQ(look->style, LookStyle::Paper);
  EXPECT_EQ(look->background, dir / "bg/paper.png");
  // A bad look fails the scene load itself, naming the key.
  scene["look"]["style"] = 3;
  std::ofstream(dir / "bad.json") << scene.dump();
  try {
    io::readScene(dir / "bad.json");
    ADD_FAILURE() << "no error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("look.style"), std::string::npos) << e.what();
  }
  scene.erase("look");
  std::ofstream(dir / "none.json") << scene.dump();
  EXPECT_FALSE(io::readSceneLook(dir / "none.json").has_value());
}

}  // namespace

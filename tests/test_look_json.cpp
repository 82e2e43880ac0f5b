// The "look" key of scene files (io/look_json.h): parsed strictly, errors name the key path;
// it is part of the document (scene::Scene::look), so writing a scene read from a file keeps
// it, and its background resolves against the scene's folder (io::resolveLook).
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
      json{{"style", "flat2d"}, {"background", "bg.png"}, {"outline", true}, {"silhouette", false},
           {"thickness", 0.01}, {"crease_deg", 30}},
      "s.json");
  EXPECT_EQ(l.style, LookStyle::Flat2d);
  EXPECT_EQ(l.background, "bg.png");
  EXPECT_EQ(l.outline, std::optional<bool>(true));
  EXPECT_EQ(l.silhouette, std::optional<bool>(false));
  EXPECT_DOUBLE_EQ(l.thickness, 0.01);
  EXPECT_DOUBLE_EQ(l.creaseDeg, 30);
  EXPECT_TRUE(io::lookFromJson(io::lookToJson(l), "s.json") == l);
  EXPECT_EQ(io::lookFromJson(json::object(), "s.json").style, LookStyle::Shaded);
}

TEST(LookJson, ErrorsNameTheKey) {
  EXPECT_NE(errorOf({{"style", "watercolour"}}).find("s.json: look.style"), std::string::npos);
  EXPECT_NE(errorOf({{"colour", "red"}}).find("look.colour: unknown key"), std::string::npos);
  EXPECT_NE(errorOf({{"outline", 1}}).find("look.outline"), std::string::npos);
  EXPECT_NE(errorOf({{"silhouette", "yes"}}).find("look.silhouette"), std::string::npos);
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
  const scene::Scene s = io::readScene(dir / "s.json");
  EXPECT_EQ(s.look.style, LookStyle::Paper);
  EXPECT_EQ(s.look.background, "bg/paper.png");  // as written, like the mesh path
  EXPECT_EQ(io::resolveLook(dir / "s.json", s).background, dir / "bg/paper.png");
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
  EXPECT_TRUE(io::readScene(dir / "none.json").look == Look{});
}

TEST(LookJson, WritingASceneKeepsItsLook) {
  const auto dir = test::freshTempDir("look-roundtrip");
  const json scene = {
      {"mesh", "m.obj"},
      {"camera", {{"eye", {0, 0, 3}}, {"target", {0, 0, 0}}, {"width", 64}, {"height", 48}}},
      {"look",
       {{"style", "flat2d"}, {"background", "bg.png"}, {"outline", true}, {"silhouette", false},
        {"thickness", 0.02}, {"crease_deg", 25}}}};
  std::ofstream(dir / "s.json") << scene.dump();
  const scene::Scene s = io::readScene(dir / "s.json");
  io::writeScene(dir / "saved.json", s);
  const scene::Scene back = io::readScene(dir / "saved.json");
  EXPECT_TRUE(back.look == s.look);
  EXPECT_EQ(back.look.style, LookStyle::Flat2d);
  EXPECT_EQ(back.look.silhouette, std::optional<bool>(false));
  EXPECT_DOUBLE_EQ(back.look.thickness, 0.02);
  // Each field on its own survives the trip (a writer that drops one fails here).
  Look l;
  for (int field = 0; field < 6; ++field) {
    scene::Scene t = s;
    t.look = Look{};
    switch (field) {
      case 0: t.look.style = LookStyle::Paper; break;
      case 1: t.look.background = "sub/p.png"; break;
      case 2: t.look.outline = false; break;
      case 3: t.look.silhouette = true; break;
      case 4: t.look.thickness = 0.5; break;
      case 5: t.look.creaseDeg = 90; break;
    }
    EXPECT_FALSE(t.look == l) << field;
    io::writeScene(dir / "one.json", t);
    EXPECT_TRUE(io::readScene(dir / "one.json").look == t.look) << "field " << field;
  }
  // A scene without a look writes none (and reads back as the default).
  scene::Scene plain = s;
  plain.look = Look{};
  EXPECT_FALSE(io::sceneToJson(plain).contains("look"));
}

}  // namespace

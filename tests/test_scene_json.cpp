// Scene files: round trip, and strict validation whose errors name the key.
#include <gtest/gtest.h>

#include <fstream>

#include "core/error.h"
#include "io/scene_json.h"
#include "scene_documents.h"
#include "test_support.h"

using namespace jz;
using nlohmann::json;

namespace {

json validScene() {
  json j = test::sceneSkeleton("bull.obj");
  j["placements"] = json::parse(R"([
      {"pattern": "eye1", "params": {"l_e": 1.0}, "anchor": {"pixel": [320, 200]},
       "scale": 0.1, "rotation_deg": 15, "region": {"mode": "circle", "k": 1.5}},
      {"pattern": "eye1", "anchor": {"face": 12, "barycentric": [0.2, 0.3, 0.5]}}
    ])");
  return j;
}

std::string errorOf(const json& j) {
  const auto e = test::sceneError(j, "s.json");
  return e ? e->what() : "";
}

}  // namespace

TEST(SceneJson, RoundTrip) {
  const scene::Scene s = io::sceneFromJson(validScene(), "s.json");
  ASSERT_EQ(s.placements.size(), 2u);
  EXPECT_EQ(s.camera.width, 640);
  EXPECT_DOUBLE_EQ(s.placements[0].params.at("l_e"), 1.0);
  EXPECT_TRUE(s.placements[0].anchor.pixel.has_value());
  EXPECT_EQ(s.placements[1].anchor.surface->face, 12);
  const scene::Scene back = io::sceneFromJson(io::sceneToJson(s), "again");
  EXPECT_EQ(io::sceneToJson(back), io::sceneToJson(s));
}

TEST(SceneJson, ErrorsNameTheKey) {
  json j = validScene();
  j["placements"][0]["anchr"] = 1;
  EXPECT_NE(errorOf(j).find("placements[0].anchr: unknown key"), std::string::npos) << errorOf(j);

  j = validScene();
  j["placements"][1]["scale"] = -2;
  EXPECT_NE(errorOf(j).find("placements[1].scale"), std::string::npos) << errorOf(j);

  j = validScene();
  j["placements"][0]["params"]["l_e"] = 1000;
  const std::string range = errorOf(j);
  EXPECT_NE(range.find("placements[0].params"), std::string::npos) << range;
  EXPECT_NE(range.find("l_e"), std::string::npos) << range;
  EXPECT_NE(range.find("eye1"), std::string::npos) << range;

  j = validScene();
  j["placements"][0]["pattern"] = "dragon";
  EXPECT_NE(errorOf(j).find("placements[0].pattern"), std::string::npos) << errorOf(j);

  j = validScene();
  j["camera"]["width"] = 10.5;
  EXPECT_NE(errorOf(j).find("camera.width"), std::string::npos);

  j = validScene();
  j["placements"][0]["anchor"]["pixel"] = {5000, 10};
  EXPECT_NE(errorOf(j).find("outside the camera"), std::string::npos) << errorOf(j);

  j = validScene();
  j["placements"][1]["anchor"]["barycentric"] = {0.5, 0.5, 0.5};
  EXPECT_NE(errorOf(j).find("barycentric"), std::string::npos);

  j = validScene();
  j.erase("mesh");
  EXPECT_NE(errorOf(j).find("mesh: is required"), std::string::npos);
}

TEST(SceneJson, BadJsonNamesTheLine) {
  const auto dir = test::freshTempDir("scenejson");
  {
    std::ofstream f(dir / "bad.json");
    f << "{\n  \"mesh\": \"a.obj\",\n  \"camera\": {,\n}\n";
  }
  try {
    io::readScene(dir / "bad.json");
    FAIL();
  } catch (const Error& e) {
    EXPECT_EQ(e.code(), ErrorCode::ParseError);
    EXPECT_NE(std::string(e.what()).find("bad.json:3"), std::string::npos) << e.what();
  }
}

TEST(SceneJson, SaveIsAtomicAndReadable) {
  const auto dir = test::freshTempDir("scenesave");
  const scene::Scene s = io::sceneFromJson(validScene(), "s.json");
  io::writeScene(dir / "out.scene.json", s);
  const scene::Scene back = io::readScene(dir / "out.scene.json");
  EXPECT_EQ(io::sceneToJson(back), io::sceneToJson(s));
  EXPECT_EQ(io::resolveMeshPath(dir / "out.scene.json", back), dir / "bull.obj");
}

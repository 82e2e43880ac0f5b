// The "animation" block of scene files: round trip, and errors that name the key path.
#include <gtest/gtest.h>

#include "core/error.h"
#include "io/scene_json.h"

using namespace jz;
using nlohmann::json;

namespace {

json animatedScene() {
  return json::parse(R"({
    "version": 1, "mesh": "head.obj",
    "camera": {"eye": [0, 0, 3], "target": [0, 0, 0], "width": 640, "height": 480},
    "placements": [
      {"pattern": "flower", "params": {"l_p": 0.1}, "anchor": {"face": 12}},
      {"pattern": "eye1", "anchor": {"face": 40}}
    ],
    "animation": {
      "duration": 4,
      "tracks": [
        {"target": "placements[0].params.l_p", "interpolation": "smooth",
         "keys": [{"t": 0, "value": 0.1}, {"t": 2, "value": 0.3}, {"t": 4, "value": 0.4}]},
        {"target": "placements[0].params.w_p", "keys": [{"t": 0, "value": 0.05}, {"t": 4, "value": 0.15}]},
        {"target": "placements[0].scale", "interpolation": "step", "keys": [{"t": 0, "value": 0.5}]},
        {"target": "placements[0].rotation_deg", "keys": [{"t": 0, "value": 0}, {"t": 4, "value": 90}]},
        {"target": "placements[0].anchor",
         "keys": [{"t": 0, "face": 12, "barycentric": [0.2, 0.3, 0.5]}, {"t": 1, "face": 13}]},
        {"target": "placements[1].visible", "keys": [{"t": 0, "value": false}, {"t": 1.5, "value": true}]},
        {"target": "camera.eye", "interpolation": "smooth",
         "keys": [{"t": 0, "value": [0, 0, 3]}, {"t": 4, "value": [3, 0, 0]}]},
        {"target": "camera.target", "keys": [{"t": 0, "value": [0, 0, 0]}]},
        {"target": "camera.up", "keys": [{"t": 0, "value": [0, 1, 0]}]},
        {"target": "camera.fov_deg", "keys": [{"t": 0, "value": 30}, {"t": 4, "value": 40}]}
      ]
    }})");
}

std::string errorOf(const json& j) {
  try {
    io::sceneFromJson(j, "scene.json");
  } catch (const Error& e) {
    EXPECT_EQ(e.code(), ErrorCode::InvalidArgument);
    return e.what();
  }
  return "(no error)";
}

json& track(json& j, int i) { return j["animation"]["tracks"][i]; }

}  // namespace

TEST(AnimJson, RoundTrip) {
  const scene::Scene s = io::sceneFromJson(animatedScene(), "scene.json");
  const auto& a = s.animation;
  ASSERT_EQ(a.tracks.size(), 10u);
  EXPECT_EQ(a.duration, 4);
  EXPECT_EQ(a.tracks[0].kind, scene::TrackKind::Param);
  EXPECT_EQ(a.tracks[0].param, "l_p");
  EXPECT_EQ(a.tracks[0].interpolation, scene::Interpolation::Smooth);
  EXPECT_EQ(a.tracks[1].interpolation, scene::Interpolation::Linear);  // the default
  EXPECT_EQ(a.tracks[4].kind, scene::TrackKind::Anchor);
  EXPECT_EQ(a.tracks[4].keys[1].anchor.face, 13);
  EXPECT_EQ(a.tracks[4].keys[0].anchor.bary, Vec3(0.2, 0.3, 0.5));
  EXPECT_EQ(a.tracks[5].kind, scene::TrackKind::Visible);
  EXPECT_EQ(a.tracks[5].interpolation, scene::Interpolation::Step);
  EXPECT_EQ(a.tracks[5].keys[0].value.x, 0);
  EXPECT_EQ(a.tracks[6].keys[1].value, Vec3(3, 0, 0));
  EXPECT_EQ(a.tracks[9].placement, -1);
  const json back = io::sceneToJson(s);
  EXPECT_EQ(io::sceneToJson(io::sceneFromJson(back, "again")), back);
  EXPECT_EQ(back["animation"]["tracks"][5]["keys"][1]["value"], true);
  // A still scene writes no animation block.
  json still = animatedScene();
  still.erase("animation");
  EXPECT_FALSE(io::sceneToJson(io::sceneFromJson(still, "still")).contains("animation"));
}

TEST(AnimJson, ErrorsNameTheKeyPath) {
  struct Case {
    std::function<void(json&)> edit;
    std::string expected;
  };
  const std::vector<Case> cases = {
      {[](json& j) { j["animation"]["speed"] = 2; }, "scene.json: animation.speed: unknown key"},
      {[](json& j) { track(j, 2)["ease"] = 1; }, "scene.json: animation.tracks[2].ease: unknown key"},
      {[](json& j) { track(j, 2)["keys"][0]["v"] = 1; }, "scene.json: animation.tracks[2].keys[0].v: unknown key"},
      {[](json& j) { track(j, 0)["keys"][2]["t"] = 1.5; }, "scene.json: animation.tracks[0].keys[2].t: key times must increase"},
      {[](json& j) { track(j, 0)["keys"][1]["t"] = 0; }, "scene.json: animation.tracks[0].keys[1].t: key times must increase"},
      {[](json& j) { track(j, 0)["keys"][2]["value"] = 5; },
       "scene.json: animation.tracks[0].keys[2].value: pattern 'flower': parameter 'l_p' = 5 is out of range"},
      {[](json& j) { track(j, 1)["keys"][0]["value"] = "wide"; }, "scene.json: animation.tracks[1].keys[0].value: must be a number"},
      // A count's key is a whole number (between keys it is rounded: animate/evaluate.cpp).
      {[](json& j) {
         j["animation"]["tracks"].push_back({{"target", "placements[0].params.n"},
                                             {"keys", {{{"t", 0}, {"value", 5}}, {{"t", 1}, {"value", 6.5}}}}});
       },
       "scene.json: animation.tracks[10].keys[1].value: must be a whole number (parameter 'n' is a count), got 6.5"},
      {[](json& j) { track(j, 2)["keys"][0]["value"] = 0; }, "scene.json: animation.tracks[2].keys[0].value: must be > 0"},
      {[](json& j) { track(j, 9)["keys"][1]["value"] = 200; }, "scene.json: animation.tracks[9].keys[1].value: must be in (1, 170)"},
      {[](json& j) { track(j, 0)["target"] = "placements[0].params.petals"; },
       "scene.json: animation.tracks[0].target: pattern 'flower' has no parameter 'petals'"},
      {[](json& j) { track(j, 0)["target"] = "placements[7].scale"; },
       "scene.json: animation.tracks[0].target: placement 7 does not exist"},
      {[](json& j) { track(j, 0)["target"] = "camera.zoom"; }, "scene.json: animation.tracks[0].target: unknown target 'camera.zoom'"},
      {[](json& j) { track(j, 1)["target"] = "placements[0].params.l_p"; },
       "scene.json: animation.tracks[1].target: 'placements[0].params.l_p' already has a track"},
      {[](json& j) { track(j, 0)["interpolation"] = "cubic"; }, "scene.json: animation.tracks[0].interpolation: must be"},
      {[](json& j) { track(j, 5)["interpolation"] = "linear"; }, "scene.json: animation.tracks[5].interpolation: visibility is always"},
      {[](json& j) { track(j, 5)["keys"][0]["value"] = 1; }, "scene.json: animation.tracks[5].keys[0].value: must be true or false"},
      {[](json& j) { track(j, 4)["keys"][1]["barycentric"] = {0.5, 0.6, 0.1}; },
       "scene.json: animation.tracks[4].keys[1].barycentric: must be three weights"},
      {[](json& j) { track(j, 4)["keys"][0].erase("face"); }, "scene.json: animation.tracks[4].keys[0].face: is required"},
      {[](json& j) { track(j, 6)["keys"][0]["value"] = {1, 2}; }, "scene.json: animation.tracks[6].keys[0].value: must be an array of 3"},
      {[](json& j) { track(j, 8)["keys"][0]["value"] = {0, 0, 0}; }, "scene.json: animation.tracks[8].keys[0].value: must not be zero"},
      {[](json& j) { track(j, 3)["keys"] = json::array(); }, "scene.json: animation.tracks[3].keys: is required"},
      {[](json& j) { track(j, 3)["keys"][0]["t"] = -1; }, "scene.json: animation.tracks[3].keys[0].t: must be >= 0"},
      {[](json& j) { j["animation"]["duration"] = 0; }, "scene.json: animation.duration: must be > 0"},
  };
  for (const auto& c : cases) {
    json j = animatedScene();
    c.edit(j);
    const std::string e = errorOf(j);
    EXPECT_NE(e.find(c.expected), std::string::npos) << "expected: " << c.expected << "\n got: " << e;
  }
  EXPECT_EQ(errorOf(animatedScene()), "(no error)");
}

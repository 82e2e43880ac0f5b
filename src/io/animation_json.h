#pragma once
// The "animation" block of a scene file (paper §6): keyframed tracks on placements and the
// camera. Strict like the rest of the scene file; every error names the key path, e.g.
// "walk.scene.json: animation.tracks[2].keys[3].value: parameter 'l_p' = 5 is out of range
// [0.02, 2]".
//
//   "animation": {
//     "duration": 5,                       // optional, seconds (default: the last key time)
//     "tracks": [
//       {"target": "placements[0].params.l_p", "interpolation": "smooth",
//        "keys": [{"t": 0, "value": 0.1}, {"t": 5, "value": 0.4}]},
//       {"target": "placements[1].visible", "keys": [{"t": 0, "value": false}, {"t": 1, "value": true}]},
//       {"target": "placements[0].anchor", "keys": [{"t": 0, "face": 12, "barycentric": [0.2, 0.3, 0.5]}]},
//       {"target": "camera.eye", "keys": [{"t": 0, "value": [0, 0, 3]}]}
//     ]
//   }
//
// Targets: placements[i].params.NAME (a parameter of that placement's pattern),
// placements[i].scale, placements[i].rotation_deg, placements[i].anchor, placements[i].visible,
// camera.eye, camera.target, camera.up, camera.fov_deg. Interpolation: "step", "linear"
// (default) or "smooth" (scene.h); visibility is always step.
#include <string>

#include <nlohmann/json.hpp>

#include "scene/scene.h"

namespace jz::io {

/// Parses j (the value of "animation") against the already parsed placements of s.
scene::Animation animationFromJson(const nlohmann::json& j, const std::string& origin,
                                   const scene::Scene& s);
nlohmann::json animationToJson(const scene::Animation& a);

/// The target string of a track, as written in scene files ("placements[0].params.l_p").
std::string trackTarget(const scene::Track& t);

}  // namespace jz::io

#pragma once
// The "look" key of a scene file (view/look.h):
//   "look": {"style": "paper" | "flat2d" | "shaded", "background": "bg.png",
//            "outline": true, "silhouette": true, "thickness": 0.01, "crease_deg": 40}
// scene::Scene::look holds it (the scene reader and writer call these); io::resolveLook
// (io/scene_json.h) gives it with the background found against the scene's folder.
// Strict like the rest of the scene: unknown keys and bad values are errors naming the key
// path ("scene.json: look.style: must be one of paper, flat2d, shaded").
#include <string>

#include <nlohmann/json.hpp>

#include "view/look.h"

namespace jz::io {

/// Parses j (the value of "look"); origin names the file in errors. background stays as
/// written (relative to the scene's folder).
Look lookFromJson(const nlohmann::json& j, const std::string& origin);
nlohmann::json lookToJson(const Look& look);

}  // namespace jz::io

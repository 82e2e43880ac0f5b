// Scene JSON from arbitrary bytes (io::parseScene): a scene or a user-class jz::Error, never
// another exception (nlohmann's would escape as an "internal error").
#include <cstdint>
#include <cstdlib>
#include <string>

#include "core/error.h"
#include "io/scene_json.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    const jz::scene::Scene s = jz::io::parseScene(text, "fuzz.json");
    // What was read writes back and reads again as the same number of placements.
    const jz::scene::Scene again = jz::io::sceneFromJson(jz::io::sceneToJson(s), "again.json");
    if (again.placements.size() != s.placements.size()) std::abort();
  } catch (const jz::Error& e) {
    if (!e.isUserError()) std::abort();
  }
  return 0;
}

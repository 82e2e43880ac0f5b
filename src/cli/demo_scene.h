#pragma once
// The demo's embedded scene: the CC0 bull of Debian's libcgal-demo (examples/cgal_bull.obj)
// with both eyes placed by pixel, as an artist would click them in the viewer.
#include <filesystem>

#include "scene/scene.h"

namespace jz::cli {

/// The demo scene; meshPath is absolute (the mesh committed under examples/).
scene::Scene demoScene(const std::filesystem::path& examplesDir);

}  // namespace jz::cli

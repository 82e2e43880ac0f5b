// jianzhi view [SCENE.json | MESH]: the interactive viewer (src/app). With --replay it runs a
// scripted input file and can write a screenshot and the edited scene, for tests and demos.
#include <cstdlib>
#include <iostream>

#include "app/viewer.h"
#include "core/error.h"
#include "main/command_table.h"

namespace jz::bin {

void addViewCommand(CLI::App& app) {
  struct Opts {
    std::string input = std::string(JZ_SOURCE_DIR) + "/examples/bull.scene.json";
    std::string replay, screenshot, save, exportMesh, frameTimes, size;
    bool exit = false, fullRedraw = false, repair = false;
    double movingScale = 0.5;
  };
  auto o = std::make_shared<Opts>();
  CLI::App* cmd = app.add_subcommand("view", "Open the interactive viewer: place, drag, scale and edit patterns with the mouse");
  cmd->add_option("input", o->input, "Scene file (.json) or mesh file")->capture_default_str();
  cmd->add_option("--replay", o->replay, "Play scripted input events from this JSON file");
  cmd->add_option("--screenshot", o->screenshot, "After the replay, write the window to this PNG");
  cmd->add_option("--save", o->save, "After the replay, save the scene to this file");
  cmd->add_option("--export", o->exportMesh, "After the replay, write the cut mesh (.obj, .ply, .gltf or .glb) here, as `jianzhi apply -o` writes it");
  cmd->add_option("--frame-times", o->frameTimes, "Write per-frame times (JSON) here at exit");
  cmd->add_option("--size", o->size, "Window size WxH in pixels (default: the scene camera's)");
  cmd->add_flag("--exit", o->exit, "Quit when the replay is done");
  cmd->add_flag("--repair", o->repair, "Repair the mesh first (duplicate and zero-area faces, non-manifold edges and vertices, orientation, open seams; docs/repair.md): cuts are then not refused for those defects");
  cmd->add_flag("--full-redraw", o->fullRedraw,
                "While a preview moves, draw the whole frame over the cached model, not only the preview's rectangle (slower; for comparisons)");
  cmd->add_option("--moving-scale", o->movingScale,
                  "Resolution of the 3D view while something moves, as a share of the window (1 = full)")
      ->capture_default_str();
  cmd->callback([o] {
    app::ViewerOptions v;
    v.input = o->input;
    v.replay = o->replay;
    v.screenshot = o->screenshot;
    v.save = o->save;
    v.exportMesh = o->exportMesh;
    v.frameTimes = o->frameTimes;
    v.exitAfterReplay = o->exit;
    v.partialRedraw = !o->fullRedraw;
    v.repair = o->repair;
    if (!(o->movingScale >= 0.1 && o->movingScale <= 1))
      throw Error(ErrorCode::InvalidArgument, "--moving-scale: must be in [0.1, 1], got " + std::to_string(o->movingScale));
    v.movingScale = o->movingScale;
    if (v.exitAfterReplay && v.replay.empty())
      throw Error(ErrorCode::InvalidArgument, "--exit needs --replay");
    if (!o->size.empty()) {
      const auto x = o->size.find('x');
      try {
        if (x == std::string::npos) throw std::invalid_argument("no x");
        v.width = std::stoi(o->size.substr(0, x));
        v.height = std::stoi(o->size.substr(x + 1));
      } catch (const std::exception&) {
        throw Error(ErrorCode::InvalidArgument, "--size: expected WxH such as 1280x720, got '" + o->size + "'");
      }
      if (v.width < 64 || v.height < 64 || v.width > 8192 || v.height > 8192)
        throw Error(ErrorCode::InvalidArgument, "--size: each side must be in [64, 8192]");
    }
    // Same switch as the other commands: the validation layer on, any message fails the run.
    const char* val = std::getenv("JZ_VULKAN_VALIDATION");
    v.validation = val && std::string(val) == "1";
    app::runViewer(v);
  });
}

}  // namespace jz::bin

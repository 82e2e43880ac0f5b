#pragma once
// The interactive viewer (`jianzhi view`, paper §6 and Fig. 9): the model in a GLFW window
// drawn by the mesh pass of the offscreen renderer, a pattern menu and an editor made from
// the parameter schema, placement by mouse through the depth buffer, a preview before
// trimming, undo/redo, open/save/export. Input can be replayed from a file (app/replay.h).
#include <filesystem>
#include <optional>
#include <string>

namespace jz::app {

struct ViewerOptions {
  std::filesystem::path input;       // scene (.json) or mesh file
  std::filesystem::path replay;      // optional: scripted input
  std::filesystem::path screenshot;  // optional: PNG of the window after the replay
  std::filesystem::path save;        // optional: scene saved after the replay
  std::filesystem::path exportMesh;  // optional: cut mesh (.obj/.ply) written after the replay
  std::filesystem::path frameTimes;  // optional: per-frame times (JSON) for benchmarks
  bool exitAfterReplay = false;      // quit when the replay is done (no unsaved prompt)
  bool validation = false;           // Vulkan validation layer; any message fails the run
  int width = 0, height = 0;         // window size in pixels; 0 = the scene camera's
  /// Adaptive resolution: while a pattern is dragged or the camera orbits, the 3D view is
  /// drawn at this share of the window's size and scaled up (1 = always full resolution).
  double movingScale = 0.5;
  /// While only a preview moves, redraw only its rectangle over a composite of model and UI
  /// (false: the cached model, the preview and the UI drawn whole each frame, as before: the
  /// baseline bench_viewer compares with).
  bool partialRedraw = true;
  /// Repair the mesh as it is read (io::MeshReadOptions::repair; docs/repair.md).
  bool repair = false;
};

/// Runs the viewer until the window closes (or the replay ends with exitAfterReplay).
/// Throws jz::Error: GpuError when there is no display or no Vulkan device, IoError /
/// ParseError for the input files, Internal when validation reported messages.
void runViewer(const ViewerOptions& options);

}  // namespace jz::app

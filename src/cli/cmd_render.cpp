// jianzhi render MESH_OR_SCENE -o OUT.png [--look paper|flat2d|shaded]: a mesh file as it
// is, or a scene file's cut mesh, in the scene's look unless the options say otherwise.
#include <iostream>

#include "cli/camera_options.h"
#include "cli/clip_check.h"
#include "cli/choice_option.h"
#include "cli/commands.h"
#include "cli/stroke_overlay.h"
#include "core/error.h"
#include "cli/look_options.h"
#include "cli/pipeline.h"
#include "io/mesh_io.h"
#include "io/output_set.h"
#include "io/repaired_anchors.h"
#include "io/scene_json.h"

namespace jz::cli {

void addRenderCommand(CLI::App& app) {
  struct Opts {
    std::string input, out;
    std::string compute = "auto";
    CameraOptions camera;
    LookOptions look;
    bool repair = false;
    bool showStrokes = false;
  };
  auto o = std::make_shared<Opts>();
  CLI::App* cmd = app.add_subcommand("render", "Render a mesh (or a scene's cut mesh) to a PNG");
  cmd->add_option("input", o->input, "Mesh file (.obj .ply .off .stl) or scene file (.json)")->required();
  cmd->add_option("-o,--out", o->out, "Output PNG")->required();
  cmd->add_option("--compute", o->compute, "Which twin runs the compute kernels (region growth distances): cpu, gpu, or auto = the per-device policy (CPU twin on a CPU device such as lavapipe)")
      ->check(oneOf({"cpu", "gpu", "auto"}))
      ->capture_default_str();
  cmd->add_flag("--repair", o->repair, "Repair the mesh first (duplicate and zero-area faces, non-manifold edges and vertices, orientation, open seams; docs/repair.md): cuts are then not refused for those defects");
  cmd->add_flag("--show-strokes", o->showStrokes,
                "Draw the scene's strip curves and drawn boundaries (magenta) and anchors (cyan rings) over the image");
  o->camera.add(*cmd);
  o->look.add(*cmd);
  cmd->callback([o, cmd] {
    render::LazyGpu gpu;
    Camera used;
    const std::filesystem::path in = o->input;
    if (io::lowerExtension(in) == ".json") {
      scene::Scene s = io::readScene(in);
      const Look look = o->look.resolve(io::resolveLook(in, s));
      const std::filesystem::path meshPath = io::existingMeshPath(in, s);
      std::vector<std::filesystem::path> inputs{in, meshPath};
      if (!look.background.empty()) inputs.push_back(look.background);
      io::OutputSet outs(inputs);
      const std::size_t png = outs.add(o->out, {".png"}, "-o");
      const auto background = loadBackground(look, o->look.backgroundOrigin());
      const surface::Mesh base = io::readSceneMesh(meshPath, s, o->repair);
      const scene::AppliedScene a = apply::applyNamingScene(gpu, base, s, in, parseComputeChoice(o->compute));
      // Camera options given on the command line replace the scene's camera.
      Camera cam = s.camera;
      if (CameraOptions::given(*cmd)) cam = o->camera.resolve(base);
      const StrokeMarks marks = strokeMarks(a.expanded, base);
      renderLookToPng(gpu, a.result.mesh, viewOf(a.result.mesh, cam, ""), look, background, outs.temporary(png),
                      o->showStrokes ? &marks : nullptr);
      outs.commit();
      used = cam;
    } else {
      const Look look = o->look.resolve(Look{});
      std::vector<std::filesystem::path> inputs{in};
      if (!look.background.empty()) inputs.push_back(look.background);
      io::OutputSet outs(inputs);
      const std::size_t png = outs.add(o->out, {".png"}, "-o");
      const auto background = loadBackground(look, o->look.backgroundOrigin());
      if (o->showStrokes) throw Error(ErrorCode::InvalidArgument, "--show-strokes: needs a scene file (a mesh has no strokes)");
      const surface::Mesh mesh = io::readMesh(in, nullptr, {.repair = o->repair});
      used = o->camera.resolve(mesh);
      renderLookToPng(gpu, mesh, viewOf(mesh, used, ""), look, background, outs.temporary(png));
      outs.commit();
    }
    std::cout << "wrote " << o->out << "\n";
    // Paste-ready for a scene file: strokes given as pixels refer to this camera.
    std::cout << "camera " << io::cameraToJson(used).dump() << "\n";
  });
}

}  // namespace jz::cli

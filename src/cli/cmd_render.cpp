// jianzhi render MESH_OR_SCENE -o OUT.png [--look paper|flat2d|shaded]: a mesh file as it
// is, or a scene file's cut mesh, in the scene's look unless the options say otherwise.
#include <iostream>

#include "cli/camera_options.h"
#include "cli/commands.h"
#include "cli/look_options.h"
#include "cli/pipeline.h"
#include "io/look_json.h"
#include "io/mesh_io.h"
#include "io/scene_json.h"

namespace jz::cli {

void addRenderCommand(CLI::App& app) {
  struct Opts {
    std::string input, out;
    CameraOptions camera;
    LookOptions look;
  };
  auto o = std::make_shared<Opts>();
  CLI::App* cmd = app.add_subcommand("render", "Render a mesh (or a scene's cut mesh) to a PNG");
  cmd->add_option("input", o->input, "Mesh file (.obj .ply .off .stl) or scene file (.json)")->required();
  cmd->add_option("-o,--out", o->out, "Output PNG")->required();
  o->camera.add(*cmd);
  o->look.add(*cmd);
  cmd->callback([o] {
    Gpu gpu;
    Camera used;
    const std::filesystem::path in = o->input;
    checkNotInput(o->out, {in});
    if (in.extension() == ".json") {
      const scene::Scene s = io::readScene(in);
      const Look look = o->look.resolve(io::readSceneLook(in));
      if (!look.background.empty()) checkNotInput(o->out, {look.background});
      const surface::Mesh base = io::readMesh(io::resolveMeshPath(in, s));
      const Applied a = applyScene(gpu, base, s);
      Camera cam = s.camera;
      if (!o->camera.camera.empty() || !o->camera.eye.empty()) cam = o->camera.resolve(base);
      renderLookToPng(gpu, a.result.mesh, cam, look, o->out);
      used = cam;
    } else {
      const Look look = o->look.resolve(std::nullopt);
      if (!look.background.empty()) checkNotInput(o->out, {look.background});
      const surface::Mesh mesh = io::readMesh(in);
      used = o->camera.resolve(mesh);
      renderLookToPng(gpu, mesh, used, look, o->out);
    }
    std::cout << "wrote " << o->out << "\n";
    // Paste-ready for a scene file: strokes given as pixels refer to this camera.
    std::cout << "camera " << io::cameraToJson(used).dump() << "\n";
  });
}

}  // namespace jz::cli

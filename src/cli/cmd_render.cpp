// jianzhi render MESH_OR_SCENE -o OUT.png: a mesh file as it is, or a scene file's cut mesh.
#include <iostream>

#include "cli/camera_options.h"
#include "cli/commands.h"
#include "cli/pipeline.h"
#include "io/mesh_io.h"
#include "io/output_set.h"
#include "io/scene_json.h"

namespace jz::cli {

void addRenderCommand(CLI::App& app) {
  struct Opts {
    std::string input, out;
    CameraOptions camera;
  };
  auto o = std::make_shared<Opts>();
  CLI::App* cmd = app.add_subcommand("render", "Render a mesh (or a scene's cut mesh) to a PNG");
  cmd->add_option("input", o->input, "Mesh file (.obj .ply .off .stl) or scene file (.json)")->required();
  cmd->add_option("-o,--out", o->out, "Output PNG")->required();
  o->camera.add(*cmd);
  cmd->callback([o, cmd] {
    const std::filesystem::path in = o->input;
    Gpu gpu;
    if (io::lowerExtension(in) == ".json") {
      const scene::Scene s = io::readScene(in);
      const std::filesystem::path meshPath = io::resolveMeshPath(in, s);
      io::OutputSet outs({in, meshPath});
      const std::size_t png = outs.add(o->out, {".png"}, "-o");
      const surface::Mesh base = io::readMesh(meshPath);
      const Applied a = applyNamingScene(gpu, base, s, in);
      // Camera options given on the command line replace the scene's camera.
      Camera cam = s.camera;
      for (const char* opt : {"--camera", "--view", "--size", "--eye", "--target", "--up", "--fov"})
        if (cmd->count(opt) > 0) {
          cam = o->camera.resolve(base);
          break;
        }
      renderToPng(gpu, a.result.mesh, cam, outs.temporary(png));
      outs.commit();
    } else {
      io::OutputSet outs({in});
      const std::size_t png = outs.add(o->out, {".png"}, "-o");
      const surface::Mesh mesh = io::readMesh(in);
      renderToPng(gpu, mesh, o->camera.resolve(mesh), outs.temporary(png));
      outs.commit();
    }
    std::cout << "wrote " << o->out << "\n";
  });
}

}  // namespace jz::cli

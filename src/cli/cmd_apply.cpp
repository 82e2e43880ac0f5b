// jianzhi apply SCENE -o OUT.obj [--png OUT.png]: cut every placement of a scene.
#include <iostream>
#include <optional>

#include "cli/commands.h"
#include "cli/pipeline.h"
#include "io/mesh_io.h"
#include "io/output_set.h"
#include "io/scene_json.h"

namespace jz::cli {

void addApplyCommand(CLI::App& app) {
  struct Opts {
    std::string scene, out, png;
  };
  auto o = std::make_shared<Opts>();
  CLI::App* cmd = app.add_subcommand("apply", "Cut a scene's placements into its mesh and write the result");
  cmd->add_option("scene", o->scene, "Scene file (.json)")->required();
  cmd->add_option("-o,--out", o->out, "Output mesh (.obj or .ply)")->required();
  cmd->add_option("--png", o->png, "Also render the cut mesh at the scene camera to this PNG");
  cmd->callback([o] {
    const scene::Scene s = io::readScene(o->scene);
    const std::filesystem::path meshPath = io::resolveMeshPath(o->scene, s);
    // Every output is checked before any work and written only if all of them can be.
    io::OutputSet outs({o->scene, meshPath});
    const std::size_t meshOut = outs.add(o->out, {".obj", ".ply"}, "-o");
    std::optional<std::size_t> pngOut;
    if (!o->png.empty()) pngOut = outs.add(o->png, {".png"}, "--png");
    const surface::Mesh base = io::readMesh(meshPath);
    Gpu gpu;
    const Applied a = applyNamingScene(gpu, base, s, o->scene);
    io::writeMesh(outs.temporary(meshOut), a.result.mesh);
    if (pngOut) renderToPng(gpu, a.result.mesh, s.camera, outs.temporary(*pngOut));
    outs.commit();
    std::cout << "wrote " << o->out << "\n";
    if (pngOut) std::cout << "wrote " << o->png << "\n";
    printReports(s, a.result);
  });
}

}  // namespace jz::cli

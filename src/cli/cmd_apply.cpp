// jianzhi apply SCENE -o OUT.obj [--png OUT.png]: cut every placement of a scene.
#include <iostream>

#include "cli/commands.h"
#include "cli/pipeline.h"
#include "io/mesh_io.h"
#include "io/scene_json.h"

namespace jz::cli {

void addApplyCommand(CLI::App& app) {
  struct Opts {
    std::string scene, out, png;
    std::string compute = "auto";
  };
  auto o = std::make_shared<Opts>();
  CLI::App* cmd = app.add_subcommand("apply", "Cut a scene's placements into its mesh and write the result");
  cmd->add_option("scene", o->scene, "Scene file (.json)")->required();
  cmd->add_option("-o,--out", o->out, "Output mesh (.obj or .ply)")->required();
  cmd->add_option("--png", o->png, "Also render the cut mesh at the scene camera to this PNG");
  cmd->add_option("--compute", o->compute, "Which twin runs the compute kernels (region growth distances): cpu, gpu, or auto = the per-device policy (CPU twin on a CPU device such as lavapipe)")
      ->check(CLI::IsMember({"cpu", "gpu", "auto"}))
      ->capture_default_str();
  cmd->callback([o] {
    const scene::Scene s = io::readScene(o->scene);
    const std::filesystem::path meshPath = io::resolveMeshPath(o->scene, s);
    checkNotInput(o->out, {o->scene, meshPath});
    if (!o->png.empty()) checkNotInput(o->png, {o->scene, meshPath});
    const surface::Mesh base = io::readMesh(meshPath);
    Gpu gpu;
    const Applied a = applyScene(gpu, base, s, parseComputeChoice(o->compute));
    io::writeMesh(o->out, a.result.mesh);
    std::cout << "wrote " << o->out << "\n";
    if (!o->png.empty()) {
      renderToPng(gpu, a.result.mesh, s.camera, o->png);
      std::cout << "wrote " << o->png << "\n";
    }
    printReports(a);
  });
}

}  // namespace jz::cli

// jianzhi demo -o DIR: the embedded default scene, cut and rendered:
// DIR/demo.obj (cut mesh), DIR/demo.png (render), DIR/demo.scene.json (the scene, reusable
// with `jianzhi apply`).
#include <iostream>

#include "cli/choice_option.h"
#include "cli/commands.h"
#include "cli/demo_scene.h"
#include "cli/pipeline.h"
#include "io/mesh_io.h"
#include "io/output_set.h"
#include "io/scene_json.h"

namespace jz::cli {

void addDemoCommand(CLI::App& app) {
  struct Opts {
    std::string out = "out/demo";
    std::string compute = "auto";
    std::string examples = std::string(JZ_SOURCE_DIR) + "/examples";
  };
  auto o = std::make_shared<Opts>();
  CLI::App* cmd = app.add_subcommand("demo", "Cut both eyes into the example bull; write OBJ, PNG and scene");
  cmd->add_option("-o,--out", o->out, "Output folder (created if missing)")->capture_default_str();
  cmd->add_option("--compute", o->compute, "Which twin runs the compute kernels (region growth distances): cpu, gpu, or auto = the per-device policy (CPU twin on a CPU device such as lavapipe)")
      ->check(oneOf({"cpu", "gpu", "auto"}))
      ->capture_default_str();
  cmd->add_option("--examples", o->examples, "Folder holding cgal_bull.obj")->capture_default_str();
  cmd->callback([o] {
    const std::filesystem::path dir = o->out;
    scene::Scene s = demoScene(o->examples);
    std::filesystem::create_directories(dir);
    io::OutputSet outs({s.meshPath});
    const std::size_t objOut = outs.add(dir / "demo.obj", {".obj"}, "-o");
    const std::size_t pngOut = outs.add(dir / "demo.png", {".png"}, "-o");
    const std::size_t sceneOut = outs.add(dir / "demo.scene.json", {".json"}, "-o");
    const surface::Mesh base = io::readMesh(s.meshPath);
    render::LazyGpu gpu;
    const scene::AppliedScene a = apply::applyScene(gpu, base, s, parseComputeChoice(o->compute));
    io::writeMesh(outs.temporary(objOut), a.result.mesh);
    renderToPng(gpu, a.result.mesh, s.camera, outs.temporary(pngOut));
    io::writeScene(outs.temporary(sceneOut), s);
    outs.commit();
    printReports(a);
    std::cout << "wrote " << (dir / "demo.obj").string() << ", " << (dir / "demo.png").string() << ", "
              << (dir / "demo.scene.json").string() << "\n";
  });
}

}  // namespace jz::cli

// jianzhi apply SCENE -o OUT.obj [--png OUT.png]: cut every placement of a scene.
#include <chrono>
#include <iostream>

#include "cli/commands.h"
#include "cli/pipeline.h"
#include "io/mesh_io.h"
#include "io/scene_json.h"

namespace jz::cli {

void addApplyCommand(CLI::App& app) {
  struct Opts {
    std::string scene, out, png, timings;
  };
  auto o = std::make_shared<Opts>();
  CLI::App* cmd = app.add_subcommand("apply", "Cut a scene's placements into its mesh and write the result");
  cmd->add_option("scene", o->scene, "Scene file (.json)")->required();
  cmd->add_option("-o,--out", o->out, "Output mesh (.obj or .ply)")->required();
  cmd->add_option("--png", o->png, "Also render the cut mesh at the scene camera to this PNG");
  CLI::Option* timings = cmd->add_option("--timings", o->timings,
                  "Print the time of each stage per placement: --timings (text, after the report) "
                  "or --timings=json (one JSON object on stdout instead of the report)")
      ->expected(0, 1)
      ->check(CLI::IsMember({"text", "json"}));
  cmd->callback([o, timings] {
    if (timings->count() > 0 && o->timings.empty()) o->timings = "text";
    const scene::Scene s = io::readScene(o->scene);
    const std::filesystem::path meshPath = io::resolveMeshPath(o->scene, s);
    checkNotInput(o->out, {o->scene, meshPath});
    if (!o->png.empty()) checkNotInput(o->png, {o->scene, meshPath});
    using Clock = std::chrono::steady_clock;
    auto ms = [](Clock::time_point t0) {
      return std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
    };
    auto t0 = Clock::now();
    const surface::Mesh base = io::readMesh(meshPath);
    const double loadMs = ms(t0);
    Gpu gpu;
    const Applied a = applyScene(gpu, base, s);
    t0 = Clock::now();
    io::writeMesh(o->out, a.result.mesh);
    const double writeMs = ms(t0);
    const bool json = o->timings == "json";
    if (!json) std::cout << "wrote " << o->out << "\n";
    if (!o->png.empty()) {
      renderToPng(gpu, a.result.mesh, s.camera, o->png);
      if (!json) std::cout << "wrote " << o->png << "\n";
    }
    if (json) {
      std::cout << timingsJson(s, a, loadMs, writeMs) << "\n";
    } else {
      printReports(s, a.result);
      if (!o->timings.empty()) printTimings(s, a, loadMs, writeMs);
    }
  });
}

}  // namespace jz::cli

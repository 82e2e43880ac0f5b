// jianzhi apply SCENE -o OUT.{obj,ply,gltf,glb} [--png OUT.png] [--thickness T]
//   [--svg DIR [--svg-scale MM]] [--timings[=json]]: cut every placement of a scene and write
//   the result.
#include <chrono>
#include <cstdio>
#include <iostream>
#include <optional>

#include "cli/commands.h"
#include "cli/look_options.h"
#include "cli/pipeline.h"
#include "core/error.h"
#include "io/cut_svg.h"
#include "io/mesh_io.h"
#include "io/output_set.h"
#include "io/scene_json.h"
#include "scene/place_pattern.h"

namespace jz::cli {
namespace {

/// Per placement, DIR/placement_<i>_<pattern>.svg: the pattern as laid out in its chart (cut)
/// and the chart's border (score), at mmPerUnit. The chart is the one preparePlacement makes
/// on the base mesh at the placement's anchor: the pattern is the same whatever was cut
/// before, the region border is the base mesh's.
void writeCutFiles(const std::filesystem::path& dir, const surface::Mesh& base,
                   const scene::Scene& s, const std::vector<scene::SurfaceAnchor>& anchors,
                   double mmPerUnit, bool quiet) {
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec) throw Error(ErrorCode::IoError, dir.string() + ": cannot create folder (" + ec.message() + ")");
  scene::PlaceOptions po;
  po.up = s.camera.screenUp();
  io::CutSvgOptions so;
  so.mmPerUnit = mmPerUnit;
  for (std::size_t i = 0; i < s.placements.size(); ++i) {
    const scene::PreparedPlacement pp = scene::preparePlacement(base, s.placements[i], anchors[i], po);
    char name[32];
    std::snprintf(name, sizeof name, "placement_%02zu_", i);
    const std::filesystem::path out = dir / (name + s.placements[i].pattern + ".svg");
    io::writeCutSvg(out, pp.patternInChart, io::chartBorderLoops(pp.chart), so);
    if (!quiet) std::cout << "wrote " << out.string() << "\n";
  }
}

}  // namespace

void addApplyCommand(CLI::App& app) {
  struct Opts {
    std::string scene, out, png, timings, svgDir;
    std::optional<double> thickness;  // unset: the scene look's
    double svgScale = 1.0;
    std::string compute = "auto";
  };
  auto o = std::make_shared<Opts>();
  CLI::App* cmd = app.add_subcommand("apply", "Cut a scene's placements into its mesh and write the result");
  cmd->add_option("scene", o->scene, "Scene file (.json)")->required();
  cmd->add_option("-o,--out", o->out, "Output mesh (.obj, .ply, .gltf or .glb)")->required();
  cmd->add_option("--png", o->png, "Also render the cut mesh at the scene camera to this PNG (in the scene's look)");
  cmd->add_option("--thickness", o->thickness,
                  "Write the solid paper shell of this thickness (model units) instead of the surface "
                  "(default: the scene look's thickness, 0 = the surface)");
  cmd->add_option("--svg", o->svgDir, "Also write one cut file (SVG: cut and score layers) per placement into this folder");
  cmd->add_option("--svg-scale", o->svgScale, "Millimetres per model unit in the cut files (default 1)");
  cmd->add_option("--compute", o->compute, "Which twin runs the compute kernels (region growth distances): cpu, gpu, or auto = the per-device policy (CPU twin on a CPU device such as lavapipe)")
      ->check(CLI::IsMember({"cpu", "gpu", "auto"}))
      ->capture_default_str();
  CLI::Option* timings = cmd->add_option("--timings", o->timings,
                  "Print the time of each stage per placement: --timings (text, after the report) "
                  "or --timings=json (one JSON object on stdout instead of the report)")
      ->expected(0, 1)
      ->check(CLI::IsMember({"text", "json"}));
  cmd->callback([o, timings] {
    if (timings->count() > 0 && o->timings.empty()) o->timings = "text";
    if (o->thickness && *o->thickness < 0) throw Error(ErrorCode::InvalidArgument, "--thickness: must be >= 0");
    if (!(o->svgScale > 0)) throw Error(ErrorCode::InvalidArgument, "--svg-scale: must be > 0");
    const scene::Scene s = io::readScene(o->scene);
    const Look look = io::resolveLook(o->scene, s);
    const std::filesystem::path meshPath = io::resolveMeshPath(o->scene, s);
    // Every output is checked before any work and written only if all of them can be.
    std::vector<std::filesystem::path> inputs{o->scene, meshPath};
    if (!look.background.empty()) inputs.push_back(look.background);
    io::OutputSet outs(inputs);
    const std::size_t meshOut = outs.add(o->out, {".obj", ".ply", ".gltf", ".glb"}, "-o");
    std::optional<std::size_t> pngOut;
    if (!o->png.empty()) pngOut = outs.add(o->png, {".png"}, "--png");
    using Clock = std::chrono::steady_clock;
    auto ms = [](Clock::time_point t0) {
      return std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
    };
    auto t0 = Clock::now();
    const surface::Mesh base = io::readMesh(meshPath);
    const double loadMs = ms(t0);
    Gpu gpu;
    const Applied a = applyNamingScene(gpu, base, s, o->scene, parseComputeChoice(o->compute));
    t0 = Clock::now();
    writeCutMesh(outs.temporary(meshOut), a.result.mesh, o->thickness.value_or(look.thickness), look.creaseDeg);
    const double writeMs = ms(t0);
    const bool json = o->timings == "json";
    if (pngOut) renderLookToPng(gpu, a.result.mesh, s.camera, look, outs.temporary(*pngOut));
    outs.commit();
    if (!json) std::cout << "wrote " << o->out << "\n";
    if (pngOut && !json) std::cout << "wrote " << o->png << "\n";
    // Cut files and timings are per expanded placement (a mirror partner is cut on its own).
    if (!o->svgDir.empty()) writeCutFiles(o->svgDir, base, a.expanded.scene, a.anchors, o->svgScale, json);
    if (json) {
      std::cout << timingsJson(a.expanded.scene, a, loadMs, writeMs) << "\n";
    } else {
      printReports(a);
      if (!o->timings.empty()) printTimings(a.expanded.scene, a, loadMs, writeMs);
    }
  });
}

}  // namespace jz::cli

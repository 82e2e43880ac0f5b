// jianzhi apply SCENE -o OUT.{obj,ply,gltf,glb} [--png OUT.png] [look options: --thickness T
//   writes the shell, the others change the --png render] [--svg DIR [--svg-scale MM]]
//   [--timings[=json]] [--keep-going]: cut every placement of a scene and write the result,
//   all outputs or none.
#include <chrono>
#include <cstdio>
#include <iostream>
#include <nlohmann/json.hpp>
#include <optional>

#include "cli/choice_option.h"
#include "cli/clip_check.h"
#include "cli/commands.h"
#include "cli/look_options.h"
#include "cli/stroke_overlay.h"
#include "cli/pipeline.h"
#include "core/error.h"
#include "io/cut_svg.h"
#include "io/mesh_io.h"
#include "io/output_set.h"
#include "io/repaired_anchors.h"
#include "io/scene_json.h"
#include "scene/place_pattern.h"

namespace jz::cli {
namespace {

/// Per placement that was cut, DIR/placement_<i>_<pattern>.svg: the pattern as laid out in
/// its chart (cut) and the chart's border (score), at mmPerUnit, written into outs' folder
/// (written at commit with the other outputs, or not at all). The chart is the one
/// preparePlacement makes on the base mesh at the placement's anchor: the pattern is the same
/// whatever was cut before, the region border is the base mesh's.
std::vector<std::filesystem::path> writeCutFiles(io::OutputSet& outs, std::size_t folder, const surface::Mesh& base,
                                                 const scene::AppliedScene& a, double mmPerUnit) {
  const scene::Scene& s = a.expanded.scene;
  scene::PlaceOptions po;
  po.up = s.camera.screenUp();
  io::CutSvgOptions so;
  so.mmPerUnit = mmPerUnit;
  std::vector<std::filesystem::path> written;
  for (std::size_t i = 0; i < s.placements.size(); ++i) {
    if (!a.status[i].cut) continue;  // --keep-going: no cut, no cut file
    const scene::PreparedPlacement pp = scene::preparePlacement(base, s.placements[i], a.anchors[i], po);
    char name[32];
    std::snprintf(name, sizeof name, "placement_%02zu_", i);
    const std::size_t out = outs.addInFolder(folder, name + s.placements[i].pattern + ".svg", {".svg"}, "--svg");
    io::writeCutSvg(outs.temporary(out), pp.patternInChart, io::chartBorderLoops(pp.chart), so);
    written.push_back(outs.target(out));
  }
  return written;
}

// The pattern of document placement i (its first expanded placement).
std::string patternOf(const scene::AppliedScene& a, std::size_t i) {
  for (std::size_t k = 0; k < a.expanded.origin.size(); ++k)
    if (a.expanded.origin[k].placement == i) return a.expanded.scene.placements[k].pattern;
  return "?";
}

/// --keep-going: what was not cut and why, and regions that cover much of the model, on
/// stderr (stdout may carry the JSON timings).
std::size_t reportProblems(const scene::Scene& doc, const scene::AppliedScene& a) {
  std::size_t uncut = 0;
  for (std::size_t i = 0; i < a.status.size(); ++i) {
    const auto& st = a.status[i];
    const std::string who = a.expanded.name(i) + " (" + a.expanded.scene.placements[i].pattern + ")";
    if (!st.cut) {
      ++uncut;
      std::cerr << "jianzhi: " << who << " not cut: " << st.error() << "\n";
      continue;
    }
    for (const std::string& w : st.report.warnings)
      std::cerr << "jianzhi: warning: " << who << ": " << w << " (cut anyway: params.check = 1)\n";
    if (st.report.regionShare > scene::kCoverageWarning) {
      std::fprintf(stderr,
                   "jianzhi: warning: %s: its region covers %.0f%% of the model's surface (more than %.0f%%): "
                   "the cut may take more than meant; scale the pattern down or lower the region's k\n",
                   who.c_str(), 100 * st.report.regionShare, 100 * scene::kCoverageWarning);
    }
  }
  // An entry whose anchor or curve is not on the model was left out (--keep-going).
  std::size_t left = 0;
  for (std::size_t i = 0; i < a.unresolved.size(); ++i) {
    if (a.unresolved[i].empty()) continue;
    ++left;
    ++uncut;
    std::cerr << "jianzhi: placement " << i << " (" << doc.placements[i].pattern << ") not cut: " << a.unresolved[i]
              << "\n";
  }
  // A mirrored entry whose partner could not be made was cut alone: the partner is a
  // placement not cut too (index, pattern, "mirror partner", why).
  std::size_t partners = 0;
  for (std::size_t i = 0; i < a.mirrorErrors.size(); ++i) {
    if (!a.mirrorErrors[i]) continue;
    ++partners;
    ++uncut;
    const PlacementRef partner{i, true, patternOf(a, i)};
    std::cerr << "jianzhi: " << partner.name() << " not cut: " << a.mirrorErrors[i]->reason() << "\n";
  }
  if (uncut > 0)
    std::cerr << "jianzhi: " << uncut << " of " << a.status.size() + partners + left
              << " placements not cut (--keep-going); the outputs hold the others (exit status "
              << kExitPartial << ")\n";
  return uncut;
}

}  // namespace

void addApplyCommand(CLI::App& app) {
  struct Opts {
    std::string scene, out, png, timings, svgDir;
    LookOptions look;  // the written mesh's shell and the --png render
    double svgScale = 1.0;
    std::string compute = "auto";
    bool keepGoing = false;
    bool repair = false;
    bool showStrokes = false;
  };
  auto o = std::make_shared<Opts>();
  CLI::App* cmd = app.add_subcommand("apply", "Cut a scene's placements into its mesh and write the result");
  cmd->add_option("scene", o->scene, "Scene file (.json)")->required();
  cmd->add_option("-o,--out", o->out, "Output mesh (.obj, .ply, .gltf or .glb)")->required();
  cmd->add_option("--png", o->png, "Also render the cut mesh at the scene camera to this PNG (in the scene's look unless the look options say otherwise)");
  o->look.add(*cmd, "Write (and draw with --png) the solid paper shell of this thickness (model units) "
                    "instead of the surface (default: the scene look's thickness, 0 = the surface)");
  cmd->add_option("--svg", o->svgDir, "Also write one cut file (SVG: cut and score layers) per placement into this folder");
  cmd->add_option("--svg-scale", o->svgScale, "Millimetres per model unit in the cut files (default 1)");
  cmd->add_flag("--show-strokes", o->showStrokes,
                "Draw the strip curves and drawn boundaries (magenta) and anchors (cyan rings) over the --png image");
  cmd->add_flag("--keep-going", o->keepGoing,
                "Cut every placement that can be cut, report each that cannot on stderr, write the outputs "
                "and exit with status 4 if any was left out (default: the first placement that cannot be cut "
                "fails the command and nothing is written)");
  cmd->add_flag("--repair", o->repair, "Repair the mesh first (duplicate and zero-area faces, non-manifold edges and vertices, orientation, open seams; docs/repair.md): cuts are then not refused for those defects");
  cmd->add_option("--compute", o->compute, "Which twin runs the compute kernels (region growth distances): cpu, gpu, or auto = the per-device policy (CPU twin on a CPU device such as lavapipe)")
      ->check(oneOf({"cpu", "gpu", "auto"}))
      ->capture_default_str();
  CLI::Option* timings = cmd->add_option("--timings", o->timings,
                  "Print the time of each stage per placement: --timings (text, after the report) "
                  "or --timings=json (one JSON object on stdout instead of the report)")
      ->expected(0, 1)
      ->check(oneOf({"text", "json"}));
  cmd->callback([o, timings] {
    if (timings->count() > 0 && o->timings.empty()) o->timings = "text";
    auto body = [&] {
      if (o->showStrokes && o->png.empty())
        throw Error(ErrorCode::InvalidArgument, "--show-strokes: draws over the --png image, and there is no --png");
      if (!(o->svgScale > 0)) throw Error(ErrorCode::InvalidArgument, "--svg-scale: must be > 0");
      scene::Scene s = io::readScene(o->scene);
      const Look look = o->look.resolve(io::resolveLook(o->scene, s));
      if (const std::string drawOnly = o->look.drawingOnlyOptionGiven(); o->png.empty() && !drawOnly.empty())
        throw Error(ErrorCode::InvalidArgument, drawOnly + ": only changes the --png render, and there is no --png");
      const std::filesystem::path meshPath = io::existingMeshPath(o->scene, s);
      // Every output is checked before any work and written only if all of them can be.
      std::vector<std::filesystem::path> inputs{o->scene, meshPath};
      if (!look.background.empty()) inputs.push_back(look.background);
      io::OutputSet outs(inputs);
      const std::size_t meshOut = outs.add(o->out, {".obj", ".ply", ".gltf", ".glb"}, "-o");
      std::optional<std::size_t> pngOut;
      if (!o->png.empty()) pngOut = outs.add(o->png, {".png"}, "--png");
      // Read before the cut, so that a bad image fails the command first.
      const auto background = pngOut ? loadBackground(look, o->look.backgroundOrigin()) : nullptr;
      std::optional<std::size_t> svgFolder;
      if (!o->svgDir.empty()) svgFolder = outs.addFolder(o->svgDir, "--svg");
      using Clock = std::chrono::steady_clock;
      auto ms = [](Clock::time_point t0) {
        return std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
      };
      auto t0 = Clock::now();
      const surface::Mesh base = io::readSceneMesh(meshPath, s, o->repair);
      const double loadMs = ms(t0);
      render::LazyGpu gpu;
      const scene::AppliedScene a =
          apply::applyNamingScene(gpu, base, s, o->scene, parseComputeChoice(o->compute), o->keepGoing);
      t0 = Clock::now();
      writeCutMesh(outs.temporary(meshOut), a.result.mesh, look.thickness, look.creaseDeg);
      const double writeMs = ms(t0);
      const bool json = o->timings == "json";
      if (pngOut) {
        const StrokeMarks marks = strokeMarks(a.expanded, base);
        renderLookToPng(gpu, a.result.mesh, viewOf(a.result.mesh, s.camera, "--png"), look, background,
                        outs.temporary(*pngOut), o->showStrokes ? &marks : nullptr);
      }
      // Cut files and timings are per expanded placement (a mirror partner is cut on its own).
      std::vector<std::filesystem::path> cutFiles;
      if (svgFolder) cutFiles = writeCutFiles(outs, *svgFolder, base, a, o->svgScale);
      outs.commit();
      if (!json) {
        std::cout << "wrote " << o->out << "\n";
        if (pngOut) std::cout << "wrote " << o->png << "\n";
        for (const auto& f : cutFiles) std::cout << "wrote " << f.string() << "\n";
      }
      if (reportProblems(s, a) > 0) setPartialResult();
      if (json) {
        std::cout << timingsJson(a.expanded.scene, a, loadMs, writeMs) << "\n";
      } else {
        printReports(a);
        if (!o->timings.empty()) printTimings(a.expanded.scene, a, loadMs, writeMs);
      }
    };
    try {
      body();
    } catch (const Error& e) {
      // --timings=json: stdout carries one JSON object whatever happens; the error's then.
      if (o->timings == "json")
        std::cout << nlohmann::json{{"error",
                                     {{"code", std::string(toString(e.code()))},
                                      {"message", e.what()},
                                      {"exit", exitCode(e.errorClass())}}}}
                         .dump()
                  << "\n";
      throw;
    }
  });
}

}  // namespace jz::cli

#pragma once
// What the subcommands share beyond apply/apply_scene.h: --compute parsing, rendering a mesh
// to PNG, refusing to overwrite inputs, timings and report lines.
#include <filesystem>
#include <memory>

#include "apply/apply_scene.h"
#include "render/lazy_gpu.h"
#include "render/mesh_renderer.h"
#include "scene/engine.h"
#include "scene/mirror.h"
#include "scene/recompute.h"
#include "scene/scene.h"
#include "surface/mesh.h"

namespace jz::cli {

/// Parses "cpu" | "gpu" | "auto"; throws jz::Error(InvalidArgument) naming --compute.
apply::ComputeChoice parseComputeChoice(const std::string& s);

/// Renders mesh at camera to a PNG (atomic write).
void renderToPng(render::LazyGpu& gpu, const surface::Mesh& mesh, const Camera& camera,
                 const std::filesystem::path& png);

/// Refuses to write over an input file (the inputs are never modified).
void checkNotInput(const std::filesystem::path& out, const std::vector<std::filesystem::path>& inputs);

/// --timings: a table of the stages per placement and the totals.
void printTimings(const scene::Scene& s, const scene::AppliedScene& a, double loadMs, double writeMs);
/// --timings=json: {"load_ms", "placements": [{"index", "pattern", "region_faces",
/// "stages_ms": {...}, "total_ms"}], "cut_total_ms", "write_ms"}.
std::string timingsJson(const scene::Scene& s, const scene::AppliedScene& a, double loadMs, double writeMs);

/// Prints a one-line summary per placement: loops, region, the chart's figures; names mirror
/// partners and says which plane they used.
void printReports(const scene::AppliedScene& a);

}  // namespace jz::cli

#pragma once
// What the subcommands share: a Vulkan context and renderer on demand, scene application
// (resolve anchors -> recompute), rendering a mesh to PNG.
#include <filesystem>
#include <memory>

#include "gpu/context.h"
#include "render/mesh_renderer.h"
#include "scene/engine.h"
#include "scene/mirror.h"
#include "scene/recompute.h"
#include "scene/scene.h"
#include "surface/mesh.h"

namespace jz::cli {

/// One Vulkan context + renderer for the process (created on first use: lavapipe start-up
/// and shader compilation cost ~100 ms, so commands that need no GPU never pay it).
class Gpu {
 public:
  Gpu() = default;
  Gpu(const Gpu&) = delete;
  Gpu& operator=(const Gpu&) = delete;
  /// Adds the validation layer's message count (JZ_VULKAN_VALIDATION=1) to
  /// validationMessagesSeen(); main fails the command if it is not zero.
  ~Gpu();
  gpu::Context& context();
  [[nodiscard]] std::uint32_t validationMessages() const;
  render::MeshRenderer& renderer();

 private:
  std::unique_ptr<gpu::Context> ctx_;
  std::unique_ptr<render::MeshRenderer> renderer_;
};

/// Which twin of the compute kernels runs (--compute): Auto is gpu/compute_policy.h's
/// per-device choice (the CPU twin on lavapipe or without Vulkan).
enum class ComputeChoice { Auto, Cpu, Gpu };

/// Parses "cpu" | "gpu" | "auto"; throws jz::Error(InvalidArgument) naming --compute.
ComputeChoice parseComputeChoice(const std::string& s);

/// Vulkan validation messages of every Gpu of this process so far (a command that misuses
/// Vulkan must not pass its tests).
std::uint32_t validationMessagesSeen();

struct Applied {
  scene::RecomputeResult result;
  std::vector<scene::SurfaceAnchor> anchors;  // of the expanded scene (mirror partners included)
  std::vector<scene::PlacementStatus> status;  // per expanded placement, with stage timings
  double cutMs = 0;     // loaded mesh -> cut mesh (engine update, no file IO)
  double anchorMs = 0;  // resolving pixel anchors (render + readback)
  scene::ExpandedScene expanded;              // the plain placements that were cut
  std::string computePath = "cpu";            // what ran region growth's distances
  std::size_t curveKernelRuns = 0;            // strips whose curve distances the GPU kernel gave
};

/// True when s has pixel anchors or pixel strokes: preparing it renders base at s.camera.
bool usesPixels(const scene::Scene& s);

/// The document made ready for the engine, the same way for every command that cuts (apply,
/// render, animate per frame): pixel anchors resolved by GPU readback at s.camera (which
/// leaves base uploaded in gpu's renderer when usesPixels(s)), strokes (§4.2 region curves
/// and boundaries) resolved into samples on base, mirrored placements expanded
/// (scene/mirror.h). resolveMs: the time of the first two. Throws jz::Error naming the
/// placement in s's numbering.
scene::ExpandedScene prepareScene(Gpu& gpu, const surface::Mesh& base, const scene::Scene& s,
                                  double* resolveMs = nullptr);

/// prepareScene, then every placement cut with a fresh scene::Engine: resolves the scene's anchors on base (GPU readback for pixel anchors), expands mirrored
/// placements (scene/mirror.h) and cuts every placement with scene::Engine. Throws jz::Error
/// naming the placement ("placement 0 (mirror partner): ..."); base is untouched.
/// keepGoing: a placement that cannot be cut is left out and reported in status (cut false,
/// its message with placements named as above) instead.
Applied applyScene(Gpu& gpu, const surface::Mesh& base, const scene::Scene& s,
                   ComputeChoice compute = ComputeChoice::Auto, bool keepGoing = false);

/// applyScene, with errors that do not name a file yet prefixed by the scene file's name.
Applied applyNamingScene(Gpu& gpu, const surface::Mesh& base, const scene::Scene& s,
                         const std::filesystem::path& sceneFile,
                         ComputeChoice compute = ComputeChoice::Auto, bool keepGoing = false);

/// Renders mesh at camera to a PNG (atomic write).
void renderToPng(Gpu& gpu, const surface::Mesh& mesh, const Camera& camera,
                 const std::filesystem::path& png);

/// Refuses to write over an input file (the inputs are never modified).
void checkNotInput(const std::filesystem::path& out, const std::vector<std::filesystem::path>& inputs);

/// --timings: a table of the stages per placement and the totals.
void printTimings(const scene::Scene& s, const Applied& a, double loadMs, double writeMs);
/// --timings=json: {"load_ms", "placements": [{"index", "pattern", "cut", "region_faces",
/// "region_share", "stages_ms": {...}, "total_ms"} (+ "error": {"code", "message"} and
/// "blocked_by" when not cut)], "cut_total_ms", "write_ms"}.
std::string timingsJson(const scene::Scene& s, const Applied& a, double loadMs, double writeMs);

/// Prints a one-line summary per placement.
void printReports(const scene::Scene& s, const scene::RecomputeResult& r);
/// The same for an applied scene: names mirror partners and says which plane they used.
void printReports(const Applied& a);

}  // namespace jz::cli

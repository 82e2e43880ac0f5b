#pragma once
// Applying a scene (`jianzhi apply`, `render`, `demo`): its pixel anchors and strokes resolved
// on the base mesh through the GPU (render/anchor_resolver.h, render/stroke_resolver.h), region
// distances from the compute kernel where the device policy says so, then the document cut
// by scene::SceneCutter (mirrors expanded, the incremental engine).
#include <filesystem>

#include "render/lazy_gpu.h"
#include "scene/scene_cutter.h"

namespace jz::apply {

/// Which twin of the compute kernels runs (--compute): Auto is gpu/compute_policy.h's
/// per-device choice (the CPU twin on lavapipe or without Vulkan).
enum class ComputeChoice { Auto, Cpu, Gpu };

/// True when s has pixel anchors or pixel strokes: preparing it renders base at s.camera.
bool usesPixels(const scene::Scene& s);

/// The document made ready for the engine, the same way for every command that cuts (apply,
/// render, animate per frame): pixel anchors resolved by GPU readback at s.camera (which
/// leaves base uploaded in gpu's renderer when usesPixels(s)), strokes (§4.2 region curves
/// and boundaries) resolved into samples on base, mirrored placements expanded
/// (scene/mirror.h). resolveMs: the time of the first two. Throws jz::Error naming the
/// placement in s's numbering.
scene::ExpandedScene prepareScene(render::LazyGpu& gpu, const surface::Mesh& base,
                                  const scene::Scene& s, double* resolveMs = nullptr);

/// Resolves the scene's anchors on base (GPU readback for pixel anchors), expands mirrored
/// placements and cuts every placement (a placement too large for its anchor is told the
/// largest scale that fits: scene::EngineOptions::suggestScale). Throws jz::Error naming the placement
/// ("placement 0 (mirror partner): ..."); base is untouched. keepGoing: a placement that
/// cannot be cut is left out and reported in status (cut false, its message naming
/// placements as above) instead.
scene::AppliedScene applyScene(render::LazyGpu& gpu, const surface::Mesh& base, const scene::Scene& s,
                               ComputeChoice compute = ComputeChoice::Auto, bool keepGoing = false);

/// applyScene, with errors that do not name a file yet prefixed by the scene file's name.
scene::AppliedScene applyNamingScene(render::LazyGpu& gpu, const surface::Mesh& base,
                                     const scene::Scene& s, const std::filesystem::path& sceneFile,
                                     ComputeChoice compute = ComputeChoice::Auto, bool keepGoing = false);

}  // namespace jz::apply

#include "apply/apply_scene.h"

#include <limits>

#include "core/error.h"
#include "core/timing.h"
#include "gpu/compute_policy.h"
#include "gpu/gpu_curve_distance.h"
#include "gpu/gpu_face_distance.h"
#include "render/anchor_resolver.h"
#include "render/stroke_resolver.h"
#include "scene/curve_resolution.h"

namespace jz::apply {
namespace {

// A kernel's distances per soup triangle as a distance per face of mesh (faceOf: the soup's
// triangle -> face map); the faces not in the soup (deleted) are infinitely far.
surface::FaceDistanceFn perFaceDistances(const surface::Mesh& mesh, const std::vector<surface::FaceId>& faceOf,
                                         const std::vector<float>& d) {
  auto perFace = std::make_shared<std::vector<double>>(mesh.faceCount(), std::numeric_limits<double>::infinity());
  for (std::size_t t = 0; t < faceOf.size() && t < d.size(); ++t) (*perFace)[std::size_t(faceOf[t])] = double(d[t]);
  return [perFace](surface::FaceId f) { return (*perFace)[std::size_t(f)]; };
}

// Region growth's distances from the GPU kernel (compute/face_distance.comp), one dispatch per
// placement over the mesh as it is then (deleted faces are not in the soup: mapped back).
std::function<surface::FaceDistanceFn(const surface::Mesh&, const Vec3&)> gpuDistanceField(gpu::Context& ctx) {
  return [&ctx](const surface::Mesh& mesh, const Vec3& centre) -> surface::FaceDistanceFn {
    std::vector<surface::FaceId> faceOf;
    const TriangleSoup soup = mesh.toSoup(&faceOf);
    gpu::GpuFaceDistance kernel(ctx, soup);
    const std::vector<float> d = kernel.distances(centre);
    return perFaceDistances(mesh, faceOf, d);
  };
}

// A strip's curve distances from the GPU kernel (compute/curve_distance.comp), one dispatch
// per strip placement over the mesh as it is then, mapped back to face ids like the above.
std::function<surface::FaceDistanceFn(const surface::Mesh&, const std::vector<Vec3>&)> gpuCurveDistanceField(
    gpu::Context& ctx, std::size_t& dispatches) {
  return [&ctx, &dispatches](const surface::Mesh& mesh, const std::vector<Vec3>& curve) -> surface::FaceDistanceFn {
    ++dispatches;
    std::vector<surface::FaceId> faceOf;
    const TriangleSoup soup = mesh.toSoup(&faceOf);
    gpu::GpuCurveDistance kernel(ctx, soup);
    const std::vector<float> d = kernel.distances(curve);
    return perFaceDistances(mesh, faceOf, d);
  };
}

}  // namespace

bool usesPixels(const scene::Scene& s) {
  bool pixels = scene::hasPixelCurves(s);
  for (const auto& p : s.placements) pixels |= p.anchor.pixel.has_value();
  return pixels;
}

namespace {

// Anchors and strokes of s on base: pixels through the GPU readback, surface points as given.
// errors (when given): per placement, why its anchor or curve could not be resolved.
scene::Scene resolveOnBase(render::LazyGpu& gpu, const surface::Mesh& base, const scene::Scene& s,
                           std::vector<scene::SurfaceAnchor>& anchors, double* ms,
                           std::vector<std::string>* errors = nullptr) {
  const auto t0 = Clock::now();
  const bool needsGpu = usesPixels(s);
  anchors.clear();
  if (needsGpu) {
    gpu.renderer().upload(base.toSoup());
    anchors = render::resolveAnchors(gpu.renderer(), base, s, errors);
  } else {
    for (const auto& p : s.placements) anchors.push_back(*p.anchor.surface);
  }
  // Strokes (region curves and boundaries) become dense samples on the base mesh.
  scene::Scene resolved = s;
  render::resolveStrokes(needsGpu ? &gpu.renderer() : nullptr, base, resolved, errors);
  if (ms) *ms = msSince(t0);
  return resolved;
}

}  // namespace

scene::ExpandedScene prepareScene(render::LazyGpu& gpu, const surface::Mesh& base,
                                  const scene::Scene& s, double* resolveMs) {
  std::vector<scene::SurfaceAnchor> anchors;
  const scene::Scene resolved = resolveOnBase(gpu, base, s, anchors, resolveMs);
  return scene::expandMirrors(resolved, base, anchors);
}

scene::AppliedScene applyScene(render::LazyGpu& gpu, const surface::Mesh& base, const scene::Scene& s,
                               ComputeChoice compute, bool keepGoing) {
  std::vector<scene::SurfaceAnchor> anchors;
  double anchorMs = 0;
  std::vector<std::string> unresolved;  // keepGoing: left out, reported like any failure
  const scene::Scene resolved = resolveOnBase(gpu, base, s, anchors, &anchorMs, keepGoing ? &unresolved : nullptr);
  scene::EngineOptions options;
  options.keepGoing = keepGoing;
  options.suggestScale = true;  // one cut of the scene: a failure is worth the search
  bool useGpu = compute == ComputeChoice::Gpu;
  if (compute == ComputeChoice::Auto) {
    try {
      useGpu = gpu::chooseComputePath(&gpu.context()) == gpu::ComputePath::Gpu;
    } catch (const Error&) {
      useGpu = false;  // no Vulkan device: the CPU twin, as the policy says without a context
    }
  }
  std::size_t curveRuns = 0;  // counted by the kernel's field while the engine runs
  if (useGpu) {
    options.distanceField = gpuDistanceField(gpu.context());
    options.curveDistanceField = gpuCurveDistanceField(gpu.context(), curveRuns);
  }
  scene::AppliedScene a = scene::applyResolved(base, resolved, anchors, options, unresolved);
  a.curveKernelRuns = curveRuns;
  a.anchorMs = anchorMs;
  a.computePath = useGpu ? "gpu" : "cpu";
  return a;
}

scene::AppliedScene applyNamingScene(render::LazyGpu& gpu, const surface::Mesh& base,
                                     const scene::Scene& s, const std::filesystem::path& sceneFile,
                                     ComputeChoice compute, bool keepGoing) {
  try {
    return applyScene(gpu, base, s, compute, keepGoing);
  } catch (Error& e) {
    e.inFile(sceneFile.string());  // unless it names its file already
    throw;
  }
}

}  // namespace jz::apply

#include "cli/pipeline.h"

#include <cstdlib>
#include <limits>
#include <iostream>
#include <string>

#include "core/error.h"
#include "gpu/compute_policy.h"
#include "gpu/gpu_face_distance.h"
#include "io/png.h"
#include "render/anchor_resolver.h"
#include "scene/engine.h"

namespace jz::cli {

gpu::Context& Gpu::context() {
  if (!ctx_) {
    // JZ_VULKAN_VALIDATION=1 turns the validation layer on (the CLI tests do): any message
    // then makes the command fail at exit (see ~Gpu).
    gpu::ContextOptions options;
    const char* v = std::getenv("JZ_VULKAN_VALIDATION");
    options.validation = v && std::string(v) == "1";
    ctx_ = std::make_unique<gpu::Context>(options);
  }
  return *ctx_;
}

std::uint32_t Gpu::validationMessages() const {
  return ctx_ ? ctx_->validationMessageCount() : 0;
}

Gpu::~Gpu() {
  renderer_.reset();
  const std::uint32_t n = validationMessages();
  if (n > 0) {
    std::cerr << "jianzhi: internal error: " << n << " Vulkan validation messages\n";
    std::_Exit(1);
  }
}

render::MeshRenderer& Gpu::renderer() {
  if (!renderer_) renderer_ = std::make_unique<render::MeshRenderer>(context());
  return *renderer_;
}

ComputeChoice parseComputeChoice(const std::string& s) {
  if (s == "auto") return ComputeChoice::Auto;
  if (s == "cpu") return ComputeChoice::Cpu;
  if (s == "gpu") return ComputeChoice::Gpu;
  throw Error(ErrorCode::InvalidArgument, "--compute: expected cpu, gpu or auto, got '" + s + "'");
}

namespace {

// Region growth's distances from the GPU kernel (compute/face_distance.comp), one dispatch per
// placement over the mesh as it is then (deleted faces are not in the soup: mapped back).
std::function<surface::FaceDistanceFn(const surface::Mesh&, const Vec3&)> gpuDistanceField(gpu::Context& ctx) {
  return [&ctx](const surface::Mesh& mesh, const Vec3& centre) -> surface::FaceDistanceFn {
    std::vector<surface::FaceId> faceOf;
    const TriangleSoup soup = mesh.toSoup(&faceOf);
    gpu::GpuFaceDistance kernel(ctx, soup);
    const std::vector<float> d = kernel.distances(centre);
    auto perFace = std::make_shared<std::vector<double>>(mesh.faceCount(), std::numeric_limits<double>::infinity());
    for (std::size_t t = 0; t < faceOf.size() && t < d.size(); ++t) (*perFace)[std::size_t(faceOf[t])] = double(d[t]);
    return [perFace](surface::FaceId f) { return (*perFace)[std::size_t(f)]; };
  };
}

}  // namespace

Applied applyScene(Gpu& gpu, const surface::Mesh& base, const scene::Scene& s, ComputeChoice compute) {
  Applied a;
  bool needsGpu = false;
  for (const auto& p : s.placements) needsGpu |= p.anchor.pixel.has_value();
  std::vector<scene::SurfaceAnchor> anchors;
  if (needsGpu) {
    gpu.renderer().upload(base.toSoup());
    anchors = render::resolveAnchors(gpu.renderer(), base, s);
  } else {
    for (const auto& p : s.placements) anchors.push_back(*p.anchor.surface);
  }
  a.expanded = scene::expandMirrors(s, base, anchors);
  a.anchors = a.expanded.anchors;
  scene::EngineOptions options;
  bool useGpu = compute == ComputeChoice::Gpu;
  if (compute == ComputeChoice::Auto) {
    try {
      useGpu = gpu::chooseComputePath(&gpu.context()) == gpu::ComputePath::Gpu;
    } catch (const Error&) {
      useGpu = false;  // no Vulkan device: the CPU twin, as the policy says without a context
    }
  }
  if (useGpu) {
    options.distanceField = gpuDistanceField(gpu.context());
    a.computePath = "gpu";
  }
  scene::Engine engine(base, options);
  try {
    // The engine checks the anchors' faces and names the (expanded) placement.
    engine.update(a.expanded.scene, a.anchors);
  } catch (const Error& e) {
    throw a.expanded.rename(e);
  }
  a.result.mesh = engine.exportMesh();
  a.result.faceSource = engine.exportFaceSource();
  for (const auto& st : engine.status()) a.result.reports.push_back(st.report);
  return a;
}

void renderToPng(Gpu& gpu, const surface::Mesh& mesh, const Camera& camera,
                 const std::filesystem::path& png) {
  gpu.renderer().upload(mesh.toSoup());
  render::RenderOptions opt;
  opt.parts.depth = false;
  opt.parts.triangleId = false;
  const render::Frame f = gpu.renderer().render(camera, opt);
  io::writePng(png, f.width, f.height, f.rgba);
}

void checkNotInput(const std::filesystem::path& out, const std::vector<std::filesystem::path>& inputs) {
  std::error_code ec;
  for (const auto& in : inputs)
    if (std::filesystem::exists(out, ec) && std::filesystem::equivalent(out, in, ec))
      throw Error(ErrorCode::InvalidArgument,
                  out.string() + ": refusing to overwrite an input file (" + in.string() + ")");
}

void printReports(const scene::Scene& s, const scene::RecomputeResult& r) {
  for (std::size_t i = 0; i < r.reports.size(); ++i) {
    const auto& rep = r.reports[i];
    std::cout << "placement " << i << " (" << s.placements[i].pattern << "): " << rep.patternLoops
              << " loops cut, region " << rep.regionFaces << " faces (k = " << rep.k
              << "), pattern area " << rep.patternArea;
    if (!rep.note.empty()) std::cout << "; " << rep.note;
    std::cout << "\n";
  }
}

void printReports(const Applied& a) {
  const auto& r = a.result;
  std::cout << "region distances: " << a.computePath << "\n";
  for (std::size_t i = 0; i < r.reports.size() && i < a.expanded.scene.placements.size(); ++i) {
    const auto& rep = r.reports[i];
    std::cout << a.expanded.name(i) << " (" << a.expanded.scene.placements[i].pattern << "): " << rep.patternLoops
              << " loops cut, region " << rep.regionFaces << " faces (k = " << rep.k
              << "), pattern area " << rep.patternArea;
    if (!rep.note.empty()) std::cout << "; " << rep.note;
    const auto& o = a.expanded.origin[i];
    if (o.partner && a.expanded.planes[o.placement]) std::cout << "; mirrored in " << a.expanded.planes[o.placement]->how;
    std::cout << "\n";
  }
}

}  // namespace jz::cli

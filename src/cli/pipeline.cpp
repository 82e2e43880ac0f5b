#include "cli/pipeline.h"

#include <atomic>
#include <cstdlib>
#include <iostream>
#include <string>

#include "core/error.h"
#include "io/png.h"
#include "render/anchor_resolver.h"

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

namespace {
std::atomic<std::uint32_t> gValidationMessages{0};
}

std::uint32_t validationMessagesSeen() { return gValidationMessages.load(); }

Gpu::~Gpu() {
  renderer_.reset();
  gValidationMessages += validationMessages();
}

render::MeshRenderer& Gpu::renderer() {
  if (!renderer_) renderer_ = std::make_unique<render::MeshRenderer>(context());
  return *renderer_;
}

Applied applyScene(Gpu& gpu, const surface::Mesh& base, const scene::Scene& s) {
  Applied a;
  bool needsGpu = false;
  for (const auto& p : s.placements) needsGpu |= p.anchor.pixel.has_value();
  if (needsGpu) {
    gpu.renderer().upload(base.toSoup());
    a.anchors = render::resolveAnchors(gpu.renderer(), base, s);
  } else {
    for (const auto& p : s.placements) a.anchors.push_back(*p.anchor.surface);
  }
  // recompute checks the anchors' faces and names the placement.
  a.result = scene::recompute(base, s, a.anchors);
  return a;
}

Applied applyNamingScene(Gpu& gpu, const surface::Mesh& base, const scene::Scene& s,
                         const std::filesystem::path& sceneFile) {
  try {
    return applyScene(gpu, base, s);
  } catch (const Error& e) {
    const std::string msg = e.what();
    if (msg.rfind(sceneFile.string(), 0) == 0) throw;
    throw Error(e.code(), sceneFile.string() + ": " + msg);
  }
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

}  // namespace jz::cli

#include "cli/pipeline.h"

#include <atomic>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <nlohmann/json.hpp>
#include <iostream>
#include <string>

#include "core/error.h"
#include "gpu/compute_policy.h"
#include "gpu/gpu_curve_distance.h"
#include "gpu/gpu_face_distance.h"
#include "io/png.h"
#include "render/anchor_resolver.h"
#include "render/stroke_resolver.h"
#include "scene/curve_resolution.h"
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
    auto perFace = std::make_shared<std::vector<double>>(mesh.faceCount(), std::numeric_limits<double>::infinity());
    for (std::size_t t = 0; t < faceOf.size() && t < d.size(); ++t) (*perFace)[std::size_t(faceOf[t])] = double(d[t]);
    return [perFace](surface::FaceId f) { return (*perFace)[std::size_t(f)]; };
  };
}

}  // namespace

bool usesPixels(const scene::Scene& s) {
  bool pixels = scene::hasPixelCurves(s);
  for (const auto& p : s.placements) pixels |= p.anchor.pixel.has_value();
  return pixels;
}

scene::ExpandedScene prepareScene(Gpu& gpu, const surface::Mesh& base, const scene::Scene& s, double* resolveMs) {
  const auto t0 = std::chrono::steady_clock::now();
  const bool needsGpu = usesPixels(s);
  std::vector<scene::SurfaceAnchor> anchors;
  if (needsGpu) {
    gpu.renderer().upload(base.toSoup());
    anchors = render::resolveAnchors(gpu.renderer(), base, s);
  } else {
    for (const auto& p : s.placements) anchors.push_back(*p.anchor.surface);
  }
  // Strokes (region curves and boundaries) become dense samples on the base mesh.
  scene::Scene resolved = s;
  render::resolveStrokes(needsGpu ? &gpu.renderer() : nullptr, base, resolved);
  if (resolveMs) *resolveMs = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  return scene::expandMirrors(resolved, base, anchors);
}

Applied applyScene(Gpu& gpu, const surface::Mesh& base, const scene::Scene& s, ComputeChoice compute,
                   bool keepGoing) {
  Applied a;
  a.expanded = prepareScene(gpu, base, s, &a.anchorMs);
  a.anchors = a.expanded.anchors;
  scene::EngineOptions options;
  options.keepGoing = keepGoing;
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
    options.curveDistanceField = gpuCurveDistanceField(gpu.context(), a.curveKernelRuns);
    a.computePath = "gpu";
  }
  scene::Engine engine(base, options);
  try {
    // The engine checks the anchors' faces and names the (expanded) placement.
    const scene::UpdateStats st = engine.update(a.expanded.scene, a.anchors);
    a.cutMs = st.ms;
  } catch (const Error& e) {
    throw a.expanded.rename(e);
  }
  a.result.mesh = engine.exportMesh();
  a.result.faceSource = engine.exportFaceSource();
  a.status = engine.status();
  for (auto& st : a.status)
    if (!st.cut) st.error = a.expanded.rename(Error(st.errorCode, st.error)).what();
  for (const auto& p : a.status) a.result.reports.push_back(p.report);
  return a;
}

Applied applyNamingScene(Gpu& gpu, const surface::Mesh& base, const scene::Scene& s,
                         const std::filesystem::path& sceneFile, ComputeChoice compute, bool keepGoing) {
  try {
    return applyScene(gpu, base, s, compute, keepGoing);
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

void printTimings(const scene::Scene& s, const Applied& a, double loadMs, double writeMs) {
  std::printf("%-4s %-16s %8s %9s %9s %9s %9s %9s %9s %9s\n", "#", "pattern", "faces", "pattern",
              "region", "lscm", "fit", "cdt", "weld", "total");
  scene::StageTimes sum;
  for (std::size_t i = 0; i < a.status.size(); ++i) {
    const auto& t = a.status[i].times;
    std::printf("%-4zu %-16s %8zu %9.3f %9.3f %9.3f %9.3f %9.3f %9.3f %9.3f\n", i,
                s.placements[i].pattern.c_str(), a.status[i].report.regionFaces, t.pattern,
                t.region, t.lscm, t.fit, t.cdt, t.weld, t.total());
    sum.pattern += t.pattern, sum.region += t.region, sum.lscm += t.lscm;
    sum.fit += t.fit, sum.cdt += t.cdt, sum.weld += t.weld;
  }
  std::printf("%-4s %-16s %8s %9.3f %9.3f %9.3f %9.3f %9.3f %9.3f %9.3f  (ms)\n", "all", "", "",
              sum.pattern, sum.region, sum.lscm, sum.fit, sum.cdt, sum.weld, sum.total());
  std::printf("load %.3f ms, anchors %.3f ms, cut total %.3f ms, write %.3f ms\n", loadMs,
              a.anchorMs, a.cutMs, writeMs);
}

std::string timingsJson(const scene::Scene& s, const Applied& a, double loadMs, double writeMs) {
  nlohmann::json j;
  j["load_ms"] = loadMs;
  j["anchors_ms"] = a.anchorMs;
  j["placements"] = nlohmann::json::array();
  for (std::size_t i = 0; i < a.status.size(); ++i) {
    const auto& st = a.status[i];
    const auto& t = st.times;
    nlohmann::json p = {{"index", i},
                        {"pattern", s.placements[i].pattern},
                        {"cut", st.cut},
                        {"region_faces", st.report.regionFaces},
                        {"region_share", st.report.regionShare},
                        {"stages_ms",
                         {{"pattern", t.pattern},
                          {"region", t.region},
                          {"lscm", t.lscm},
                          {"fit", t.fit},
                          {"cdt", t.cdt},
                          {"weld", t.weld}}},
                        {"total_ms", t.total()}};
    if (!st.cut) {
      p["error"] = {{"code", std::string(toString(st.errorCode))}, {"message", st.error}};
      p["blocked_by"] = st.blockedBy;
    }
    j["placements"].push_back(std::move(p));
  }
  j["cut_total_ms"] = a.cutMs;
  j["write_ms"] = writeMs;
  return j.dump();
}

void printReports(const scene::Scene& s, const scene::RecomputeResult& r) {
  for (std::size_t i = 0; i < r.reports.size(); ++i) {
    const auto& rep = r.reports[i];
    std::cout << "placement " << i << " (" << s.placements[i].pattern << "): " << rep.patternLoops
              << " loops cut, region " << rep.regionFaces << " faces (k = " << rep.k
              << "), pattern area " << rep.patternArea;
    const auto old = std::cout.precision(3);  // chart figures (scene/chart_policy.h)
    std::cout << ", hole " << rep.areaRatio << " x pattern area, local scale " << rep.minScale
              << ".." << rep.maxScale << ", reach " << rep.reach << " R, chart "
              << rep.chartMethod;
    std::cout.precision(old);
    if (!rep.note.empty()) std::cout << "; " << rep.note;
    std::cout << "\n";
  }
}

void printReports(const Applied& a) {
  const auto& r = a.result;
  std::cout << "region distances: " << a.computePath;
  if (a.curveKernelRuns > 0) std::cout << " (strip curves: " << a.curveKernelRuns << " curve-distance kernel runs)";
  std::cout << "\n";
  for (std::size_t i = 0; i < r.reports.size() && i < a.expanded.scene.placements.size(); ++i) {
    const auto& rep = r.reports[i];
    if (i < a.status.size() && !a.status[i].cut) {  // --keep-going: the message is on stderr
      std::cout << a.expanded.name(i) << " (" << a.expanded.scene.placements[i].pattern << "): not cut\n";
      continue;
    }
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

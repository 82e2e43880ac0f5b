#include "cli/pipeline.h"

#include <cstdio>
#include <nlohmann/json.hpp>
#include <iostream>
#include <string>

#include "core/error.h"
#include "io/png.h"

namespace jz::cli {

apply::ComputeChoice parseComputeChoice(const std::string& s) {
  if (s == "auto") return apply::ComputeChoice::Auto;
  if (s == "cpu") return apply::ComputeChoice::Cpu;
  if (s == "gpu") return apply::ComputeChoice::Gpu;
  throw Error(ErrorCode::InvalidArgument, "--compute: expected cpu, gpu or auto, got '" + s + "'");
}

void renderToPng(render::LazyGpu& gpu, const surface::Mesh& mesh, const Camera& camera,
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

void printTimings(const scene::Scene& s, const scene::AppliedScene& a, double loadMs, double writeMs) {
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

std::string timingsJson(const scene::Scene& s, const scene::AppliedScene& a, double loadMs, double writeMs) {
  nlohmann::json j;
  j["load_ms"] = loadMs;
  j["anchors_ms"] = a.anchorMs;
  j["placements"] = nlohmann::json::array();
  for (std::size_t i = 0; i < a.status.size(); ++i) {
    const auto& st = a.status[i];
    const auto& t = st.times;
    nlohmann::json p = {{"index", i},
                        {"placement", a.expanded.origin[i].placement},  // in the scene file
                        {"partner", a.expanded.origin[i].partner},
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
    if (st.cut) {  // the chart's figures (scene/chart_policy.h)
      p["hole_ratio"] = st.report.areaRatio;
      p["local_scale"] = {st.report.minScale, st.report.maxScale};
      p["reach"] = st.report.reach;
      p["chart"] = st.report.chartMethod;
      if (!st.report.warnings.empty()) p["warnings"] = st.report.warnings;
    }
    if (!st.cut) {
      p["error"] = {{"code", std::string(toString(st.errorCode()))}, {"message", st.error()}};
      p["blocked_by"] = st.blockedBy;
    }
    j["placements"].push_back(std::move(p));
  }
  // Document placements left out (--keep-going): their anchor or curve is not on the model.
  j["left_out"] = nlohmann::json::array();
  for (std::size_t i = 0; i < a.unresolved.size(); ++i)
    if (!a.unresolved[i].empty()) j["left_out"].push_back({{"placement", i}, {"message", a.unresolved[i]}});
  j["cut_total_ms"] = a.cutMs;
  j["write_ms"] = writeMs;
  return j.dump();
}

void printReports(const scene::AppliedScene& a) {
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
    const scene::RegionSpec& region = a.expanded.scene.placements[i].region;
    std::cout << a.expanded.name(i) << " (" << a.expanded.scene.placements[i].pattern << "): " << rep.patternLoops
              << (rep.patternLoops == 1 ? " loop" : " loops") << " cut, region " << rep.regionFaces << " faces (";
    // What the region is: a circle's factor, a strip's width, or the drawn boundary.
    if (region.mode == scene::RegionMode::Strip)
      std::cout << "strip " << rep.k * region.width << " wide";
    else if (region.mode == scene::RegionMode::Boundary)
      std::cout << "inside the drawn boundary";
    else
      std::cout << "k = " << rep.k;
    std::cout << "), pattern area " << rep.patternArea;
    const auto old = std::cout.precision(3);  // the chart's figures (scene/chart_policy.h)
    std::cout << ", hole " << rep.areaRatio << " x pattern area, local scale " << rep.minScale << ".." << rep.maxScale;
    if (region.mode == scene::RegionMode::Circle) std::cout << ", reach " << rep.reach << " R";  // a drawn region's pattern follows it
    std::cout << ", chart " << rep.chartMethod;
    std::cout.precision(old);
    if (!rep.note.empty()) std::cout << "; " << rep.note;
    const auto& o = a.expanded.origin[i];
    if (o.partner && a.expanded.planes[o.placement]) std::cout << "; mirrored in " << a.expanded.planes[o.placement]->how;
    std::cout << "\n";
  }
}

}  // namespace jz::cli

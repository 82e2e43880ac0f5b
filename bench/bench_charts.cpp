// Chart quality over random placements: on the closed meshes of tests/data and of the folder
// JZ_SHARED_MESHES names (or --meshes=DIR), random anchors (area-weighted), rotations, patterns and
// scales of 1-10% of the bounding-box diagonal, with a fixed seed. Every placement is prepared
// twice in the same run: "before" = LSCM of the grown region only (scene::PlaceOptions::
// lscmOnlyCharts, the baseline) and "after" = scene/chart_policy.h; then
// cut (trim::cutPattern) so the table shows the real removed 3D area, not the prediction.
// Prints, per mesh and in total: refusals, percentiles of hole area / pattern area, the share
// within [0.67, 1.5], the farthest reach; then Google Benchmark times one chart choice. Exits 1
// when the targets over all placements (refusals <= 3%, >= 99% of the cuts in the band) are
// missed.
//   build/bench/bench_charts [--placements=N] [--meshes=DIR] [--verbose] [benchmark flags]
#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <map>
#include <random>
#include <string>
#include <vector>

#include "core/error.h"
#include "core/timing.h"
#include "io/mesh_io.h"
#include "pattern/pattern_registry.h"
#include "scene/place_pattern.h"
#include "surface/region.h"
#include "surface/topology.h"
#include "trim/cut_pattern.h"

namespace {

using namespace jz;

struct Outcome {
  bool refused = false;
  std::string why;
  double ratio = 0;      // removed 3D area / pattern area (from the cut)
  double predicted = 0;  // the chart's figure (PlaceReport::areaRatio)
  double reach = 0;      // PlaceReport::reach
  std::string method;
  std::string message;  // the refusal in full, or the report's note
  double minScale = 0, maxScale = 0;
  double radius = 0;  // the pattern's radius (PlaceReport::patternRadius)
  double ms = 0;
};

struct Sample {
  surface::FaceId face;
  Vec3 bary;
  scene::Placement placement;
};

struct Tally {
  std::size_t n = 0, refused = 0;
  std::vector<double> ratios;
  double maxReach = 0, maxPredictionError = 0, ms = 0;
  std::map<std::string, std::size_t> methods, reasons;
  void add(const Outcome& o) {
    ++n;
    ms += o.ms;
    if (o.refused) {
      ++refused;
      ++reasons[o.why];
      return;
    }
    ratios.push_back(o.ratio);
    maxReach = std::max(maxReach, o.reach);
    if (o.ratio > 0) maxPredictionError = std::max(maxPredictionError, std::abs(o.predicted / o.ratio - 1));
    ++methods[o.method];
  }
};

double percentile(std::vector<double> v, double q) {
  if (v.empty()) return std::nan("");
  std::sort(v.begin(), v.end());
  const double pos = q * double(v.size() - 1);
  const std::size_t i = std::size_t(pos);
  const double f = pos - double(i);
  return i + 1 < v.size() ? v[i] * (1 - f) + v[i + 1] * f : v[i];
}

std::string shortReason(const std::string& msg) {
  for (const char* key : {"folds over", "overlaps itself", "wraps around itself", "not a disk",
                          "larger than the model", "covers a whole closed part", "the cut would remove",
                          "border", "outside"})
    if (msg.find(key) != std::string::npos) return key;
  return msg.substr(0, 60);
}

Outcome run(const surface::Mesh& mesh, const Sample& s, bool before) {
  Outcome o;
  scene::PlaceOptions opt;
  opt.lscmOnlyCharts = before;
  const auto t0 = Clock::now();
  try {
    const scene::PlaceResult r = scene::placePattern(mesh, s.placement, {s.face, s.bary}, opt);
    o.ratio = r.cut.removedArea / r.report.patternArea;
    o.predicted = r.report.areaRatio;
    o.reach = r.report.reach;
    o.method = r.report.chartMethod;
    o.message = r.report.note;
    o.minScale = r.report.minScale;
    o.radius = r.report.patternRadius;
    o.maxScale = r.report.maxScale;
  } catch (const Error& e) {
    o.refused = true;
    o.why = shortReason(e.what());
    o.message = e.what();
  }
  o.ms = msSince(t0);
  return o;
}

std::vector<Sample> samples(const surface::Mesh& mesh, std::size_t count, std::uint32_t seed) {
  std::mt19937 rng(seed);
  auto uniform = [&] { return double(rng()) / 4294967296.0; };
  std::vector<double> cumulative(mesh.faceCount());
  double total = 0;
  for (std::size_t f = 0; f < mesh.faceCount(); ++f) cumulative[f] = total += mesh.faceArea(surface::FaceId(f));
  std::vector<std::string> patterns;
  for (const auto& info : pattern::allPatterns())
    if (info.points != pattern::PointsUse::Stroke && !info.needsRegion) patterns.push_back(info.id);
  const double diag = mesh.bounds().diagonal();
  std::vector<Sample> out;
  while (out.size() < count) {
    Sample s;
    const double pick = uniform() * total;
    s.face = surface::FaceId(std::lower_bound(cumulative.begin(), cumulative.end(), pick) - cumulative.begin());
    s.face = std::min<surface::FaceId>(s.face, surface::FaceId(mesh.faceCount() - 1));
    if (!(mesh.faceArea(s.face) > 0)) continue;
    double a = uniform(), b = uniform();
    if (a + b > 1) a = 1 - a, b = 1 - b;
    s.bary = Vec3(1 - a - b, a, b);
    s.placement.pattern = patterns[rng() % patterns.size()];
    s.placement.scale = (0.01 + 0.09 * uniform()) * diag;
    s.placement.rotationDeg = 360 * uniform();
    out.push_back(s);
  }
  return out;
}

void printRow(const char* name, const char* when, const Tally& t) {
  const std::size_t cut = t.ratios.size();
  std::size_t inside = 0;
  for (double r : t.ratios) inside += r >= 0.67 && r <= 1.5;
  std::printf("%-22s %-6s %5zu %5zu %6.1f%% | %6.3f %6.3f %6.3f %6.3f %6.3f %6.3f %6.3f | %6.1f%% | %5.2f | %5.1f%% | %7.1f\n",
              name, when, t.n, t.refused, t.n ? 100.0 * double(t.refused) / double(t.n) : 0.0,
              cut ? *std::min_element(t.ratios.begin(), t.ratios.end()) : std::nan(""),
              percentile(t.ratios, 0.01), percentile(t.ratios, 0.05), percentile(t.ratios, 0.5),
              percentile(t.ratios, 0.95), percentile(t.ratios, 0.99),
              cut ? *std::max_element(t.ratios.begin(), t.ratios.end()) : std::nan(""),
              cut ? 100.0 * double(inside) / double(cut) : 0.0, t.maxReach,
              100.0 * t.maxPredictionError, t.n ? t.ms / double(t.n) : 0.0);
}

bool verbose = false;  // --verbose: every refusal and every cut outside [0.67, 1.5], in full

// The chart policy's targets over every placement of the run ("after"): refusals <= 3% and the hole
// within [0.67, 1.5] of the pattern's area in >= 99% of the cuts. Returns whether both hold.
bool targetsMet(const Tally& t) {
  std::size_t inside = 0;
  for (double r : t.ratios) inside += r >= 0.67 && r <= 1.5;
  const bool refusals = t.refused * 100 <= 3 * t.n;
  const bool band = inside * 100 >= 99 * t.ratios.size();
  std::printf("targets (after): refusals %zu of %zu <= 3%%: %s; in band %zu of %zu >= 99%%: %s\n", t.refused, t.n,
              refusals ? "met" : "MISSED", inside, t.ratios.size(), band ? "met" : "MISSED");
  return refusals && band && t.n > 0;
}

bool qualityTable(std::size_t perMesh, const std::filesystem::path& extraDir) {
  std::vector<std::filesystem::path> files;
  for (const char* n : {"cgal_cow.obj", "cgal_pig.obj", "cgal_head.obj", "npm_bunny.obj",
                        "cgal_blobby_3cc.obj", "cgal_elephant-with-holes.obj"})
    files.push_back(std::filesystem::path(JZ_TEST_DATA) / n);
  std::filesystem::path shared = extraDir.empty() ? std::filesystem::path(JZ_SHARED_MESHES) : extraDir;
  for (const char* n : {"cgal_bull.obj", "cgal_bunny00.obj", "cgal_camel.obj", "cgal_elephant.obj",
                        "cgal_lion-head.obj", "npm_teapot.obj"}) {
    std::error_code ec;
    if (std::filesystem::is_regular_file(shared / n, ec)) files.push_back(shared / n);
    else std::printf("(%s not found under %s: skipped)\n", n, shared.string().c_str());
  }
  std::printf("chart quality: %zu random placements per mesh, seed 20261215; ratio = removed 3D area / pattern area\n", perMesh);
  std::printf("%-22s %-6s %5s %5s %7s | %6s %6s %6s %6s %6s %6s %6s | %7s | %5s | %6s | %7s\n", "mesh",
              "charts", "n", "refus", "rate", "min", "p1", "p5", "p50", "p95", "p99", "max",
              "in.67-1.5", "reach", "pred.err", "ms/plc");
  Tally allBefore, allAfter;
  std::map<std::string, std::size_t> methods, reasonsAfter, reasonsBefore;
  for (const auto& path : files) {
    const std::string name = path.filename().string();
    surface::Mesh mesh;
    try {
      mesh = io::readMesh(path);
    } catch (const Error& e) {
      std::printf("%-22s skipped: %s\n", name.c_str(), e.what());
      continue;
    }
    const surface::TopologyReport topo = surface::analyzeTopology(mesh);
    if (topo.boundaryLoops > 0 || !topo.isManifold()) {
      std::printf("%-22s skipped: not closed and manifold (%zu border loops, %zu non-manifold edges)\n",
                  name.c_str(), topo.boundaryLoops, topo.nonManifoldEdges);
      continue;
    }
    Tally before, after;
    const double diag = mesh.bounds().diagonal();
    std::size_t index = 0;
    for (const Sample& s : samples(mesh, perMesh, 20261215u)) {
      const Outcome b = run(mesh, s, true), a = run(mesh, s, false);
      if (verbose && (a.refused || a.ratio < 0.67 || a.ratio > 1.5)) {
        // How much surface there is near the anchor at all: faces within the pattern's radius
        // (Euclidean, whole faces) against the pattern's area (1.25 R: what the guarantee allows).
        double room = 0;
        if (!a.refused) {
          const Vec3 c = mesh.pointAt(s.face, s.bary);
          for (surface::FaceId f : surface::growCircularRegion(mesh, s.face, c, 1.25 * a.radius).faces)
            room += mesh.faceArea(f);
          room /= kPi * a.radius * a.radius;
        }
        std::printf("  surface within 1.25 R / pi R^2 = %.2f;", room);
        std::printf(" [bary %.17g %.17g %.17g, rotation %.17g deg, scale %.17g]", s.bary.x, s.bary.y, s.bary.z,
                    s.placement.rotationDeg, s.placement.scale);
        std::printf("  %s #%zu %s scale %.3f diag (radius %.3f before), face %d: before %s %.3f; after %s %.3f (scale %.3f..%.3f): %s\n",
                    name.c_str(), index, s.placement.pattern.c_str(), s.placement.scale / diag, b.radius / diag, s.face,
                    b.refused ? "refused" : b.method.c_str(), b.ratio, a.refused ? "refused" : a.method.c_str(),
                    a.ratio, a.minScale, a.maxScale, a.message.c_str());
      }
      ++index;
      before.add(b);
      after.add(a);
      allBefore.add(b);
      allAfter.add(a);
      if (a.refused) ++reasonsAfter[a.why];
      if (b.refused) ++reasonsBefore[b.why];
      if (!a.refused) ++methods[a.method];
    }
    printRow(name.c_str(), "before", before);
    printRow(name.c_str(), "after", after);
  }
  printRow("ALL", "before", allBefore);
  printRow("ALL", "after", allAfter);
  std::printf("after: charts chosen:");
  for (const auto& [m, c] : methods) std::printf(" %s %zu;", m.c_str(), c);
  std::printf("\nbefore: refusals:");
  for (const auto& [m, c] : reasonsBefore) std::printf(" %s %zu;", m.c_str(), c);
  std::printf("\nafter: refusals:");
  for (const auto& [m, c] : reasonsAfter) std::printf(" %s %zu;", m.c_str(), c);
  std::printf("\n(reach = farthest hole point from the anchor in pattern radii; pred.err = largest |predicted/actual - 1| of the hole area)\n");
  const bool met = targetsMet(allAfter);
  std::printf("\n");
  std::fflush(stdout);
  return met;
}

// One chart choice on the cow at a fixed placement, before and after.
void BM_PrepareCow(benchmark::State& state) {
  static const surface::Mesh mesh = io::readMesh(std::filesystem::path(JZ_TEST_DATA) / "cgal_cow.obj");
  static const std::vector<Sample> s = samples(mesh, 8, 7u);
  scene::PlaceOptions opt;
  opt.lscmOnlyCharts = state.range(0) == 0;
  for (auto _ : state)
    for (const Sample& x : s) {
      try {
        benchmark::DoNotOptimize(scene::preparePlacement(mesh, x.placement, {x.face, x.bary}, opt));
      } catch (const Error&) {
      }
    }
  state.SetLabel(opt.lscmOnlyCharts ? "before (LSCM only), 8 placements" : "after (policy), 8 placements");
}
BENCHMARK(BM_PrepareCow)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);

}  // namespace

int main(int argc, char** argv) {
  std::size_t perMesh = 40;
  std::filesystem::path meshes;
  std::vector<char*> rest{argv[0]};
  for (int i = 1; i < argc; ++i) {
    if (std::strncmp(argv[i], "--placements=", 13) == 0) perMesh = std::stoul(argv[i] + 13);
    else if (std::strncmp(argv[i], "--meshes=", 9) == 0) meshes = argv[i] + 9;
    else if (std::strcmp(argv[i], "--verbose") == 0) verbose = true;
    else rest.push_back(argv[i]);
  }
  const bool met = qualityTable(perMesh, meshes);
  int n = int(rest.size());
  benchmark::Initialize(&n, rest.data());
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return met ? 0 : 1;  // a missed target fails the run (and a CI step that runs it)
}

// Placement + cut on small meshes through scene::Engine: random patterns (any parameters, in
// and out of range), scale, rotation, anchor, region factor and distance, mirrored or not, on
// a few small meshes (closed, open, degenerate, with defects). Two documents in a row, so the
// engine's incremental path (undo, re-cut of neighbours) runs too. Any user-class jz::Error
// is fine; a bug-class error, an assertion, a crash, UB or a leak is a finding. After a
// successful update the live mesh must still be a valid triangle mesh, and every cut the one
// asked for: with the manufacturability check on (params.check 2, the default) no piece of
// paper comes loose (as many components as the base), each cut adds its pattern's loops and
// nothing else, and each hole keeps the guarantee (0.67..1.5 of the pattern's area; a circle's
// within 1.25 pattern radii of its anchor).
#include <fuzzer/FuzzedDataProvider.h>

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <vector>

#include "core/error.h"
#include "core/log.h"
#include "io/mesh_io.h"
#include "pattern/pattern_registry.h"
#include "scene/engine.h"
#include "surface/primitives.h"
#include "surface/topology.h"

using namespace jz;

namespace {

const std::vector<surface::Mesh>& meshes() {
  static const std::vector<surface::Mesh> all = [] {
    std::vector<surface::Mesh> m;
    const std::string data = JZ_TEST_DATA;
    for (const char* f : {"cgal_pig.obj", "cgal_degtri_sliding.obj", "defect_fin.obj", "defect_faces.obj"})
      m.push_back(io::readMesh(data + "/" + f));
    m.push_back(surface::makeIcosphere(2));
    m.push_back(surface::makeGrid(6, 1.0, 0.2));
    return m;
  }();
  return all;
}

scene::Placement randomPlacement(FuzzedDataProvider& fdp, double diag) {
  const auto& all = pattern::allPatterns();
  const auto& info = all[fdp.ConsumeIntegralInRange<std::size_t>(0, all.size() - 1)];
  scene::Placement p;
  p.pattern = info.id;
  for (const auto& spec : info.params) {
    if (!fdp.ConsumeBool()) continue;
    double v = spec.minValue + fdp.ConsumeProbability<double>() * (spec.maxValue - spec.minValue);
    if (spec.integer) v = std::round(v);
    if (fdp.ConsumeIntegralInRange<int>(0, 63) == 0) v = fdp.ConsumeFloatingPoint<double>();
    p.params[spec.name] = v;
  }
  // Points where the pattern takes them (3 times in 4: free-line and crescent-bars have a
  // default line without), rarely where it does not: a jittered circle, which is an outline
  // for crescent-region and a bending line for the others.
  if (info.needsRegion || fdp.ConsumeIntegralInRange<int>(0, 31) < (info.takesPoints() ? 24 : 1)) {
    const int n = fdp.ConsumeIntegralInRange<int>(info.needsRegion ? 3 : 2, 10);
    const double r = fdp.ConsumeFloatingPointInRange<double>(0.05, 1.5);
    const double arc = info.needsRegion ? 2 * 3.141592653589793 : fdp.ConsumeFloatingPointInRange<double>(0.2, 4);
    for (int i = 0; i < n; ++i) {
      const double a = arc * i / n;
      const double jr = r * (1 + fdp.ConsumeFloatingPointInRange<double>(-0.3, 0.3));
      p.points.push_back({jr * std::cos(a), jr * std::sin(a)});
    }
  }
  // Scale: mostly 1e-4 .. 0.5 of the diagonal (log-uniform), sometimes anything.
  p.scale = diag * std::pow(10.0, fdp.ConsumeFloatingPointInRange<double>(-4, std::log10(0.5)));
  if (fdp.ConsumeIntegralInRange<int>(0, 31) == 0) p.scale = fdp.ConsumeFloatingPoint<double>();
  p.rotationDeg = fdp.ConsumeFloatingPointInRange<double>(-720, 720);
  p.region.k = fdp.ConsumeFloatingPointInRange<double>(1, 4);
  if (fdp.ConsumeIntegralInRange<int>(0, 31) == 0) p.region.k = fdp.ConsumeFloatingPoint<double>();
  switch (fdp.ConsumeIntegralInRange<int>(0, 2)) {
    case 0: break;
    case 1: p.region.distance = scene::RegionDistance::Euclidean; break;
    case 2: p.region.distance = scene::RegionDistance::Geodesic; break;
  }
  p.mirrored = fdp.ConsumeBool();
  return p;
}

scene::SurfaceAnchor randomAnchor(FuzzedDataProvider& fdp, const surface::Mesh& m) {
  scene::SurfaceAnchor a;
  a.face = fdp.ConsumeIntegralInRange<surface::FaceId>(0, surface::FaceId(m.faceCount() - 1));
  Vec3 b(fdp.ConsumeProbability<double>(), fdp.ConsumeProbability<double>(), fdp.ConsumeProbability<double>());
  const double s = b.x + b.y + b.z;
  a.bary = s > 0 ? b / s : Vec3(1.0 / 3.0);
  return a;
}

// JZ_FUZZ_VERBOSE=1: say what each input did (to see that seeds reach the cut).
bool verbose() {
  static const bool v = std::getenv("JZ_FUZZ_VERBOSE") != nullptr;
  return v;
}

void checkLive(const scene::Engine& engine) {
  const surface::Mesh out = engine.exportMesh();
  const std::size_t nv = out.vertexCount();
  for (surface::FaceId f = 0; f < surface::FaceId(out.faceCount()); ++f)
    for (surface::VertexId v : out.faceVertices(f))
      if (v < 0 || std::size_t(v) >= nv) std::abort();
  for (surface::VertexId v = 0; v < surface::VertexId(nv); ++v) {
    const Vec3 p = out.position(v);
    if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z)) std::abort();
  }
}

// The properties of a successful update (see the top): a finding aborts.
void checkCuts(const scene::Engine& engine, const scene::Scene& doc, const surface::TopologyReport& base) {
  bool checked = true;  // every placement under the full check: no loose paper allowed
  std::size_t loops = base.boundaryLoops;
  for (std::size_t i = 0; i < doc.placements.size(); ++i) {
    const scene::PlacementStatus& st = engine.status()[i];
    const auto c = doc.placements[i].params.find("check");
    if (c != doc.placements[i].params.end() && std::round(c->second) != 2) checked = false;
    if (!st.cut) continue;
    loops += st.report.patternLoops;
    const scene::PlaceReport& r = st.report;
    if (!(r.areaRatio >= 0.67 - 1e-9 && r.areaRatio <= 1.5 + 1e-9)) {
      std::fprintf(stderr, "placement %zu: hole %.17g x the pattern's area\n", i, r.areaRatio);
      std::abort();
    }
    if (doc.placements[i].region.mode == scene::RegionMode::Circle && !(r.reach <= 1.25 + 1e-9)) {
      std::fprintf(stderr, "placement %zu: reach %.17g pattern radii\n", i, r.reach);
      std::abort();
    }
  }
  const surface::TopologyReport out = surface::analyzeTopology(engine.exportMesh());
  if (out.boundaryLoops != loops || (checked && out.components != base.components)) {
    std::fprintf(stderr, "%zu boundary loops (expected %zu), %zu components (base %zu)\n", out.boundaryLoops, loops,
                 out.components, base.components);
    std::abort();
  }
}

}  // namespace

// Warnings (bridges below the minimum width, ...) are expected here; printing them is slow.
extern "C" int LLVMFuzzerInitialize(int*, char***) {
  jz::log::setLevel(jz::log::Level::Off);
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  FuzzedDataProvider fdp(data, size);
  const auto& all = meshes();
  const surface::Mesh& base = all[fdp.ConsumeIntegralInRange<std::size_t>(0, all.size() - 1)];
  const double diag = base.bounds().diagonal();
  if (verbose()) std::fprintf(stderr, "mesh %td (%zu faces)\n", &base - all.data(), base.faceCount());
  scene::EngineOptions options;
  options.keepGoing = fdp.ConsumeBool();
  scene::Engine engine(base, options);
  const surface::TopologyReport baseTopology = surface::analyzeTopology(base);
  scene::Scene doc;
  std::vector<scene::SurfaceAnchor> anchors;
  for (int round = 0; round < 2 && fdp.remaining_bytes() > 0; ++round) {
    const scene::Scene before = doc;
    const std::vector<scene::SurfaceAnchor> beforeAnchors = anchors;
    // Round 0: one or two placements. Round 1: an edit (add one, or change the first).
    const int add = round == 0 ? fdp.ConsumeIntegralInRange<int>(1, 2) : 1;
    for (int i = 0; i < add; ++i) {
      if (round == 1 && !doc.placements.empty() && fdp.ConsumeBool()) {
        doc.placements[0] = randomPlacement(fdp, diag);
        anchors[0] = randomAnchor(fdp, base);
      } else {
        doc.placements.push_back(randomPlacement(fdp, diag));
        anchors.push_back(randomAnchor(fdp, base));
      }
    }
    if (verbose())
      for (std::size_t i = 0; i < doc.placements.size(); ++i) {
        const scene::Placement& p = doc.placements[i];
        std::fprintf(stderr, "round %d: placement %zu: %s scale %.17g rotation %.17g k %.17g %s%s, %zu points, face %d bary (%.17g, %.17g, %.17g)\n",
                     round, i, p.pattern.c_str(), p.scale, p.rotationDeg, p.region.k, std::string(scene::toString(p.region.distance)).c_str(),
                     p.mirrored ? " mirrored" : "", p.points.size(), int(anchors[i].face), anchors[i].bary.x,
                     anchors[i].bary.y, anchors[i].bary.z);
        for (const auto& [name, v] : p.params) std::fprintf(stderr, "  %s = %.17g\n", name.c_str(), v);
      }
    try {
      engine.update(doc, anchors);
      checkLive(engine);
      checkCuts(engine, doc, baseTopology);
      if (verbose())
        for (std::size_t i = 0; i < engine.status().size(); ++i)
          std::fprintf(stderr, "round %d: placement %zu (%s, scale %g): %s\n", round, i,
                       doc.placements[i].pattern.c_str(), doc.placements[i].scale,
                       engine.status()[i].cut ? "cut" : engine.status()[i].error().c_str());
    } catch (const Error& e) {
      if (verbose()) std::fprintf(stderr, "round %d: %s\n", round, e.what());
      if (!e.isUserError()) std::abort();
      doc = before;  // strict mode left the engine at the last document
      anchors = beforeAnchors;
    }
  }
  return 0;
}

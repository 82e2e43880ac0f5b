// CPU pipeline stages of one placement (paper §4.1, §5.1, §5.3) on meshes of about 10k, 100k
// and 1M faces: icospheres (always) and real meshes from JZ_SHARED_MESHES when present.
// The eye is sized to a fixed fraction of the model, so finer meshes give larger regions;
// each benchmark reports the region's face count as a counter.
//   region   circular region growth (CPU distances) + hole filling + topology check
//   lscm     LSCM chart of that region (Eigen SimplicialLDLT) + normalization
//   cut      CDT of chart + pattern, mapping back, stitching in place (trim::cutPatternInPlace)
//   place    the whole placement (pattern build, region, LSCM, fit check, cut)
#include <benchmark/benchmark.h>

#include <map>
#include <memory>

#include "bench_meshes.h"
#include "io/mesh_io.h"
#include "mesh_checks.h"
#include "param/chart_frame.h"
#include "param/lscm.h"
#include "pattern/pattern_registry.h"
#include "scene/place_pattern.h"
#include "scene/recompute.h"
#include "surface/primitives.h"
#include "surface/region.h"
#include "surface/triangle_geometry.h"
#include "trim/cut_pattern.h"

namespace {

using namespace jz;

struct Case {
  surface::Mesh mesh;
  surface::FaceId seed = 0;
  Vec3 centre{0};
  scene::Placement placement;
  double radius = 0;
  surface::Region region;
  param::Chart chart;
  geom2::PolygonSet pattern;
};

// The face whose centroid is nearest the +z extreme of the bounding box centre line.
surface::FaceId frontFace(const surface::Mesh& m) {
  const Box3 b = m.bounds();
  return test::nearestFace(m, Vec3(b.center().x, b.center().y, b.hi.z));
}

Case& getCase(const std::string& name) {
  static std::map<std::string, std::unique_ptr<Case>> cache;
  auto& c = cache[name];
  if (c) return *c;
  c = std::make_unique<Case>();
  if (name.rfind("sphere", 0) == 0) {
    c->mesh = surface::makeIcosphere(std::stoi(name.substr(6)));
  } else {
    const auto path = bench::sharedMesh(name);
    if (!path) return *c;
    c->mesh = io::readMesh(*path);
  }
  c->seed = frontFace(c->mesh);
  const auto p = c->mesh.facePositions(c->seed);
  c->centre = (p[0] + p[1] + p[2]) / 3.0;
  c->placement.pattern = "eye1";
  c->placement.scale = 0.1 * c->mesh.bounds().diagonal();
  pattern::PatternInput in;
  in.scale = c->placement.scale;
  in.tolerance = scene::kPatternTolerance;  // as a placement gives them (pattern units)
  in.minFeature = scene::kPatternMinFeature;
  c->pattern = geom2::transformed(pattern::buildPattern("eye1", in), c->placement.scale, 0, Vec2(0));
  c->radius = 1.5 * geom2::radiusAboutOrigin(c->pattern);
  c->region = surface::growCircularRegion(c->mesh, c->seed, c->centre, c->radius);
  c->chart = param::computeLscm(c->mesh, c->region.faces);
  param::normalizeChart(c->mesh, c->chart, {0, Vec3(1.0 / 3)}, {});
  return *c;
}

bool ready(benchmark::State& state, Case& c) {
  if (c.mesh.faceCount() == 0) {
    state.SkipWithError("mesh not available (../shared/meshes missing)");
    return false;
  }
  state.counters["mesh_faces"] = double(c.mesh.faceCount());
  state.counters["region_faces"] = double(c.region.faces.size());
  return true;
}

void BM_Region(benchmark::State& state, const std::string& name) {
  Case& c = getCase(name);
  if (!ready(state, c)) return;
  for (auto _ : state) {
    surface::Region r = surface::growCircularRegion(c.mesh, c.seed, c.centre, c.radius);
    surface::fillRegionHoles(c.mesh, r, r.faces.size() / 8);
    benchmark::DoNotOptimize(surface::regionTopology(c.mesh, r).isDisk());
  }
}

void BM_Lscm(benchmark::State& state, const std::string& name) {
  Case& c = getCase(name);
  if (!ready(state, c)) return;
  for (auto _ : state) {
    param::Chart chart = param::computeLscm(c.mesh, c.region.faces);
    param::normalizeChart(c.mesh, chart, {0, Vec3(1.0 / 3)}, {});
    benchmark::DoNotOptimize(chart.uv.data());
  }
}

void BM_Cut(benchmark::State& state, const std::string& name) {
  Case& c = getCase(name);
  if (!ready(state, c)) return;
  // In place on a working copy, as scene::recompute does; making (and dropping) the copy is
  // not timed.
  surface::Mesh work;
  for (auto _ : state) {
    state.PauseTiming();
    work = scene::editableCopy(c.mesh);  // as scene::recompute does
    state.ResumeTiming();
    const trim::CutStats r = trim::cutPatternInPlace(work, c.chart, c.pattern, {}, nullptr);
    benchmark::DoNotOptimize(r.removedArea);
  }
}

void BM_Place(benchmark::State& state, const std::string& name) {
  Case& c = getCase(name);
  if (!ready(state, c)) return;
  surface::Mesh work;
  for (auto _ : state) {
    state.PauseTiming();
    work = scene::editableCopy(c.mesh);
    state.ResumeTiming();
    benchmark::DoNotOptimize(scene::placePatternInPlace(work, c.placement, {c.seed, Vec3(1.0 / 3)}, {}, nullptr));
  }
}

// sphere5 = 20k faces, sphere6 = 82k, sphere8 = 1.3M; bull = 12k (examples), camel = 20k,
// refined elephant = 89k.
const std::vector<std::string> kCases = {"sphere5", "sphere6", "sphere8", "cgal_camel.obj",
                                         "cgal_refined_elephant.obj"};

int registerAll() {
  for (const auto& n : kCases) {
    benchmark::RegisterBenchmark(("region/" + n).c_str(), BM_Region, n)->Unit(benchmark::kMillisecond);
    benchmark::RegisterBenchmark(("lscm/" + n).c_str(), BM_Lscm, n)->Unit(benchmark::kMillisecond);
    benchmark::RegisterBenchmark(("cut/" + n).c_str(), BM_Cut, n)->Unit(benchmark::kMillisecond);
    benchmark::RegisterBenchmark(("place/" + n).c_str(), BM_Place, n)->Unit(benchmark::kMillisecond);
  }
  return 0;
}
const int kRegistered = registerAll();

}  // namespace

BENCHMARK_MAIN();

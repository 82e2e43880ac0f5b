// ARAP refinement of a fold-free chart (param/arap.h), the second half of the fold-free chart
// the chart policy computes for every region it tries (scene/chart_policy.cpp), on regions of
// about 5k faces of the 75k-face bunny (JZ_SHARED_MESHES), each started from Tutte's embedding
// (param/tutte.h, computed once outside the timing):
//   arap/bunny5k/N   refineArap on region N (three anchors spread over the bunny)
//   tutte/bunny5k/N  computeTutte of the same region, the other half of the chart, for scale
//   region_own/N, region_shared/N  the three factorizations of one region as the chart policy
//                    runs them (LSCM, Tutte, ARAP from Tutte's chart): each solver ordering its
//                    own unknowns, against param::chartVertexOrder computed once and given to
//                    all three (LscmOptions, TutteOptions, ArapOptions::vertexOrder)
// Counters: faces, rounds, halvings (line-search step halvings), energy after / before.
#include <benchmark/benchmark.h>

#include <cstdio>
#include <map>
#include <optional>
#include <string>

#include "bench_main.h"
#include "bench_scenes.h"
#include "param/arap.h"
#include "param/lscm.h"
#include "param/tutte.h"
#include "param/vertex_order.h"
#include "surface/region.h"
#include "mesh_checks.h"

namespace {

using namespace jz;

std::map<std::string, double> g_ms;

struct Region5k {
  std::vector<surface::FaceId> faces;
  param::Chart tutte;
};

// A disk of at least 5000 faces around the face nearest `towards`: circles grown by 10% in
// radius until they hold that many, small holes filled, skipped if not a disk.
const Region5k* region(int which, std::size_t atLeast = 5000) {
  static std::map<std::size_t, std::vector<std::optional<Region5k>>> cache;
  if (!cache.count(atLeast)) cache[atLeast] = [atLeast] {
    std::vector<std::optional<Region5k>> out;
    const surface::Mesh* m = bench::bunnyMesh();
    if (!m) return out;
    const Vec3 lo = m->bounds().lo, hi = m->bounds().hi;
    for (const Vec3 t : {Vec3(0.5, 1.0, 0.5), Vec3(0.0, 0.5, 0.5), Vec3(0.7, 0.2, 1.0)}) {
      const Vec3 towards = lo + t * (hi - lo);
      const surface::FaceId f = test::nearestFace(*m, towards);
      const auto p = m->facePositions(f);
      const Vec3 c = (p[0] + p[1] + p[2]) / 3.0;
      double r = 0.02 * m->bounds().diagonal();
      surface::Region reg;
      while ((reg = surface::growCircularRegion(*m, f, c, r)).faces.size() < atLeast) r *= 1.1;
      surface::fillRegionHoles(*m, reg, std::max<std::size_t>(8, reg.faces.size() / 8));
      if (!surface::regionTopology(*m, reg).isDisk()) {
        out.emplace_back();
        continue;
      }
      out.push_back(Region5k{reg.faces, param::computeTutte(*m, reg.faces)});
    }
    return out;
  }();
  const auto& all = cache[atLeast];
  return which < int(all.size()) && all[std::size_t(which)] ? &*all[std::size_t(which)] : nullptr;
}

void BM_Arap(benchmark::State& state) {
  const surface::Mesh* m = bench::bunnyMesh();
  const Region5k* r = region(int(state.range(0)), std::size_t(state.range(1)));
  if (!m || !r) return state.SkipWithError("cgal_bunny00.obj not available or the region is not a disk");
  param::ArapStats s;
  for (auto _ : state) {
    param::Chart c = r->tutte;
    s = param::refineArap(*m, c);
    benchmark::DoNotOptimize(c.uv.data());
  }
  state.counters["faces"] = double(r->faces.size());
  state.counters["rounds"] = s.rounds;
  state.counters["halvings"] = s.halvings;
  state.counters["energy_ratio"] = s.energy.back() / s.energy.front();
}

void BM_Tutte(benchmark::State& state) {
  const surface::Mesh* m = bench::bunnyMesh();
  const Region5k* r = region(int(state.range(0)), std::size_t(state.range(1)));
  if (!m || !r) return state.SkipWithError("cgal_bunny00.obj not available or the region is not a disk");
  for (auto _ : state) {
    param::Chart c = param::computeTutte(*m, r->faces);
    benchmark::DoNotOptimize(c.uv.data());
  }
  state.counters["faces"] = double(r->faces.size());
}

void BM_Region(benchmark::State& state, bool shared) {
  const surface::Mesh* m = bench::bunnyMesh();
  const Region5k* r = region(int(state.range(0)), std::size_t(state.range(1)));
  if (!m || !r) return state.SkipWithError("cgal_bunny00.obj not available or the region is not a disk");
  for (auto _ : state) {
    std::vector<int> order;
    if (shared) order = param::chartVertexOrder(param::Chart::fromFaces(*m, r->faces));
    const std::vector<int>* given = shared ? &order : nullptr;
    param::LscmOptions lo;
    lo.vertexOrder = given;
    param::Chart lscm = param::computeLscm(*m, r->faces, lo);
    param::TutteOptions to;
    to.vertexOrder = given;
    param::Chart c = param::computeTutte(*m, r->faces, to);
    param::ArapOptions ao;
    ao.vertexOrder = given;
    param::refineArap(*m, c, ao);
    benchmark::DoNotOptimize(lscm.uv.data());
    benchmark::DoNotOptimize(c.uv.data());
  }
  state.counters["faces"] = double(r->faces.size());
}

const int kRegistered = [] {
  for (const bool shared : {false, true}) {
    auto* b = benchmark::RegisterBenchmark(shared ? "region_shared/bunny" : "region_own/bunny", BM_Region, shared);
    for (int i = 0; i < 3; ++i) b->Args({i, 5000});
    b->Args({0, 20000})->ArgNames({"region", "faces"})->Unit(benchmark::kMillisecond);
  }
  for (const char* name : {"arap/bunny", "tutte/bunny"}) {
    auto* b = benchmark::RegisterBenchmark(name, name[0] == 'a' ? BM_Arap : BM_Tutte);
    for (int i = 0; i < 3; ++i) b->Args({i, 5000});
    b->Args({0, 20000})->ArgNames({"region", "faces"})->Unit(benchmark::kMillisecond);
  }
  return 0;
}();

}  // namespace

int main(int argc, char** argv) { return jz::bench::runBenchmarks(argc, argv); }

// LSCM (param/lscm.h) against CGAL's LSCM_parameterizer_3 on the same disks, in the same
// run: caps of a subdivided sphere with about 1k, 10k, 40k and 117k faces, and a 3k-face
// region of the refined elephant when JZ_SHARED_MESHES holds it. Both pin two vertices and
// solve the same least-squares problem (CGAL through Eigen's sparse solver as well).
// lscm_ldlt / lscm_cholmod: jianzhi's LSCM with each solver (LscmOptions::solver; lscm_jianzhi
// is Auto); the table at the end gives the cost per face and its growth from 1k faces.
// tutte_arap: the fold-free fallback (Tutte + ARAP) on the same disks, with LSCM as its
// baseline.
#include <benchmark/benchmark.h>

#include <CGAL/Polygon_mesh_processing/measure.h>
#include <CGAL/Simple_cartesian.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/Surface_mesh_parameterization/LSCM_parameterizer_3.h>
#include <CGAL/Surface_mesh_parameterization/Two_vertices_parameterizer_3.h>
#include <CGAL/Surface_mesh_parameterization/parameterize.h>

#include <ctime>
#include <cstdio>
#include <map>
#include <memory>

#include "bench_main.h"
#include "bench_meshes.h"
#include "bench_scenes.h"
#include "io/mesh_io.h"
#include "param/arap.h"
#include "param/lscm.h"
#include "param/tutte.h"
#include "surface/primitives.h"
#include "surface/region.h"

namespace {

using namespace jz;
using K = CGAL::Simple_cartesian<double>;
using SurfaceMesh = CGAL::Surface_mesh<K::Point_3>;
namespace SMP = CGAL::Surface_mesh_parameterization;

struct Disk {
  surface::Mesh mesh;  // the disk alone
  std::vector<surface::FaceId> faces;
  SurfaceMesh cgal;
};

// The region of about `faces` faces around the seed, as its own mesh (both libraries get
// the same triangles).
std::unique_ptr<Disk> makeDisk(const surface::Mesh& source, surface::FaceId seed, std::size_t faces) {
  const auto p = source.facePositions(seed);
  const Vec3 c = (p[0] + p[1] + p[2]) / 3.0;
  double lo = 0, hi = source.bounds().diagonal();
  surface::Region r;
  for (int it = 0; it < 40; ++it) {
    const double mid = 0.5 * (lo + hi);
    r = surface::growCircularRegion(source, seed, c, mid);
    (r.faces.size() < faces ? lo : hi) = mid;
  }
  r = surface::growCircularRegion(source, seed, c, hi);
  std::map<int, int> local;
  std::vector<Vec3> pos;
  std::vector<std::array<int, 3>> tris;
  for (auto f : r.faces) {
    std::array<int, 3> t{};
    const auto fv = source.faceVertices(f);
    for (int k = 0; k < 3; ++k) {
      auto [it, inserted] = local.emplace(fv[k], int(pos.size()));
      if (inserted) pos.push_back(source.position(fv[k]));
      t[k] = it->second;
    }
    tris.push_back(t);
  }
  auto d = std::make_unique<Disk>();
  d->mesh = surface::Mesh::fromTriangles(pos, tris);
  for (std::size_t f = 0; f < d->mesh.faceCount(); ++f) d->faces.push_back(surface::FaceId(f));
  std::vector<SurfaceMesh::Vertex_index> vi;
  for (const Vec3& q : pos) vi.push_back(d->cgal.add_vertex(K::Point_3(q.x, q.y, q.z)));
  for (const auto& t : tris) d->cgal.add_face(vi[t[0]], vi[t[1]], vi[t[2]]);
  return d;
}

// A face on the bunny's back.
constexpr surface::FaceId kBunnySeed = 20000;

Disk* disk(const std::string& name) {
  static std::map<std::string, std::unique_ptr<Disk>> cache;
  auto& d = cache[name];
  if (d) return d.get();
  if (name == "bunny5000") {
    const surface::Mesh* bunny = bench::bunnyMesh();
    if (!bunny) return nullptr;
    d = makeDisk(*bunny, kBunnySeed, 5000);
  } else if (name == "elephant3k") {
    const auto path = bench::sharedMesh("cgal_refined_elephant.obj");
    if (!path) return nullptr;
    d = makeDisk(io::readMesh(*path), 1000, 3000);
  } else {
    static const surface::Mesh sphere = surface::makeIcosphere(7);
    d = makeDisk(sphere, 0, std::stoul(name.substr(6)));  // "sphere1000" etc.
  }
  return d.get();
}

std::map<std::string, double> g_usPerFace;  // "solver/disk" -> microseconds per face

void BM_JianzhiLscm(benchmark::State& state, const std::string& name, param::LscmSolver solver,
                    const std::string& solverName) {
  Disk* d = disk(name);
  if (!d) return state.SkipWithError("../shared/meshes not available");
  if (solver == param::LscmSolver::Cholmod && !param::cholmodAvailable())
    return state.SkipWithError("built without CHOLMOD (libsuitesparse-dev)");
  state.counters["faces"] = double(d->faces.size());
  param::LscmOptions o;
  o.solver = solver;
  // CPU time of the process, every thread's (a solver's own threads included: CHOLMOD's OpenMP
  // team, were it started, would count): on a shared machine the wall clock also counts the
  // time others take.
  auto cpu = [] {
    timespec t{};
    clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
    return double(t.tv_sec) + 1e-9 * double(t.tv_nsec);
  };
  double seconds = 0;
  for (auto _ : state) {
    const double t0 = cpu();
    benchmark::DoNotOptimize(param::computeLscm(d->mesh, d->faces, o).uv.data());
    seconds += cpu() - t0;
  }
  const double us = 1e6 * seconds / double(state.iterations()) / double(d->faces.size());
  state.counters["us_per_face"] = us;
  g_usPerFace[solverName + "/" + name] = us;
}

void BM_CgalLscm(benchmark::State& state, const std::string& name) {
  Disk* d = disk(name);
  if (!d) return state.SkipWithError("../shared/meshes not available");
  state.counters["faces"] = double(d->faces.size());
  using Border = SMP::Two_vertices_parameterizer_3<SurfaceMesh>;
  using Lscm = SMP::LSCM_parameterizer_3<SurfaceMesh, Border>;
  const auto bhd = CGAL::Polygon_mesh_processing::longest_border(d->cgal).first;
  for (auto _ : state) {
    SurfaceMesh sm = d->cgal;  // fresh uv map each time, as a caller would have
    auto uv = sm.add_property_map<SurfaceMesh::Vertex_index, K::Point_2>("v:uv").first;
    const auto err = SMP::parameterize(sm, Lscm(), bhd, uv);
    if (err != SMP::OK) return state.SkipWithError("CGAL LSCM failed");
    benchmark::DoNotOptimize(&uv);
  }
}

// The fold-free fallback of the chart policy (scene/chart_policy.cpp): Tutte's embedding
// refined by ARAP (param/arap.h), on the same disks; LSCM above is its baseline in the run.
void BM_TutteArap(benchmark::State& state, const std::string& name) {
  Disk* d = disk(name);
  if (!d) return state.SkipWithError("../shared/meshes not available");
  state.counters["faces"] = double(d->faces.size());
  int rounds = 0;
  for (auto _ : state) {
    param::Chart c = param::computeTutte(d->mesh, d->faces);
    rounds = param::refineArap(d->mesh, c).rounds;
    benchmark::DoNotOptimize(c.uv.data());
  }
  state.counters["arap_rounds"] = rounds;
}

// CPU time of this thread.
double threadCpu() {
  timespec t{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return double(t.tv_sec) + 1e-9 * double(t.tv_nsec);
}

// Tutte's embedding alone with each weighting (param::TutteWeights) on a 5k-face region of the
// bunny, the size of the chart policy's fold-free charts there, and what ARAP makes of each
// start: rounds, energy before and after, ARAP's CPU time.
void BM_Tutte(benchmark::State& state, const std::string& name, param::TutteWeights weights) {
  Disk* d = disk(name);
  if (!d) return state.SkipWithError("../shared/meshes not available");
  state.counters["faces"] = double(d->faces.size());
  param::TutteOptions o;
  o.weights = weights;
  double seconds = 0;
  param::Chart chart;
  for (auto _ : state) {
    const double t0 = threadCpu();
    chart = param::computeTutte(d->mesh, d->faces, o);
    seconds += threadCpu() - t0;
    benchmark::DoNotOptimize(chart.uv.data());
  }
  state.counters["cpu_ms"] = 1e3 * seconds / double(state.iterations());
  state.counters["folds"] = double(chart.flippedCount() + chart.borderCrossings() + chart.branchVertices());
  const double t0 = threadCpu();
  const param::ArapStats a = param::refineArap(d->mesh, chart);
  state.counters["arap_ms"] = 1e3 * (threadCpu() - t0);
  state.counters["arap_rounds"] = a.rounds;
  state.counters["E_tutte"] = a.energy.front();
  state.counters["E_arap"] = a.energy.back();
  state.counters["arap_folds"] = double(chart.flippedCount() + chart.borderCrossings() + chart.branchVertices());
}

const std::vector<std::pair<std::string, param::TutteWeights>> kTutteWeights = {
    {"mean_value", param::TutteWeights::MeanValue}, {"symmetric", param::TutteWeights::SymmetricMeanValue}};

const std::vector<std::string> kDisks = {"sphere1000", "sphere4000", "sphere10000", "sphere40000", "sphere117000", "elephant3k"};

int registerAll() {
  for (const std::string n : {"bunny5000", "sphere10000"})
    for (const auto& [weightsName, weights] : kTutteWeights)
      benchmark::RegisterBenchmark(("tutte/" + n + "/" + weightsName).c_str(), BM_Tutte, n, weights)
          ->Unit(benchmark::kMillisecond);
  for (const std::string& n : kDisks) {
    benchmark::RegisterBenchmark(("lscm_jianzhi/" + n).c_str(), BM_JianzhiLscm, n, param::LscmSolver::Auto, "auto")
        ->Unit(benchmark::kMillisecond);
    benchmark::RegisterBenchmark(("lscm_ldlt/" + n).c_str(), BM_JianzhiLscm, n, param::LscmSolver::SimplicialLdlt, "ldlt")
        ->Unit(benchmark::kMillisecond);
    benchmark::RegisterBenchmark(("lscm_cholmod/" + n).c_str(), BM_JianzhiLscm, n, param::LscmSolver::Cholmod, "cholmod")
        ->Unit(benchmark::kMillisecond);
    if (n != "sphere117000")
      benchmark::RegisterBenchmark(("lscm_cgal/" + n).c_str(), BM_CgalLscm, n)->Unit(benchmark::kMillisecond);
    if (n != "sphere40000" && n != "sphere117000")
      benchmark::RegisterBenchmark(("tutte_arap/" + n).c_str(), BM_TutteArap, n)->Unit(benchmark::kMillisecond);
  }
  return 0;
}
const int kRegistered = registerAll();

void printTable() {
  std::printf("\n== LSCM, CPU microseconds per face (same run); growth = per face / ldlt's per face at 1k\n");
  std::printf("%-14s %10s %8s %10s %8s %10s %8s\n", "disk", "ldlt", "growth", "cholmod", "growth", "auto", "growth");
  for (const std::string& n : kDisks) {
    if (!g_usPerFace.count("ldlt/" + n)) continue;
    std::printf("%-14s", n.c_str());
    for (const char* s : {"ldlt", "cholmod", "auto"}) {
      const std::string k = std::string(s) + "/" + n, base = "ldlt/sphere1000";
      if (!g_usPerFace.count(k)) {
        std::printf(" %10s %8s", "-", "-");
        continue;
      }
      std::printf(" %10.3f", g_usPerFace[k]);
      if (g_usPerFace.count(base) && n.rfind("sphere", 0) == 0)
        std::printf(" %7.2fx", g_usPerFace[k] / g_usPerFace[base]);
      else
        std::printf(" %8s", "");
    }
    std::printf("\n");
  }
}

}  // namespace

int main(int argc, char** argv) { return jz::bench::runBenchmarks(argc, argv, printTable); }

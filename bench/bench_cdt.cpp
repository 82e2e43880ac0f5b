// The band CDT (geom2/cdt.h) and its alternatives on the inputs the cut really triangulates
// (trim::bandCdtInput: band vertices and edges, pattern loops), same run:
// Times are CPU time of the thread (manual time in the table, the "Time" column).
//   exact          CdtMethod::Exact: Epeck + Constrained_triangulation_plus_2, crossings as
//                  lazy exact constructions (the reference, and the fallback)
//   split          CdtMethod::Split: crossings computed exactly once and rounded, constraints
//                  split beforehand, Epick CDT, certificate (what Auto takes when it holds)
//   epeck_cdt      Epeck + Constrained_Delaunay_triangulation_2 with Exact_intersections_tag,
//                  no hierarchy (build only: no parity, no output)
//   epick_plus_inexact  Epick + Constrained_triangulation_plus_2 with Exact_predicates_tag:
//                  crossings constructed in doubles (not exact: the floor of a filtered CDT
//                  with crossings; build only)
//   epick_points   Epick Delaunay of the same points and the rounded crossings, no
//                  constraints (build only): what a triangulation of this size costs at least
// Inputs: region1200/N, the ~1.25k-face region of bench_engine's fixed-region case on the
// icosphere of N faces; footprint/1000000, the large region (117k faces) of its footprint
// case; bunny30, the bands of 30 random placements on the bunny (../shared/meshes), summed.
// Counter split_refused: inputs the split path's certificate refused (Auto then goes exact).
#include <benchmark/benchmark.h>

#include <CGAL/Constrained_Delaunay_triangulation_2.h>
#include <CGAL/Constrained_triangulation_plus_2.h>
#include <CGAL/Delaunay_triangulation_2.h>
#include <CGAL/Exact_predicates_exact_constructions_kernel.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>

#include <cstdio>
#include <ctime>
#include <map>
#include <random>

#include "bench_main.h"
#include "bench_meshes.h"
#include "bench_scenes.h"
#include "core/error.h"
#include "geom2/cdt.h"
#include "io/mesh_io.h"
#include "pattern/pattern_registry.h"
#include "scene/place_pattern.h"
#include "trim/cut_pattern.h"

namespace {

using namespace jz;

std::map<std::string, double> g_ms;  // "input/method" -> CPU ms per iteration


std::optional<geom2::CdtInput> bandInput(const surface::Mesh& m, const scene::Placement& p,
                                         const scene::SurfaceAnchor& a) {
  try {
    const scene::PreparedPlacement prep = scene::preparePlacement(m, p, a);
    return trim::bandCdtInput(prep.chart, prep.patternInChart);
  } catch (const Error&) {
    return std::nullopt;
  }
}

// The inputs, built once.
const std::vector<geom2::CdtInput>& inputs(const std::string& name) {
  static std::map<std::string, std::vector<geom2::CdtInput>> cache;
  auto& v = cache[name];
  if (!v.empty()) return v;
  if (name.rfind("region1200/", 0) == 0 || name.rfind("footprint/", 0) == 0) {
    const std::size_t faces = std::stoul(name.substr(name.find('/') + 1));
    const surface::Mesh m = bench::sphereMesh(faces);
    const double radius = name[0] == 'r' ? std::sqrt(4.0 * 1200 / double(faces)) / 1.5 : 0.45;
    if (auto in = bandInput(m, bench::circularOfRadius(radius), {bench::topFace(m), Vec3(1.0 / 3)})) v.push_back(std::move(*in));
  } else if (name == "bunny30") {
    const auto path = bench::sharedMesh("cgal_bunny00.obj");
    if (!path) return v;
    const surface::Mesh m = io::readMesh(*path);
    std::mt19937 rng(5);
    std::uniform_real_distribution<double> u(0, 1);
    const char* patterns[] = {"eye1", "circular", "flower", "nose", "mouth", "eye2"};
    const double diag = m.bounds().diagonal();
    for (int tries = 0; v.size() < 30 && tries < 300; ++tries) {
      scene::Placement p;
      p.pattern = patterns[rng() % 6];
      p.scale = diag * (0.02 + 0.03 * u(rng));
      p.rotationDeg = 360 * u(rng);
      if (auto in = bandInput(m, p, {surface::FaceId(rng() % m.faceCount()), Vec3(1.0 / 3)})) v.push_back(std::move(*in));
    }
  }
  return v;
}

// --- the alternatives built here (build only) ---------------------------------------------

template <typename Cdt>
std::size_t buildCdt(const geom2::CdtInput& in) {
  using P = typename Cdt::Point;
  Cdt cdt;
  std::vector<typename Cdt::Vertex_handle> h;
  h.reserve(in.points.size());
  typename Cdt::Face_handle hint;
  for (const Vec2& p : in.points) {
    h.push_back(cdt.insert(P(p.x, p.y), hint));
    hint = h.back()->face();
  }
  for (const auto& [a, b] : in.constraints)
    if (h[std::size_t(a)] != h[std::size_t(b)]) cdt.insert_constraint(h[std::size_t(a)], h[std::size_t(b)]);
  return cdt.number_of_faces();
}

using Epeck = CGAL::Exact_predicates_exact_constructions_kernel;
using Epick = CGAL::Exact_predicates_inexact_constructions_kernel;
using EpeckCdt = CGAL::Constrained_Delaunay_triangulation_2<Epeck, CGAL::Default, CGAL::Exact_intersections_tag>;
using EpickPlus = CGAL::Constrained_triangulation_plus_2<
    CGAL::Constrained_Delaunay_triangulation_2<Epick, CGAL::Default, CGAL::Exact_predicates_tag>>;

std::size_t epickPoints(const std::vector<Epick::Point_2>& pts) {
  CGAL::Delaunay_triangulation_2<Epick> dt(pts.begin(), pts.end());
  return dt.number_of_faces();
}

void BM_Cdt(benchmark::State& state, const std::string& input, const std::string& method) {
  const auto& ins = inputs(input);
  if (ins.empty()) return state.SkipWithError(("no input " + input + " (../shared/meshes missing?)").c_str());
  // The points of the split result (rounded crossings included) for epick_points.
  std::vector<std::vector<Epick::Point_2>> splitPoints;
  std::size_t refused = 0, bandPoints = 0, constraints = 0, crossings = 0;
  for (const auto& in : ins) {
    const geom2::CdtResult r = geom2::constrainedDelaunay(in, geom2::CdtMethod::Split);
    refused += r.vertices.empty();
    const geom2::CdtResult e = r.vertices.empty() ? geom2::constrainedDelaunay(in, geom2::CdtMethod::Exact) : r;
    splitPoints.emplace_back();
    for (const Vec2& p : e.vertices) splitPoints.back().emplace_back(p.x, p.y);
    for (int s : e.sourcePoint) crossings += s < 0;
    bandPoints += in.points.size();
    constraints += in.constraints.size();
  }
  double total = 0;
  for (auto _ : state) {
    const double t0 = bench::cpuMs();
    std::size_t faces = 0;
    for (std::size_t i = 0; i < ins.size(); ++i) {
      const auto& in = ins[i];
      if (method == "exact") faces += geom2::constrainedDelaunay(in, geom2::CdtMethod::Exact).triangles.size();
      else if (method == "split") faces += geom2::constrainedDelaunay(in, geom2::CdtMethod::Split).triangles.size();
      else if (method == "epeck_cdt") faces += buildCdt<EpeckCdt>(in);
      else if (method == "epick_plus_inexact") faces += buildCdt<EpickPlus>(in);
      else if (method == "epick_points") faces += epickPoints(splitPoints[i]);
    }
    benchmark::DoNotOptimize(faces);
    const double dt = bench::cpuMs() - t0;
    total += dt;
    state.SetIterationTime(dt / 1000);
  }
  state.counters["inputs"] = double(ins.size());
  state.counters["points"] = double(bandPoints);
  state.counters["constraints"] = double(constraints);
  state.counters["crossings"] = double(crossings);
  state.counters["split_refused"] = double(refused);
  g_ms[input + "/" + method] = total / double(std::max<benchmark::IterationCount>(1, state.iterations()));
}

const std::vector<std::string> kInputs = {"region1200/10000", "region1200/1000000", "footprint/1000000", "bunny30"};
const std::vector<std::string> kMethods = {"exact", "split", "epeck_cdt", "epick_plus_inexact", "epick_points"};

int registerAll() {
  for (const auto& in : kInputs)
    for (const auto& m : kMethods)
      benchmark::RegisterBenchmark(("cdt/" + in + "/" + m).c_str(), BM_Cdt, in, m)
          ->UseManualTime()->Unit(benchmark::kMillisecond)->MinTime(0.3);
  return 0;
}
const int kRegistered = registerAll();

void printTable() {
  std::printf("\n== band CDT, CPU ms per input set (same run); x = exact / method\n");
  std::printf("%-20s", "input");
  for (const auto& m : kMethods) std::printf(" %20s", m.c_str());
  std::printf("\n");
  for (const auto& in : kInputs) {
    if (!g_ms.count(in + "/exact")) continue;
    std::printf("%-20s", in.c_str());
    const double base = g_ms[in + "/exact"];
    for (const auto& m : kMethods) {
      if (!g_ms.count(in + "/" + m)) {
        std::printf(" %20s", "-");
        continue;
      }
      char cell[64];
      std::snprintf(cell, sizeof cell, "%.3f (%.1fx)", g_ms[in + "/" + m], base / g_ms[in + "/" + m]);
      std::printf(" %20s", cell);
    }
    std::printf("\n");
  }
}

}  // namespace

int main(int argc, char** argv) { return jz::bench::runBenchmarks(argc, argv, printTable); }

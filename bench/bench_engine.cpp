// The local-edit engine against the global method, and edits in a scene (docs/architecture.md).
//   footprint/N     one circular pattern (8 crescents, radius about 0.45) cut into the unit
//                   icosphere of about N faces by scene::Engine (operation only), and beside it
//                   CGAL 5.5's PMP::corefine_and_compute_difference with the same crescents
//                   extruded into prisms along the normal at the anchor, and Manifold
//                   (npm's manifold-3d, WebAssembly under node, one thread; tools/jz installs
//                   it into .gl/node) subtracting the same prisms from the same sphere: same
//                   footprint, same run. Manifold's time is its difference (evaluated) from a
//                   sphere already built; building it from the mesh is given apart. Without
//                   node or the package the table says so and leaves its column out.
//   region/N        the same pattern scaled so its region has about 1.2k faces on every mesh:
//                   a local cut must cost what its region costs (time(1M) / time(10k))
//   bunny_edit      20 placements on the 75k-face bunny (JZ_SHARED_MESHES), then 100 random
//                   edits (move a few faces over, scale x1.1, change one parameter): median per edit
//   bunny_edit_3_failing  30 such edits after 3 placements that cannot be cut (their regions
//                   grow and every chart is refused): kept failures (the engine's default)
//                   and, for comparison, tried again at every edit (EngineOptions::keepFailures off)
//   bunny_scene50   a 50-placement scene on the bunny from scratch
// A table with the ratios is printed at the end, in CPU time of the thread doing the work
// (wall time beside it: on a shared machine the wall clock also counts others' work).
#include <benchmark/benchmark.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_mesh_processing/corefinement.h>
#include <CGAL/Surface_mesh.h>

#include <algorithm>
#include <cstdio>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <map>
#include <random>

#include "bench_main.h"
#include "bench_meshes.h"
#include "bench_scenes.h"
#include "core/timing.h"
#include "geom2/cdt.h"
#include "io/mesh_io.h"
#include "pattern/pattern_registry.h"
#include "scene/engine.h"

namespace {

using namespace jz;
using K = CGAL::Exact_predicates_inexact_constructions_kernel;
using SM = CGAL::Surface_mesh<K::Point_3>;
namespace PMP = CGAL::Polygon_mesh_processing;

std::map<std::string, double> g_ms;   // name -> mean wall ms per iteration, for the table
std::map<std::string, double> g_cpu;  // name -> mean CPU ms per iteration
std::string g_manifoldNote;           // why Manifold's column is missing, if it is


// The placement's polygons in model units (what the chart holds at the anchor).
geom2::PolygonSet patternAt(const scene::Placement& p) {
  pattern::PatternInput in;
  in.scale = p.scale;
  in.tolerance = 0.002 * p.scale;
  in.minFeature = 0.01 * p.scale;
  return geom2::transformed(pattern::buildPattern(p.pattern, in), p.scale, 0, Vec2(0));
}

// Each loop of the pattern extruded from z = 0.5 to 1.5 along +z (the normal at the top of
// the unit sphere): closed prisms, caps triangulated by the CDT.
SM prisms(const geom2::PolygonSet& set) {
  SM sm;
  for (const auto& poly : set) {
    geom2::CdtInput in;
    std::vector<std::vector<int>> loops;
    auto addLoop = [&](const geom2::Loop& l) {
      std::vector<int> idx;
      for (std::size_t i = 0; i < l.size(); ++i) {
        idx.push_back(int(in.points.size()));
        in.points.push_back(l[i]);
      }
      for (std::size_t i = 0; i < idx.size(); ++i) {
        in.constraints.emplace_back(idx[i], idx[(i + 1) % idx.size()]);
        in.tags.push_back(1);
      }
      loops.push_back(idx);
    };
    addLoop(poly.outer);
    for (const auto& h : poly.holes) addLoop(h);
    const geom2::CdtResult cdt = geom2::constrainedDelaunay(in);
    std::vector<SM::Vertex_index> lo, hi;
    for (const Vec2& v : cdt.vertices) {
      lo.push_back(sm.add_vertex({v.x, v.y, 0.5}));
      hi.push_back(sm.add_vertex({v.x, v.y, 1.5}));
    }
    for (std::size_t t = 0; t < cdt.triangles.size(); ++t) {
      if (!(cdt.parity[t] & 1)) continue;
      const auto& c = cdt.triangles[t];
      sm.add_face(hi[c[0]], hi[c[1]], hi[c[2]]);
      sm.add_face(lo[c[0]], lo[c[2]], lo[c[1]]);
    }
    for (const auto& l : loops)
      for (std::size_t i = 0; i < l.size(); ++i) {
        const int a = cdt.pointVertex[l[i]], b = cdt.pointVertex[l[(i + 1) % l.size()]];
        sm.add_face(lo[a], lo[b], hi[b]);
        sm.add_face(lo[a], hi[b], hi[a]);
      }
  }
  return sm;
}

SM toSurfaceMesh(const surface::Mesh& m) {
  SM sm;
  std::vector<SM::Vertex_index> v;
  for (const Vec3& p : m.positions()) v.push_back(sm.add_vertex({p.x, p.y, p.z}));
  for (const auto& t : m.triangles()) sm.add_face(v[t[0]], v[t[1]], v[t[2]]);
  return sm;
}

void record(benchmark::State& state, const std::string& name, double totalMs, double totalCpuMs = -1) {
  const double n = double(std::max<benchmark::IterationCount>(1, state.iterations()));
  g_ms[name] = totalMs / n;
  if (totalCpuMs >= 0) {
    g_cpu[name] = totalCpuMs / n;
    state.counters["cpu_ms"] = totalCpuMs / n;
  }
}

// One cut by the engine, operation only: update to the one-placement document (timed), then
// back to the empty one (untimed).
void cutWithEngine(benchmark::State& state, const std::string& name, const surface::Mesh& m,
                   const scene::Placement& p) {
  scene::Engine engine(m);
  scene::Scene one, none;
  one.camera.eye = {0, 0, 5};
  none.camera = one.camera;
  one.placements = {p};
  const std::vector<scene::SurfaceAnchor> anchor{{bench::topFace(m), Vec3(1.0 / 3)}};
  double ms = 0, cpu = 0;
  std::size_t regionFaces = 0;
  scene::StageTimes stages;
  double kUsed = 0;
  std::size_t band = 0, patternVertices = 0;
  for (auto _ : state) {
    const double c0 = bench::cpuMs();
    const auto st = engine.update(one, anchor);
    cpu += bench::cpuMs() - c0;
    ms += st.ms;
    state.SetIterationTime(st.ms / 1000);
    regionFaces = engine.status()[0].report.regionFaces;
    kUsed = engine.status()[0].report.k;
    band = engine.status()[0].report.bandFaces;
    patternVertices = engine.status()[0].report.patternVertices;
    stages = engine.status()[0].times;
    state.PauseTiming();
    engine.update(none, {});
    state.ResumeTiming();
  }
  state.counters["mesh_faces"] = double(m.faceCount());
  state.counters["region_faces"] = double(regionFaces);
  // The last iteration's split, ms.
  state.counters["t_region"] = stages.region;
  state.counters["k"] = kUsed;
  state.counters["band_faces"] = double(band);
  state.counters["pattern_vertices"] = double(patternVertices);
  state.counters["t_lscm"] = stages.lscm;
  state.counters["t_fit"] = stages.fit;
  state.counters["t_cdt"] = stages.cdt;
  state.counters["t_weld"] = stages.weld;
  record(state, name, ms, cpu);
}

void BM_FootprintJianzhi(benchmark::State& state, std::size_t faces) {
  static std::map<std::size_t, surface::Mesh> meshes;
  if (!meshes.count(faces)) meshes[faces] = bench::sphereMesh(faces);
  cutWithEngine(state, "footprint_jz/" + std::to_string(faces), meshes[faces], bench::circularOfRadius(0.45));
}

void BM_FootprintCgal(benchmark::State& state, std::size_t faces) {
  const SM base = toSurfaceMesh(bench::sphereMesh(faces));
  const SM tool = prisms(patternAt(bench::circularOfRadius(0.45)));
  double ms = 0, cpu = 0;
  for (auto _ : state) {
    state.PauseTiming();
    SM a = base, b = tool, out;
    state.ResumeTiming();
    const auto t0 = Clock::now();
    const double c0 = bench::cpuMs();
    const bool ok = PMP::corefine_and_compute_difference(a, b, out);
    cpu += bench::cpuMs() - c0;
    const double dt = msSince(t0);
    ms += dt;
    state.SetIterationTime(dt / 1000);
    if (!ok) state.SkipWithError("corefinement failed");
    benchmark::DoNotOptimize(out.number_of_faces());
  }
  state.counters["mesh_faces"] = double(base.number_of_faces());
  record(state, "footprint_cgal/" + std::to_string(faces), ms, cpu);
}

// Writes a Surface_mesh as tools/manifold_difference.mjs reads it.
void writeMesh(std::ofstream& f, const SM& m) {
  auto u32 = [&](std::uint32_t v) { f.write(reinterpret_cast<const char*>(&v), 4); };
  u32(std::uint32_t(m.number_of_vertices()));
  u32(std::uint32_t(m.number_of_faces()));
  for (auto v : m.vertices())
    for (int k = 0; k < 3; ++k) {
      const double c = CGAL::to_double(m.point(v)[k]);
      f.write(reinterpret_cast<const char*>(&c), 8);
    }
  for (auto fh : m.faces())
    for (auto v : CGAL::vertices_around_face(m.halfedge(fh), m)) u32(std::uint32_t(v.idx()));
}

// The same difference by Manifold, in node (tools/manifold_difference.mjs).
void BM_FootprintManifold(benchmark::State& state, std::size_t faces) {
  const std::filesystem::path script = std::filesystem::path(JZ_SOURCE_DIR) / "tools/manifold_difference.mjs";
  const std::filesystem::path module = std::filesystem::path(JZ_SOURCE_DIR) / ".gl/node/node_modules/manifold-3d/package.json";
  if (std::system("node --version > /dev/null 2>&1") != 0) {
    g_manifoldNote = "node not found (Debian: nodejs)";
    return state.SkipWithError(g_manifoldNote.c_str());
  }
  if (!std::filesystem::exists(module)) {
    g_manifoldNote = "manifold-3d not installed (tools/jz installs it from npm into .gl/node)";
    return state.SkipWithError(g_manifoldNote.c_str());
  }
  const std::filesystem::path file = std::filesystem::temp_directory_path() /
                                     ("jz_bench_manifold_" + std::to_string(faces) + ".bin");
  {
    std::ofstream f(file, std::ios::binary);
    writeMesh(f, toSurfaceMesh(bench::sphereMesh(faces)));
    writeMesh(f, prisms(patternAt(bench::circularOfRadius(0.45))));
  }
  const int reps = faces >= 1000000 ? 3 : 5;
  std::string json;
  for (auto _ : state) {
    json.clear();
    const std::string cmd = "node '" + script.string() + "' '" + file.string() + "' " + std::to_string(reps) + " 2>&1";
    FILE* p = popen(cmd.c_str(), "r");
    if (!p) return state.SkipWithError("could not run node");
    char buf[4096];
    while (std::fgets(buf, sizeof buf, p)) json += buf;
    if (pclose(p) != 0) {
      g_manifoldNote = "manifold_difference.mjs failed: " + json;
      std::filesystem::remove(file);
      return state.SkipWithError(g_manifoldNote.c_str());
    }
  }
  std::filesystem::remove(file);
  // The mean over the runs (tiny JSON: numbers after their keys).
  auto mean = [&](const std::string& key) {
    double sum = 0;
    int n = 0;
    for (std::size_t at = json.find("\"" + key + "\":"); at != std::string::npos; at = json.find("\"" + key + "\":", at + 1)) {
      sum += std::stod(json.substr(at + key.size() + 3));
      ++n;
    }
    return n > 0 ? sum / n : -1.0;
  };
  const std::string k = "footprint_manifold/" + std::to_string(faces);
  g_ms[k] = mean("difference_wall_ms");
  g_cpu[k] = mean("difference_cpu_ms");
  g_ms[k + "/build"] = mean("build_wall_ms");
  state.counters["difference_cpu_ms"] = g_cpu[k];
  state.counters["difference_wall_ms"] = g_ms[k];
  state.counters["build_wall_ms"] = g_ms[k + "/build"];
  state.counters["mesh_faces"] = mean("faces");
  if (const auto at = json.find("\"version\":\""); at != std::string::npos)
    g_manifoldNote = "manifold-3d " + json.substr(at + 11, json.find('"', at + 11) - at - 11);
}

// The pattern scaled so its k = 1.5 region holds about 1.2k faces on every mesh.
void BM_FixedRegion(benchmark::State& state, std::size_t faces) {
  static std::map<std::size_t, surface::Mesh> meshes;
  if (!meshes.count(faces)) meshes[faces] = bench::sphereMesh(faces);
  const double regionRadius = std::sqrt(4.0 * 1200 / double(faces));
  cutWithEngine(state, "region/" + std::to_string(faces), meshes[faces], bench::circularOfRadius(regionRadius / 1.5));
}


// 20 placements that cut (after `failing` placements that cannot be cut, at the front of the
// document), then `edits` random edits of the 20. keepFailures false: every edit tries the
// failed placements again (the engine before it kept failures; for the comparison).
void bunnyEdits(benchmark::State& state, std::size_t failing, bool keepFailures, int edits, const std::string& name) {
  const surface::Mesh* bunny = bench::bunnyMesh();
  if (!bunny) return state.SkipWithError("cgal_bunny00.obj not available (../shared/meshes missing)");
  std::mt19937 rng(7);
  scene::Scene s;
  std::vector<scene::SurfaceAnchor> anchors;
  bench::randomScene(*bunny, 20, rng, s, anchors);
  if (failing > 0) {
    std::mt19937 frng(13);
    scene::Scene f;
    std::vector<scene::SurfaceAnchor> fa;
    bench::failingPlacements(*bunny, failing, frng, f, fa);
    s.placements.insert(s.placements.begin(), f.placements.begin(), f.placements.end());
    anchors.insert(anchors.begin(), fa.begin(), fa.end());
  }
  scene::EngineOptions o;
  o.keepGoing = true;
  o.keepFailures = keepFailures;
  scene::Engine engine(*bunny, o);
  const double first0 = bench::cpuMs();
  const double firstMs = engine.update(s, anchors).ms;
  g_cpu[name + "/first"] = bench::cpuMs() - first0;
  g_ms[name + "/first"] = firstMs;
  state.counters["first_update_ms"] = firstMs;
  state.counters["first_update_cpu_ms"] = g_cpu[name + "/first"];
  std::vector<double> times, cpus;
  std::size_t recut = 0, failedKept = 0;
  for (auto _ : state) {
    times.clear();
    cpus.clear();
    for (int e = 0; e < edits; ++e) {
      scene::Scene t = s;
      auto a = anchors;
      const std::size_t i = failing + rng() % (t.placements.size() - failing);
      switch (e % 3) {
        case 0: {  // move by a few faces (a few pixels at a normal zoom)
          surface::FaceId f = a[i].face;
          for (int k = 0; k < 3; ++k) {
            const surface::FaceId g = bunny->faceNeighbors(f)[rng() % 3];
            if (g != surface::kInvalid) f = g;
          }
          a[i].face = f;
          break;
        }
        case 1: t.placements[i].scale *= 1.1; break;
        default: t.placements[i].rotationDeg += 10; break;
      }
      if (t.placements[i].pattern == "eye1" && e % 3 == 2) t.placements[i].params["l_w"] = 0.12;
      const double c0 = bench::cpuMs();
      const auto st = engine.update(t, a);
      cpus.push_back(bench::cpuMs() - c0);
      times.push_back(st.ms);
      recut += st.recut;
      failedKept += st.failedKept;
      s = t, anchors = a;
    }
  }
  std::sort(times.begin(), times.end());
  std::sort(cpus.begin(), cpus.end());
  const double n = double(times.size()) * double(state.iterations());
  state.counters["median_ms"] = times[times.size() / 2];
  state.counters["median_cpu_ms"] = cpus[cpus.size() / 2];
  state.counters["p90_cpu_ms"] = cpus[cpus.size() * 9 / 10];
  g_cpu[name] = cpus[cpus.size() / 2];
  state.counters["p90_ms"] = times[times.size() * 9 / 10];
  state.counters["recut_per_edit"] = double(recut) / n;
  state.counters["failed_kept_per_edit"] = double(failedKept) / n;
  g_ms[name] = times[times.size() / 2];
}

void BM_BunnyEdit(benchmark::State& state) { bunnyEdits(state, 0, true, 100, "bunny_edit_median"); }
// 30 edits: tried again, the failures cost every edit seconds.
void BM_BunnyEditFailing(benchmark::State& state) { bunnyEdits(state, 3, true, 30, "bunny_edit_failing_median"); }
void BM_BunnyEditFailingRetried(benchmark::State& state) {
  bunnyEdits(state, 3, false, 30, "bunny_edit_failing_retried_median");
}

void BM_BunnyScene50(benchmark::State& state) {
  const surface::Mesh* bunny = bench::bunnyMesh();
  if (!bunny) return state.SkipWithError("cgal_bunny00.obj not available (../shared/meshes missing)");
  std::mt19937 rng(11);
  scene::Scene s;
  std::vector<scene::SurfaceAnchor> anchors;
  bench::randomScene(*bunny, 50, rng, s, anchors);
  double ms = 0, cpu = 0;
  for (auto _ : state) {
    const auto t0 = Clock::now();
    const double c0 = bench::cpuMs();
    scene::Engine engine(*bunny);
    engine.update(s, anchors);
    cpu += bench::cpuMs() - c0;
    const double dt = msSince(t0);
    ms += dt;
    state.SetIterationTime(dt / 1000);
  }
  record(state, "bunny_scene50", ms, cpu);
}

const std::vector<std::size_t> kSizes = {10000, 100000, 1000000};

int registerAll() {
  for (std::size_t n : kSizes) {
    benchmark::RegisterBenchmark(("footprint/jianzhi/" + std::to_string(n)).c_str(), BM_FootprintJianzhi, n)
        ->UseManualTime()->Unit(benchmark::kMillisecond)->Iterations(n >= 1000000 ? 5 : 20);
    benchmark::RegisterBenchmark(("footprint/cgal_corefine/" + std::to_string(n)).c_str(), BM_FootprintCgal, n)
        ->UseManualTime()->Unit(benchmark::kMillisecond)->Iterations(n >= 1000000 ? 2 : 5);
    benchmark::RegisterBenchmark(("footprint/manifold/" + std::to_string(n)).c_str(), BM_FootprintManifold, n)
        ->Unit(benchmark::kMillisecond)->Iterations(1);
  }
  for (std::size_t n : kSizes)
    benchmark::RegisterBenchmark(("region1200/jianzhi/" + std::to_string(n)).c_str(), BM_FixedRegion, n)
        ->UseManualTime()->Unit(benchmark::kMillisecond)->Iterations(20);
  benchmark::RegisterBenchmark("bunny/edit_x100", BM_BunnyEdit)->Unit(benchmark::kMillisecond)->Iterations(1);
  benchmark::RegisterBenchmark("bunny/edit_x30_3_failing", BM_BunnyEditFailing)
      ->Unit(benchmark::kMillisecond)->Iterations(1);
  benchmark::RegisterBenchmark("bunny/edit_x30_3_failing_retried", BM_BunnyEditFailingRetried)
      ->Unit(benchmark::kMillisecond)->Iterations(1);
  benchmark::RegisterBenchmark("bunny/scene50_from_scratch", BM_BunnyScene50)
      ->UseManualTime()->Unit(benchmark::kMillisecond)->Iterations(3);
  return 0;
}
const int kRegistered = registerAll();

void printTable() {
  std::printf("\n== local cut vs CGAL corefinement vs Manifold (same footprint, same run; CPU ms, wall ms in brackets)\n");
  std::printf("%10s %20s %20s %20s %9s %9s\n", "faces", "jianzhi", "cgal", "manifold", "cgal/jz", "mf/jz");
  for (std::size_t n : kSizes) {
    const std::string k = std::to_string(n);
    if (!g_cpu.count("footprint_jz/" + k)) continue;
    auto cell = [&](const std::string& name) {
      char c[64];
      if (!g_cpu.count(name) || g_cpu[name] < 0) return std::string("-");
      std::snprintf(c, sizeof c, "%.1f (%.1f)", g_cpu[name], g_ms[name]);
      return std::string(c);
    };
    auto ratio = [&](const std::string& name) {
      char c[32];
      if (!g_cpu.count(name) || g_cpu[name] < 0) return std::string("-");
      std::snprintf(c, sizeof c, "%.1fx", g_cpu[name] / g_cpu["footprint_jz/" + k]);
      return std::string(c);
    };
    std::printf("%10zu %20s %20s %20s %9s %9s\n", n, cell("footprint_jz/" + k).c_str(), cell("footprint_cgal/" + k).c_str(),
                cell("footprint_manifold/" + k).c_str(), ratio("footprint_cgal/" + k).c_str(),
                ratio("footprint_manifold/" + k).c_str());
  }
  if (!g_manifoldNote.empty()) std::printf("Manifold: %s\n", g_manifoldNote.c_str());
  for (std::size_t n : kSizes)
    if (g_ms.count("footprint_manifold/" + std::to_string(n) + "/build"))
      std::printf("  Manifold, building the %zu-face sphere from its mesh (not counted above): %.1f ms wall\n", n,
                  g_ms["footprint_manifold/" + std::to_string(n) + "/build"]);
  std::printf("\n== fixed region (about 1.2k faces; CPU ms, wall ms in brackets)\n");
  for (std::size_t n : kSizes)
    if (g_cpu.count("region/" + std::to_string(n)))
      std::printf("%10zu %10.2f (%.2f) ms\n", n, g_cpu["region/" + std::to_string(n)], g_ms["region/" + std::to_string(n)]);
  if (g_cpu.count("region/1000000") && g_cpu.count("region/10000"))
    std::printf("time(1M) / time(10k) = %.2f (CPU)\n", g_cpu["region/1000000"] / g_cpu["region/10000"]);
  if (g_cpu.count("bunny_edit_median")) {
    const double base = g_cpu["bunny_edit_median"];
    std::printf("\nbunny, 20 placements: median edit %.2f ms CPU (%.2f wall)\n", base, g_ms["bunny_edit_median"]);
    for (const char* k : {"bunny_edit_failing_median", "bunny_edit_failing_retried_median"})
      if (g_cpu.count(k))
        std::printf("  %s (3 failed placements before them): %.2f ms CPU, %.2fx\n",
                    std::string(k).find("retried") != std::string::npos ? "failures tried again" : "failures kept",
                    g_cpu[k], g_cpu[k] / base);
    // The first update cuts every placement; the failing ones grow their regions and are refused.
    const std::string first = "bunny_edit_median/first", firstFailing = "bunny_edit_failing_median/first";
    if (g_cpu.count(first) && g_cpu.count(firstFailing))
      std::printf("  first update: %.1f ms CPU (%.1f wall); with the 3 failed placements %.1f ms CPU (%.1f wall), %.2fx\n",
                  g_cpu[first], g_ms[first], g_cpu[firstFailing], g_ms[firstFailing], g_cpu[firstFailing] / g_cpu[first]);
  }
  if (g_cpu.count("bunny_scene50"))
    std::printf("bunny, 50 placements from scratch: %.1f ms CPU (%.1f wall)\n", g_cpu["bunny_scene50"], g_ms["bunny_scene50"]);
}

}  // namespace

int main(int argc, char** argv) { return jz::bench::runBenchmarks(argc, argv, printTable); }

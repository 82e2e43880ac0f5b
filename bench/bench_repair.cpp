// Mesh repair (surface/mesh_repair.h, docs/repair.md) on meshes with defects:
//   repair/<mesh>   surface::repairMesh on the mesh's triangles, and beside it, measured in the
//                   same run, reading the same mesh without repair (parse + half-edge build):
//                   vs_read = repair time / read time
// Counters, measured once per mesh before timing: of 200 random placements (a face drawn by
// area, random barycentric weights, one of eye1 eye2 nose mouth, scale 3-10% of the bounding
// box diagonal, random rotation), the share refused for a defect of the mesh on the mesh as it
// is (refused_before, %) and at the same surface points after repair (refused_after, %); the
// cuts after repair (cut_after, %) and, of those, the results that are no 2-manifold or whose
// boundary loops did not grow by the pattern's loops (bad_after: must be 0).
// Meshes: the defect meshes of tests/data, and, when JZ_SHARED_MESHES holds them, the bull and the
// bunny with scan-like damage done here (seeded, see damage()) and the teapot (open seams).
// Run: build/bench/bench_repair --benchmark_min_time=0.2   (a table at the end); with
// JZ_BENCH_DUMP=DIR it also writes the meshes it made there (for `jianzhi repair`, `jianzhi info`).
#include <benchmark/benchmark.h>

#include <chrono>
#include <cstdlib>
#include <cstdio>
#include <fstream>
#include <map>
#include <random>
#include <set>

#include "bench_main.h"
#include "bench_meshes.h"
#include "core/error.h"
#include "io/mesh_io.h"
#include "io/obj_reader.h"
#include "io/repaired_anchors.h"
#include "scene/place_pattern.h"
#include "surface/input_mesh.h"
#include "surface/mesh_repair.h"
#include "surface/topology.h"

namespace {

using namespace jz;
using Tri = std::array<int, 3>;

struct Soup {
  std::vector<Vec3> positions;
  std::vector<Tri> triangles;
};

Soup readObj(const std::filesystem::path& p) {
  std::ifstream f(p, std::ios::binary);
  const std::string bytes((std::istreambuf_iterator<char>(f)), std::istreambuf_iterator<char>());
  io::RawMesh raw = io::parseObj(bytes, p.string());
  return {std::move(raw.positions), std::move(raw.triangles)};
}

// Scan-like damage (seeded): 2% of the faces repeated (every other one reversed), 0.5% split by
// a zero-area cap (a vertex at an edge's midpoint as round-off puts it), 20 fins (a triangle on
// an edge), 10 pinched tetrahedra (touching the surface at one vertex), 0.3% of the faces
// flipped.
Soup damage(Soup s, unsigned seed) {
  std::mt19937 rng(seed);
  auto& P = s.positions;
  auto& T = s.triangles;
  const std::size_t F = T.size();
  std::uniform_int_distribution<std::size_t> face(0, F - 1);
  std::set<std::size_t> touched;
  auto fresh = [&] {
    for (;;) {
      const std::size_t f = face(rng);
      if (touched.insert(f).second) return f;
    }
  };
  double edge = 0;
  for (std::size_t f = 0; f < F; f += 97) edge += glm::length(P[T[f][1]] - P[T[f][0]]);
  edge /= double((F + 96) / 97);
  for (std::size_t i = 0; i < F / 200; ++i) {  // caps
    const std::size_t f = fresh();
    const Tri t = T[f];
    const int m = int(P.size());
    P.push_back(0.5 * (P[t[0]] + P[t[1]]));
    T[f] = {t[0], m, t[2]};
    T.push_back({m, t[1], t[2]});
    T.push_back({t[0], t[1], m});
  }
  for (int i = 0; i < 20; ++i) {  // fins
    const Tri t = T[fresh()];
    const Vec3 a = P[t[0]], b = P[t[1]], c = P[t[2]];
    const Vec3 n = glm::normalize(glm::cross(b - a, c - a));
    P.push_back(0.5 * (a + b) + 0.7 * edge * n);
    T.push_back({t[0], t[1], int(P.size()) - 1});
  }
  for (int i = 0; i < 10; ++i) {  // pinched tetrahedra, outside the surface at a vertex
    const Tri t = T[fresh()];
    const Vec3 a = P[t[0]], b = P[t[1]], c = P[t[2]];
    const Vec3 n = glm::normalize(glm::cross(b - a, c - a));
    const Vec3 u = glm::normalize(b - a), w = glm::cross(n, u);
    const int v = t[0], q = int(P.size());
    P.push_back(a + 0.5 * edge * (n + u));
    P.push_back(a + 0.5 * edge * (n - 0.5 * u + w));
    P.push_back(a + 0.5 * edge * (n - 0.5 * u - w));
    for (const Tri& k : std::vector<Tri>{{v, q + 1, q}, {v, q + 2, q + 1}, {v, q, q + 2}, {q, q + 1, q + 2}}) T.push_back(k);
  }
  for (std::size_t i = 0; i < F / 50; ++i) {  // duplicates
    const Tri t = T[face(rng)];
    T.push_back(i % 2 ? Tri{t[0], t[2], t[1]} : t);
  }
  for (std::size_t i = 0; i < F * 3 / 1000; ++i) {  // flips
    Tri& t = T[fresh()];
    std::swap(t[1], t[2]);
  }
  return s;
}

struct Case {
  Soup file, repaired;
  surface::MeshRepairReport report;
  std::size_t tries = 0, refusedBefore = 0, refusedAfter = 0, cutAfter = 0, badAfter = 0;
  std::string leftover;
};

std::map<std::string, std::unique_ptr<Case>> g_cases;
std::map<std::string, std::pair<double, double>> g_times;  // repair ms, read ms

// The share of random placements refused for a defect, before and after, at the same points.
void measureRefusals(Case& c, unsigned seed) {
  const surface::Mesh before = surface::buildInputMesh(c.file.positions, c.file.triangles);
  const surface::Mesh after = surface::buildInputMesh(c.repaired.positions, c.repaired.triangles);
  const io::FaceRenumbering map(before, after, c.report.faceOrigin);
  const double diag = before.bounds().diagonal();
  std::vector<double> cumulative;
  double total = 0;
  for (std::size_t f = 0; f < before.faceCount(); ++f) cumulative.push_back(total += before.faceArea(surface::FaceId(f)));
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(0, 1);
  const char* patterns[] = {"eye1", "eye2", "nose", "mouth"};
  const std::size_t loopsAfter = surface::analyzeTopology(after).boundaryLoops;
  for (int i = 0; i < 200; ++i) {
    const double pick = u(rng) * total;
    const auto f = surface::FaceId(std::lower_bound(cumulative.begin(), cumulative.end(), pick) - cumulative.begin());
    double b0 = u(rng), b1 = u(rng);
    if (b0 + b1 > 1) b0 = 1 - b0, b1 = 1 - b1;
    const scene::SurfaceAnchor a{std::min<surface::FaceId>(f, surface::FaceId(before.faceCount() - 1)),
                                 Vec3(b0, b1, 1 - b0 - b1)};
    scene::Placement p;
    p.pattern = patterns[i % 4];
    p.scale = (0.03 + 0.07 * u(rng)) * diag;
    p.rotationDeg = 360 * u(rng);
    ++c.tries;
    try {
      scene::placePattern(before, p, a);
    } catch (const Error& e) {
      c.refusedBefore += e.code() == ErrorCode::MeshDefect;
    }
    try {
      const scene::PlaceResult r = scene::placePattern(after, p, map.toRepaired(a));
      ++c.cutAfter;
      const auto t = surface::analyzeTopology(r.cut.mesh);
      if (!t.isManifold() || t.boundaryLoops != loopsAfter + r.report.patternLoops) ++c.badAfter;
    } catch (const Error& e) {
      if (e.code() == ErrorCode::MeshDefect) {
        ++c.refusedAfter;
        if (c.leftover.empty()) c.leftover = e.what();
      }
    }
  }
}

// JZ_BENCH_DUMP=DIR writes each mesh as the bench made it (DIR/<name>.obj), for `jianzhi repair`.
void dump(const std::string& name, const Soup& s) {
  const char* dir = std::getenv("JZ_BENCH_DUMP");
  if (!dir) return;
  std::ofstream f(std::filesystem::path(dir) / (name.substr(0, name.rfind(".obj")) + ".obj"));
  f.precision(17);
  for (const Vec3& p : s.positions) f << "v " << p.x << ' ' << p.y << ' ' << p.z << '\n';
  for (const Tri& t : s.triangles) f << "f " << t[0] + 1 << ' ' << t[1] + 1 << ' ' << t[2] + 1 << '\n';
}

Case& getCase(const std::string& name, const std::function<Soup()>& make) {
  auto& c = g_cases[name];
  if (c) return *c;
  c = std::make_unique<Case>();
  c->file = make();
  dump(name, c->file);
  c->repaired = c->file;
  c->report = surface::repairMesh(c->repaired.positions, c->repaired.triangles);
  measureRefusals(*c, 1234);
  return *c;
}

void BM_Repair(benchmark::State& state, const std::string& name, const std::function<Soup()>& make) {
  Case* c = nullptr;
  try {
    c = &getCase(name, make);
  } catch (const std::exception& e) {
    state.SkipWithError(e.what());
    return;
  }
  using Clock = std::chrono::steady_clock;
  double repairMs = 0, readMs = 0;
  std::size_t n = 0;
  for (auto _ : state) {
    Soup s = c->file;
    auto t0 = Clock::now();
    benchmark::DoNotOptimize(surface::buildInputMesh(s.positions, s.triangles));
    auto t1 = Clock::now();
    const auto r = surface::repairMesh(s.positions, s.triangles);
    auto t2 = Clock::now();
    benchmark::DoNotOptimize(r.edits.size());
    readMs += std::chrono::duration<double, std::milli>(t1 - t0).count();
    repairMs += std::chrono::duration<double, std::milli>(t2 - t1).count();
    ++n;
  }
  g_times[name] = {repairMs / double(n), readMs / double(n)};
  state.counters["faces"] = double(c->file.triangles.size());
  state.counters["vs_read"] = readMs > 0 ? repairMs / readMs : 0;
  state.counters["refused_before"] = 100.0 * double(c->refusedBefore) / double(c->tries);
  state.counters["refused_after"] = 100.0 * double(c->refusedAfter) / double(c->tries);
  state.counters["cut_after"] = 100.0 * double(c->cutAfter) / double(c->tries);
  state.counters["bad_after"] = double(c->badAfter);
}

std::function<Soup()> testData(const std::string& file) {
  return [file] { return readObj(std::filesystem::path(JZ_TEST_DATA) / file); };
}

std::function<Soup()> damaged(const std::string& file, unsigned seed) {
  return [file, seed] {
    const auto p = bench::sharedMesh(file);
    if (!p) throw std::runtime_error("../shared/meshes/" + file + " is not there");
    return damage(readObj(*p), seed);
  };
}

std::function<Soup()> shared(const std::string& file) {
  return [file] {
    const auto p = bench::sharedMesh(file);
    if (!p) throw std::runtime_error("../shared/meshes/" + file + " is not there");
    return readObj(*p);
  };
}

const int registered = [] {
  for (const char* f : {"cgal_degtri_sliding.obj", "defect_fin.obj", "defect_pinch.obj", "defect_faces.obj",
                        "defect_cow.obj", "repair_duplicates.obj", "repair_zero_area.obj", "repair_pinch.obj",
                        "repair_shared_face.obj", "repair_fin.obj", "repair_flipped.obj"})
    benchmark::RegisterBenchmark((std::string("repair/") + f).c_str(), BM_Repair, std::string(f), testData(f))
        ->Unit(benchmark::kMillisecond);
  benchmark::RegisterBenchmark("repair/damaged_bull", BM_Repair, std::string("damaged_bull"),
                               damaged("cgal_bull.obj", 7))
      ->Unit(benchmark::kMillisecond);
  benchmark::RegisterBenchmark("repair/damaged_bunny00", BM_Repair, std::string("damaged_bunny00"),
                               damaged("cgal_bunny00.obj", 11))
      ->Unit(benchmark::kMillisecond);
  benchmark::RegisterBenchmark("repair/teapot", BM_Repair, std::string("teapot"), shared("npm_teapot.obj"))
      ->Unit(benchmark::kMillisecond);
  return 0;
}();

// The figures of this run side by side.
void printTable() {
  std::printf("\n%-24s %8s %9s %9s %8s %8s %8s %6s  %s\n", "mesh", "faces", "repair_ms", "read_ms", "before%",
              "after%", "cut%", "bad", "what repair did");
  for (const auto& [name, c] : g_cases) {
    const auto t = g_times[name];
    std::printf("%-24s %8zu %9.2f %9.2f %8.1f %8.1f %8.1f %6zu  %s\n", name.c_str(), c->file.triangles.size(), t.first,
                t.second, 100.0 * double(c->refusedBefore) / double(c->tries),
                100.0 * double(c->refusedAfter) / double(c->tries), 100.0 * double(c->cutAfter) / double(c->tries),
                c->badAfter, c->report.summary().c_str());
    if (!c->report.left.empty()) std::printf("%-24s left: %s\n", "", c->report.left.summary().c_str());
    if (!c->leftover.empty()) std::printf("%-24s first refusal after: %s\n", "", c->leftover.c_str());
  }
}

}  // namespace

int main(int argc, char** argv) { return jz::bench::runBenchmarks(argc, argv, printTable); }

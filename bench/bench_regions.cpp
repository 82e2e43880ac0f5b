// Regions of §4.2 at a fixed region size on icospheres of 20k / 82k / 330k / 1.3M
// faces: the region spans the same number of faces on every mesh (its size in model units
// shrinks with the edge length), so its cost should not grow with the mesh.
//   strip      central line of 40 edge lengths, width 12 edge lengths (Euclidean / geodesic)
//   boundary   closed loop of radius 15 edge lengths, flood fill from its centre
//   circle     §4.1 circle of radius 15 edge lengths, Euclidean against geodesic (heat method)
//   stage      a placement's whole region stage on the 75k-face bunny (JZ_SHARED_MESHES):
//              grow, fill holes, defect check, canonical order, topology, for regions of
//              about 2k / 9.5k / 20k faces; counters give each part's CPU ms
//   geodesic   a geodesic circle (the heat method, surface/geodesic_distance.h) on the
//              bunnies tests/data/npm_bunny.obj (0) and JZ_SHARED_MESHES/cgal_bunny00.obj (1),
//              radius 0.1 / 0.2 of the bounding diagonal (state.range(1) = 10 / 20)
// Counters: region faces, ns per region face, and vs_20k: the time over the 20k-face mesh's,
// measured in the same run. The geodesic strip and circle also report, measured in the same
// run, the Euclidean growth of the same region (euclid_ms) and the ratio geodesic / Euclidean.
// The ratios use this thread's CPU time (the machine is shared). Run:
//   build/bench/bench_regions --benchmark_min_time=0.1
#include <benchmark/benchmark.h>

#include <chrono>
#include <ctime>
#include <cmath>
#include <map>
#include <memory>

#include "bench_scenes.h"
#include "io/mesh_io.h"
#include "surface/boundary_region.h"
#include "surface/geodesic_distance.h"
#include "surface/primitives.h"
#include "surface/region_defects.h"
#include "surface/strip_region.h"
#include "surface/surface_curve.h"
#include "surface/triangle_geometry.h"

namespace {

using namespace jz;

struct Case {
  surface::Mesh mesh;
  double h = 0;  // mean edge length
  surface::SurfacePoint centre;
  surface::SurfaceCurve line;  // open, for strips
  surface::SurfaceCurve loop;  // closed, for boundaries
};

Vec3 onSphere(double lat, double lon) {
  return {std::cos(lat) * std::cos(lon), std::sin(lat), std::cos(lat) * std::sin(lon)};
}

Case& getCase(int level) {
  static std::map<int, std::unique_ptr<Case>> cache;
  auto& c = cache[level];
  if (c) return *c;
  c = std::make_unique<Case>();
  c->mesh = surface::makeIcosphere(level);
  const surface::Mesh& m = c->mesh;
  c->h = std::sqrt(16.0 * kPi / (std::sqrt(3.0) * double(m.faceCount())));  // equilateral faces of area 4 pi / F
  // The face under (1, 0, 0), by a walk from face 0 (setup, not timed).
  surface::FaceId f = 0;
  const Vec3 target(1, 0, 0);
  for (bool moved = true; moved;) {
    moved = false;
    const auto p = m.facePositions(f);
    double d = surface::pointTriangleDistance(target, p[0], p[1], p[2]);
    for (surface::FaceId g : m.faceNeighbors(f)) {
      const auto q = m.facePositions(g);
      const double e = surface::pointTriangleDistance(target, q[0], q[1], q[2]);
      if (e < d) d = e, f = g, moved = true;
    }
  }
  c->centre = surface::locateNear(m, f, target, c->h);
  std::vector<Vec3> line, loop;
  const double len = 40 * c->h, r = 15 * c->h;
  for (int i = 0; i <= 200; ++i) line.push_back(onSphere(0.1 * len * std::sin(6.0 * i / 200), -0.5 * len + len * i / 200));
  for (int i = 0; i < 400; ++i) {
    const double a = 2 * kPi * i / 400;
    loop.push_back(glm::normalize(Vec3(1, r * std::sin(a), r * std::cos(a))));
  }
  // Spline samples projected to the surface, then located as a resolved stroke would be.
  auto project = [&](std::vector<Vec3> pts) {
    surface::SurfacePoint s = c->centre;
    for (std::size_t i = 0; i < pts.size(); ++i) {
      const double reach = i == 0 ? glm::length(pts[0] - c->centre.position) + 2 * c->h : 4 * c->h;
      s = surface::locateNear(m, s.face, pts[i], reach);
      pts[i] = s.position;
    }
    return pts;
  };
  c->line = surface::locatePolyline(m, c->centre.face, project(line), false, 1e-9);
  c->loop = surface::locatePolyline(m, c->centre.face, project(loop), true, 1e-9);
  return *c;
}

// This thread's CPU time: on a shared machine the wall clock also counts other processes.
double threadCpuMs() {
  timespec t{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return 1e3 * double(t.tv_sec) + 1e-6 * double(t.tv_nsec);
}

// Mean CPU time of op on level, repeated n times (for ratios measured in the same run; the
// region code is single-threaded, so CPU time is its cost, whatever else the machine runs).
template <class Op>
double meanMs(Op op, int level, int n) {
  const Case& c = getCase(level);
  const double t0 = threadCpuMs();
  for (int i = 0; i < n; ++i) op(c);
  return (threadCpuMs() - t0) / n;
}

// Counter vs_20k: this mesh's time over the 20k-face mesh's for the same region size, both
// measured here, one after the other.
template <class Op>
void ratioToSmallest(benchmark::State& state, Op op) {
  const int level = int(state.range(0));
  const int n = 5;
  state.counters["vs_20k"] = meanMs(op, level, n) / meanMs(op, 5, n);
}

void setCounters(benchmark::State& state, std::size_t faces, const Case& c) {
  state.counters["mesh_faces"] = double(c.mesh.faceCount());
  state.counters["region_faces"] = double(faces);
  state.counters["ns_per_region_face"] = benchmark::Counter(
      double(faces), benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
}

void BM_Strip(benchmark::State& state) {
  const Case& c = getCase(int(state.range(0)));
  const auto dist = state.range(1) ? surface::RegionDistance::Geodesic : surface::RegionDistance::Euclidean;
  std::size_t faces = 0;
  for (auto _ : state) {
    const surface::StripRegion s = surface::growStripRegion(c.mesh, c.line, 12 * c.h, dist);
    faces = s.region.faces.size();
    benchmark::DoNotOptimize(faces);
  }
  setCounters(state, faces, c);
  ratioToSmallest(state, [&](const Case& k) {
    benchmark::DoNotOptimize(surface::growStripRegion(k.mesh, k.line, 12 * k.h, dist).region.faces.size());
  });
  if (dist == surface::RegionDistance::Geodesic) {
    // The same strip grown by Euclidean distance, measured here: what the heat method costs.
    const int level = int(state.range(0));
    auto grow = [&](surface::RegionDistance d) {
      return [d](const Case& k) {
        benchmark::DoNotOptimize(surface::growStripRegion(k.mesh, k.line, 12 * k.h, d).region.faces.size());
      };
    };
    const double e = meanMs(grow(surface::RegionDistance::Euclidean), level, 5);
    const double g = meanMs(grow(surface::RegionDistance::Geodesic), level, 5);
    state.counters["euclid_ms"] = e;
    state.counters["geodesic_ms"] = g;
    state.counters["geodesic_over_euclid"] = g / e;
  }
  state.SetLabel(state.range(1) ? "geodesic" : "euclidean");
}

void BM_Boundary(benchmark::State& state) {
  const Case& c = getCase(int(state.range(0)));
  std::size_t faces = 0;
  for (auto _ : state) {
    const surface::BoundaryRegion r = surface::fillInsideBoundary(c.mesh, c.loop, c.centre.face);
    faces = r.region.faces.size();
    benchmark::DoNotOptimize(faces);
  }
  setCounters(state, faces, c);
  ratioToSmallest(state, [&](const Case& k) {
    benchmark::DoNotOptimize(surface::fillInsideBoundary(k.mesh, k.loop, k.centre.face).region.faces.size());
  });
}

void BM_Circle(benchmark::State& state) {
  const Case& c = getCase(int(state.range(0)));
  const double radius = 15 * c.h;
  std::size_t faces = 0;
  double euclid = 0, geo = 0;
  for (auto _ : state) {
    const double t0 = threadCpuMs();
    const surface::Region e = surface::growRegionByDistance(c.mesh, c.centre, radius, surface::RegionDistance::Euclidean);
    const double t1 = threadCpuMs();
    const surface::Region g = surface::growRegionByDistance(c.mesh, c.centre, radius, surface::RegionDistance::Geodesic);
    const double t2 = threadCpuMs();
    euclid += t1 - t0;
    geo += t2 - t1;
    faces = g.faces.size();
    benchmark::DoNotOptimize(e.faces.size());
  }
  setCounters(state, faces, c);
  state.counters["euclid_ms"] = euclid / double(state.iterations());
  state.counters["geodesic_ms"] = geo / double(state.iterations());
  state.counters["geodesic_over_euclid"] = geo / euclid;
  ratioToSmallest(state, [&](const Case& k) {
    benchmark::DoNotOptimize(surface::growRegionByDistance(k.mesh, k.centre, 15 * k.h, surface::RegionDistance::Geodesic).faces.size());
  });
}

// The region stage of a circle placement (scene/place_pattern.cpp's growth step) on the bunny,
// about state.range(0) faces grown from a fixed face's centroid.
void BM_CircleStage(benchmark::State& state) {
  const surface::Mesh* m = bench::bunnyMesh();
  if (!m) {
    state.SkipWithError("JZ_SHARED_MESHES has no cgal_bunny00.obj");
    return;
  }
  const auto target = std::size_t(state.range(0));
  const surface::FaceId seed = surface::FaceId(m->faceCount() / 3);
  const auto p = m->facePositions(seed);
  const Vec3 centre = (p[0] + p[1] + p[2]) / 3.0;
  // The radius that grows about target faces (bisection; setup, not timed).
  double lo = 0, hi = m->bounds().diagonal();
  for (int i = 0; i < 40; ++i) {
    const double mid = 0.5 * (lo + hi);
    (surface::growCircularRegion(*m, seed, centre, mid).faces.size() < target ? lo : hi) = mid;
  }
  double parts[5] = {0, 0, 0, 0, 0};
  std::size_t faces = 0;
  bool disk = false;
  for (auto _ : state) {
    double t = threadCpuMs();
    auto lap = [&](int i) {
      const double now = threadCpuMs();
      parts[i] += now - t;
      t = now;
    };
    surface::Region r = surface::growCircularRegion(*m, seed, centre, hi);
    lap(0);
    surface::fillRegionHoles(*m, r, std::max<std::size_t>(8, r.faces.size() / 8));
    lap(1);
    benchmark::DoNotOptimize(surface::firstDefectVertex(*m, r));
    lap(2);
    surface::sortCanonically(*m, r.faces);
    lap(3);
    disk = surface::regionTopology(*m, r).isDisk();
    lap(4);
    faces = r.faces.size();
  }
  const double n = double(state.iterations());
  state.counters["region_faces"] = double(faces);
  state.counters["disk"] = disk;
  const char* names[5] = {"grow_ms", "holes_ms", "defects_ms", "sort_ms", "topology_ms"};
  double total = 0;
  for (int i = 0; i < 5; ++i) state.counters[names[i]] = parts[i] / n, total += parts[i] / n;
  state.counters["stage_ms"] = total;
}

// growRegionByDistance with RegionDistance::Geodesic on a bunny, from a fixed face's centroid
// (the heat method's patch, cotan system and two factorizations are most of it).
void BM_GeodesicCircle(benchmark::State& state) {
  static const std::optional<surface::Mesh> npm = io::readMesh(JZ_TEST_DATA "/npm_bunny.obj");
  const surface::Mesh* m = state.range(0) == 0 ? &*npm : bench::bunnyMesh();
  if (!m) {
    state.SkipWithError("JZ_SHARED_MESHES has no cgal_bunny00.obj");
    return;
  }
  const surface::FaceId seed = surface::FaceId(m->faceCount() / 3);
  const auto p = m->facePositions(seed);
  const surface::SurfacePoint centre{seed, Vec3(1.0 / 3), (p[0] + p[1] + p[2]) / 3.0};
  const double radius = 0.01 * double(state.range(1)) * m->bounds().diagonal();
  double ms = 0;
  std::size_t faces = 0;
  for (auto _ : state) {
    const double t0 = threadCpuMs();
    faces = surface::growRegionByDistance(*m, centre, radius, surface::RegionDistance::Geodesic).faces.size();
    ms += threadCpuMs() - t0;
    benchmark::DoNotOptimize(faces);
  }
  state.counters["mesh_faces"] = double(m->faceCount());
  state.counters["region_faces"] = double(faces);
  state.counters["cpu_ms"] = ms / double(state.iterations());
  state.SetLabel(state.range(0) == 0 ? "npm_bunny" : "cgal_bunny00");
}

}  // namespace

BENCHMARK(BM_GeodesicCircle)->ArgsProduct({{0, 1}, {10, 20}})->Unit(benchmark::kMillisecond);
BENCHMARK(BM_CircleStage)->Arg(2000)->Arg(9500)->Arg(20000)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Strip)->ArgsProduct({{5, 6, 7, 8}, {0, 1}})->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Boundary)->DenseRange(5, 8)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Circle)->DenseRange(5, 8)->Unit(benchmark::kMillisecond);
BENCHMARK_MAIN();

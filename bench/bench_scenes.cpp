#include "bench_scenes.h"

#include <ctime>
#include <optional>
#include <string>

#include "bench_meshes.h"
#include "geom2/polygon.h"
#include "io/mesh_io.h"
#include "mesh_checks.h"
#include "placements.h"
#include "pattern/pattern_registry.h"
#include "scene/engine.h"

namespace jz::bench {

double cpuMs() {
  timespec t{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
  return 1e3 * double(t.tv_sec) + 1e-6 * double(t.tv_nsec);
}

surface::Mesh sphereMesh(std::size_t faces) {
  const TriangleSoup s = icosphere(faces);
  std::vector<Vec3> p(s.positions.begin(), s.positions.end());
  std::vector<std::array<int, 3>> t;
  for (const auto& q : s.triangles) t.push_back({int(q.x), int(q.y), int(q.z)});
  return surface::Mesh::fromTriangles(p, t);
}

surface::FaceId topFace(const surface::Mesh& m) { return test::nearestFace(m, Vec3(0.013, 0.021, 1)); }

scene::Placement circularOfRadius(double radius) {
  scene::Placement p;
  p.pattern = "circular";
  pattern::PatternInput in;
  p.scale = radius / geom2::radiusAboutOrigin(pattern::buildPattern("circular", in));
  return p;
}

const surface::Mesh* bunnyMesh() {
  static const std::optional<surface::Mesh> m = []() -> std::optional<surface::Mesh> {
    if (const auto path = sharedMesh("cgal_bunny00.obj")) return io::readMesh(*path);
    return std::nullopt;
  }();
  return m ? &*m : nullptr;
}

scene::Placement randomPlacement(std::mt19937& rng, double diag) { return test::randomPlacement(rng, diag, 0.02, 0.03); }

void randomScene(const surface::Mesh& m, std::size_t n, std::mt19937& rng, scene::Scene& s,
                 std::vector<scene::SurfaceAnchor>& anchors) {
  scene::EngineOptions o;
  o.keepGoing = true;
  scene::Engine engine(m, o);
  const double diag = m.bounds().diagonal();
  while (s.placements.size() < n) {
    scene::Scene t = s;
    auto a = anchors;
    t.placements.push_back(randomPlacement(rng, diag));
    a.push_back({surface::FaceId(rng() % m.faceCount()), Vec3(1.0 / 3)});
    engine.update(t, a);
    if (engine.status().back().cut) s = t, anchors = a;
  }
}

void failingPlacements(const surface::Mesh& m, std::size_t n, std::mt19937& rng, scene::Scene& s,
                       std::vector<scene::SurfaceAnchor>& anchors) {
  scene::EngineOptions o;
  o.keepGoing = true;
  scene::Engine engine(m, o);  // one engine for every try: each update replaces the last try
  const double diag = m.bounds().diagonal();
  std::uniform_real_distribution<double> u(0, 1);
  const std::size_t want = s.placements.size() + n;
  while (s.placements.size() < want) {
    scene::Placement p = randomPlacement(rng, diag);
    p.scale = diag * (0.08 + 0.1 * u(rng));
    const scene::SurfaceAnchor a{surface::FaceId(rng() % m.faceCount()), Vec3(1.0 / 3)};
    scene::Scene one;
    one.placements = {p};
    engine.update(one, {a});
    const std::string why = engine.status()[0].error();
    if (!engine.status()[0].cut && (why.find("does not fit its surface region") != std::string::npos ||
                                    why.find("is not a disk") != std::string::npos))
      s.placements.push_back(p), anchors.push_back(a);
  }
}

}  // namespace jz::bench

// Trimming (§5.3, trim/cut_pattern.h and scene/place_pattern.h): the cut mesh is a 2-manifold,
// its boundary loops grow by the number of pattern loops, on a plane the removed area equals
// the pattern area, faces outside the region are bit-identical, the input is untouched.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "core/error.h"
#include "geom2/polygon.h"
#include "io/mesh_io.h"
#include "mesh_checks.h"
#include "param/chart_frame.h"
#include "param/lscm.h"
#include "pattern/pattern_registry.h"
#include "scene/place_pattern.h"
#include "surface/primitives.h"
#include "surface/topology.h"
#include "test_support.h"
#include "trim/cut_pattern.h"

using namespace jz;

namespace {

geom2::Loop regularPolygon(int n, double r, Vec2 c, double phase = 0.1) {
  geom2::Loop l;
  for (int i = 0; i < n; ++i) {
    const double a = phase + 2 * kPi * i / n;
    l.push_back(c + r * Vec2(std::cos(a), std::sin(a)));
  }
  return l;
}

std::vector<surface::FaceId> allFaces(const surface::Mesh& m) {
  std::vector<surface::FaceId> f(m.faceCount());
  for (std::size_t i = 0; i < f.size(); ++i) f[i] = surface::FaceId(i);
  return f;
}

surface::FaceId faceNear(const surface::Mesh& m, const Vec3& p) { return test::nearestFace(m, p); }

// Faces of `before` that are not in `region` appear unchanged (exact positions) in `after`.
void expectOutsideUntouched(const surface::Mesh& before, const surface::Mesh& after,
                            const std::vector<surface::FaceId>& region) {
  std::vector<char> inRegion(before.faceCount(), 0);
  for (auto f : region) inRegion[f] = 1;
  const auto afterKeys = test::faceKeys(after);
  std::size_t missing = 0;
  for (std::size_t f = 0; f < before.faceCount(); ++f) {
    if (inRegion[f]) continue;
    if (!std::binary_search(afterKeys.begin(), afterKeys.end(), test::faceKey(before, surface::FaceId(f)))) ++missing;
  }
  EXPECT_EQ(missing, 0u);
}

}  // namespace

TEST(CutPattern, PlaneRemovedAreaEqualsPatternArea) {
  const surface::Mesh grid = surface::makeGrid(16, 2.0, 0.3);
  param::Chart chart = param::computeLscm(grid, allFaces(grid));
  param::normalizeChart(grid, chart, param::ChartAnchor{0, Vec3(1.0 / 3)}, {});
  // Work in the chart's frame: put two polygons (one with a hole) around the chart centre.
  Vec2 centre(0);
  for (const Vec2& p : chart.uv) centre += p;
  centre /= double(chart.uv.size());
  geom2::PolygonSet set;
  set.push_back({regularPolygon(40, 0.3, centre + Vec2(-0.4, 0)), {}});
  geom2::Loop hole = regularPolygon(7, 0.1, centre + Vec2(0.45, 0.05));
  std::reverse(hole.begin(), hole.end());
  set.push_back({regularPolygon(23, 0.3, centre + Vec2(0.45, 0)), {hole}});
  const double patternArea = geom2::area(set);

  const surface::Mesh before = grid;
  const trim::CutResult cut = trim::cutPattern(grid, chart, set);
  EXPECT_NEAR(cut.removedArea, patternArea, 1e-9);
  EXPECT_NEAR(test::totalArea(cut.mesh), test::totalArea(grid) - patternArea, 1e-9);
  const auto topo = surface::analyzeTopology(cut.mesh);
  EXPECT_TRUE(topo.isManifold());
  EXPECT_EQ(topo.boundaryLoops, 1u + geom2::loopCount(set));
  // The island inside the holed polygon is a new component.
  EXPECT_EQ(topo.components, 2u);
  EXPECT_EQ(test::faceKeys(grid), test::faceKeys(before)) << "input mesh modified";
  EXPECT_EQ(cut.faceSource.size(), cut.mesh.faceCount());
}

TEST(CutPattern, FacesOutsideTheRegionAreBitIdentical) {
  const surface::Mesh sphere = surface::makeIcosphere(4);
  const surface::FaceId seed = faceNear(sphere, Vec3(0, 0, 1));
  scene::Placement p;
  p.pattern = "eye1";
  p.scale = 0.3;
  const scene::PlaceResult r = scene::placePattern(sphere, p, {seed, Vec3(1.0 / 3)}, {});
  expectOutsideUntouched(sphere, r.cut.mesh, r.chart.faces);
  const auto topo = surface::analyzeTopology(r.cut.mesh);
  EXPECT_TRUE(topo.isManifold());
  EXPECT_EQ(topo.boundaryLoops, r.report.patternLoops);
  EXPECT_GE(r.report.patternLoops, 3u);  // two crescents and the pupil
  // Face sources: untouched faces map to themselves, new faces to region faces.
  std::vector<char> inRegion(sphere.faceCount(), 0);
  for (auto f : r.chart.faces) inRegion[f] = 1;
  for (std::size_t f = 0; f < r.cut.mesh.faceCount(); ++f) {
    const auto src = r.cut.faceSource[f];
    if (!inRegion[src]) {
      EXPECT_EQ(test::faceKey(r.cut.mesh, surface::FaceId(f)), test::faceKey(sphere, src));
    }
  }
}

TEST(CutPattern, EyeOnAPlaneRemovesExactlyThePatternArea) {
  const surface::Mesh grid = surface::makeGrid(40, 4.0, 0.25);
  scene::Placement p;
  p.pattern = "eye1";
  p.scale = 1.0;
  p.rotationDeg = 20;
  const scene::PlaceResult r = scene::placePattern(grid, p, {faceNear(grid, Vec3(0.1, 0, 0)), Vec3(0.2, 0.5, 0.3)}, {});
  EXPECT_NEAR(r.report.chartScale, 1.0, 1e-9);
  EXPECT_NEAR(r.cut.removedArea, r.report.patternArea, 1e-6);
  EXPECT_NEAR(test::totalArea(grid) - test::totalArea(r.cut.mesh), r.report.patternArea, 1e-6);
  EXPECT_EQ(surface::analyzeTopology(r.cut.mesh).boundaryLoops, 1u + r.report.patternLoops);
}

TEST(CutPattern, RealMeshesStayManifold) {
  for (const char* file : {"npm_bunny.obj", "cgal_cow.obj", "cgal_head.obj"}) {
    const surface::Mesh m = io::readMesh(test::dataPath(file));
    const auto before = surface::analyzeTopology(m);
    const double diag = m.bounds().diagonal();
    int placed = 0;
    for (surface::FaceId seed : {10, 500, 1200, 2100}) {
      scene::Placement p;
      p.pattern = "eye1";
      p.scale = 0.08 * diag;
      try {
        const scene::PlaceResult r = scene::placePattern(m, p, {seed, Vec3(0.3, 0.3, 0.4)}, {});
        const auto t = surface::analyzeTopology(r.cut.mesh);
        EXPECT_TRUE(t.isManifold()) << file << " seed " << seed;
        EXPECT_EQ(t.boundaryLoops, before.boundaryLoops + r.report.patternLoops) << file << " seed " << seed;
        expectOutsideUntouched(m, r.cut.mesh, r.chart.faces);
        ++placed;
      } catch (const Error& e) {
        // Only the documented refusals are acceptable (e.g. a region over a mesh hole).
        EXPECT_TRUE(e.code() == ErrorCode::NotADisk || e.code() == ErrorCode::PatternDoesNotFit)
            << file << ": " << e.what();
      }
    }
    EXPECT_GE(placed, 2) << file;
  }
}

TEST(CutPattern, PatternLargerThanTheModelIsAClearError) {
  const surface::Mesh sphere = surface::makeIcosphere(3);
  scene::Placement p;
  p.pattern = "eye1";
  p.scale = 5.0;
  try {
    scene::placePattern(sphere, p, {0, Vec3(1.0 / 3)}, {});
    FAIL() << "expected an error";
  } catch (const Error& e) {
    EXPECT_EQ(e.code(), ErrorCode::PatternDoesNotFit);
    EXPECT_NE(std::string(e.what()).find("eye1"), std::string::npos) << e.what();
  }
}

TEST(CutPattern, PolygonCrossingTheChartBorderIsRefused) {
  const surface::Mesh grid = surface::makeGrid(8, 1.0);
  param::Chart chart = param::computeLscm(grid, allFaces(grid));
  param::normalizeChart(grid, chart, param::ChartAnchor{0, Vec3(1.0 / 3)}, {});
  geom2::PolygonSet set{{regularPolygon(12, 0.3, chart.uv[0]), {}}};
  EXPECT_FALSE(trim::patternFitProblem(chart, set, 0).empty());
  EXPECT_THROW(trim::cutPattern(grid, chart, set), Error);
}

TEST(CutPattern, MeshesWithHolesComponentsAndDegenerateFaces) {
  // Open meshes (boundary loops), several components, degenerate triangles: every cut that
  // is made keeps the mesh manifold and adds exactly the pattern's loops; refusals are the
  // documented ones.
  struct Case { const char* file; double scale; };
  for (const Case& c : {Case{"cgal_elephant-with-holes.obj", 0.05}, Case{"cgal_pig.obj", 0.06},
                        Case{"cgal_blobby_3cc.obj", 0.05}, Case{"cgal_degtri_sliding.obj", 0.2}}) {
    const surface::Mesh m = io::readMesh(test::dataPath(c.file));
    const auto before = surface::analyzeTopology(m);
    const double diag = m.bounds().diagonal();
    int placed = 0, tried = 0;
    for (std::size_t seed = 0; seed < m.faceCount(); seed += std::max<std::size_t>(1, m.faceCount() / 7)) {
      ++tried;
      scene::Placement p;
      p.pattern = "eye1";
      p.scale = c.scale * diag;
      try {
        const scene::PlaceResult r = scene::placePattern(m, p, {surface::FaceId(seed), Vec3(1.0 / 3)}, {});
        const auto t = surface::analyzeTopology(r.cut.mesh);
        EXPECT_TRUE(t.isManifold()) << c.file << " seed " << seed;
        EXPECT_EQ(t.boundaryLoops, before.boundaryLoops + r.report.patternLoops) << c.file << " seed " << seed;
        expectOutsideUntouched(m, r.cut.mesh, r.chart.faces);
        ++placed;
      } catch (const Error& e) {
        const bool degenerate = std::string(c.file) == "cgal_degtri_sliding.obj";
        EXPECT_TRUE(e.code() == ErrorCode::NotADisk || e.code() == ErrorCode::PatternDoesNotFit ||
                    (degenerate && e.code() == ErrorCode::MeshDefect))
            << c.file << ": " << e.what();
        if (e.code() == ErrorCode::MeshDefect) {
          EXPECT_NE(std::string(e.what()).find("defect of the input mesh at vertex"), std::string::npos) << e.what();
        }
      }
    }
    if (std::string(c.file) != "cgal_degtri_sliding.obj") {
      EXPECT_GE(placed, 2) << c.file << " of " << tried;
    }
  }
}

TEST(CutPattern, FailedPlacementLeavesTheMeshAsItWas) {
  surface::Mesh m = io::readMesh(test::dataPath("npm_bunny.obj"));
  const auto before = test::faceKeys(m);
  scene::Placement p;
  p.pattern = "eye1";
  p.scale = 100.0;  // far larger than the bunny
  std::vector<surface::FaceId> source;
  EXPECT_THROW(scene::placePatternInPlace(m, p, {100, Vec3(1.0 / 3)}, {}, &source), Error);
  EXPECT_TRUE(test::faceKeys(m) == before);
  p.scale = 1.0;
  p.params = {{"l_e", 99.0}};  // out of range
  EXPECT_THROW(scene::placePatternInPlace(m, p, {100, Vec3(1.0 / 3)}, {}, &source), Error);
  EXPECT_TRUE(test::faceKeys(m) == before);
}

TEST(CutPattern, APatternOverAHoleIsRefusedAfterTheRegionGrew) {
  // A sheet with a hole where the eye's right horn would go: growing the region cannot help,
  // so after the growth steps the placement fails with a message that says how far it grew.
  const surface::Mesh grid = surface::makeGrid(40, 4.0, 0.2);
  std::vector<std::array<int, 3>> kept;
  for (std::size_t f = 0; f < grid.faceCount(); ++f) {
    const auto p = grid.facePositions(surface::FaceId(f));
    if (glm::length((p[0] + p[1] + p[2]) / 3.0 - Vec3(0.45, 0, 0)) > 0.15) kept.push_back(grid.faceVertices(surface::FaceId(f)));
  }
  const surface::Mesh holed = surface::Mesh::fromTriangles(grid.positions(), kept);
  ASSERT_EQ(surface::analyzeTopology(holed).boundaryLoops, 2u);
  scene::Placement p;
  p.pattern = "eye1";
  try {
    scene::placePattern(holed, p, {faceNear(holed, Vec3(0.0, 0.0, 0)), Vec3(1.0 / 3)}, {});
    FAIL() << "expected PatternDoesNotFit";
  } catch (const Error& e) {
    EXPECT_EQ(e.code(), ErrorCode::PatternDoesNotFit);
    EXPECT_NE(std::string(e.what()).find("even at k"), std::string::npos) << e.what();
  }
  // Moved away from the hole, the same eye cuts cleanly.
  const scene::PlaceResult ok = scene::placePattern(holed, p, {faceNear(holed, Vec3(-1.0, 0.8, 0)), Vec3(1.0 / 3)}, {});
  EXPECT_EQ(surface::analyzeTopology(ok.cut.mesh).boundaryLoops, 2u + ok.report.patternLoops);
}

TEST(CutPattern, RegionAroundAHandleIsNotADisk) {
  // A torus: a region reaching around its hole has genus 1 and cannot be flattened.
  const surface::Mesh torus = surface::makeTorus(1.0, 0.3, 64, 24);
  const auto t = surface::analyzeTopology(torus);
  ASSERT_EQ(t.eulerCharacteristic(), 0);
  ASSERT_EQ(t.boundaryLoops, 0u);
  scene::Placement p;
  p.pattern = "eye1";
  p.scale = 3.2;  // radius ~1.6, region radius ~2.4: all of the torus but its far side
  try {
    scene::placePattern(torus, p, {faceNear(torus, Vec3(1.3, 0, 0)), Vec3(1.0 / 3)}, {});
    FAIL() << "expected NotADisk";
  } catch (const Error& e) {
    EXPECT_EQ(e.code(), ErrorCode::NotADisk) << e.what();
    EXPECT_NE(std::string(e.what()).find("not a disk"), std::string::npos) << e.what();
  }
  // A small eye on the same torus is fine.
  p.scale = 0.3;
  const scene::PlaceResult ok = scene::placePattern(torus, p, {faceNear(torus, Vec3(1.3, 0, 0)), Vec3(1.0 / 3)}, {});
  EXPECT_EQ(surface::analyzeTopology(ok.cut.mesh).boundaryLoops, ok.report.patternLoops);
}

TEST(CutPattern, EveryPatternOfTheLibraryCutsIntoAPlaneExactly) {
  // The whole pattern library through the pipeline: on a plane the removed area is the
  // pattern's area and each of its loops becomes a boundary loop.
  const surface::Mesh grid = surface::makeGrid(60, 5.0, 0.25);
  for (const auto& info : pattern::allPatterns()) {
    if (info.needsRegion) continue;  // crescent-region is laid into a drawn region (§4.2)
    scene::Placement p;
    p.pattern = info.id;
    if (info.takesPoints()) p.points = {{-0.6, -0.1}, {-0.2, 0.15}, {0.3, 0.05}, {0.6, -0.2}};
    const scene::PlaceResult r = scene::placePattern(grid, p, {faceNear(grid, Vec3(0.05, -0.1, 0)), Vec3(1.0 / 3)}, {});
    const auto t = surface::analyzeTopology(r.cut.mesh);
    EXPECT_TRUE(t.isManifold()) << info.id;
    EXPECT_EQ(t.boundaryLoops, 1u + r.report.patternLoops) << info.id;
    EXPECT_NEAR(r.cut.removedArea, r.report.patternArea, 1e-6) << info.id;
  }
}

namespace {

// A regular grid whose chart is exactly its xy coordinates: pattern vertices and edges can
// then land exactly on (or within round-off of) region vertices and edges.
struct ExactChart {
  surface::Mesh grid = surface::makeGrid(10, 2.0, 0.0);
  param::Chart chart;
  ExactChart() {
    chart = param::Chart::fromFaces(grid, allFaces(grid));
    chart.uv.resize(chart.vertices.size());
    for (std::size_t i = 0; i < chart.vertices.size(); ++i) {
      const Vec3 p = grid.position(chart.vertices[i]);
      chart.uv[i] = Vec2(p.x, p.y);
    }
  }
  void expectExactCut(const geom2::Loop& loop, const std::string& what) const {
    const geom2::PolygonSet set{{loop, {}}};
    const trim::CutResult cut = trim::cutPattern(grid, chart, set);
    const auto t = surface::analyzeTopology(cut.mesh);
    EXPECT_TRUE(t.isManifold()) << what;
    EXPECT_EQ(t.boundaryLoops, 2u) << what;
    EXPECT_NEAR(test::totalArea(grid) - test::totalArea(cut.mesh), geom2::area(set), 1e-12) << what;
  }
};

}  // namespace

TEST(CutPattern, PatternVerticesOnOrNearRegionVerticesAndEdges) {
  // Found in review: with inexact intersections CGAL snapped crossings onto nearby vertices
  // and rerouted pattern edges (holes 14% too small, yet manifold).
  const ExactChart ec;
  ec.expectExactCut({{-0.4, -0.4}, {0.4, -0.4}, {0.4, 0.4}, {-0.4, 0.4}}, "square on grid vertices");
  ec.expectExactCut({{-0.3, -0.3}, {0.3, -0.3}, {0.3, 0.3}, {-0.3, 0.3}}, "square on edge midpoints");
  ec.expectExactCut({{0, -0.4}, {0.4, 0}, {0, 0.4}, {-0.4, 0}}, "diamond on diagonals");
  ec.expectExactCut({{0, 0}, {0.3, 0.0}, {0.1, 0.5}}, "triangle on a vertex and an edge");
  for (int k = 0; k < 720; k += 7)
    for (double r : {0.2, 0.2 * std::sqrt(2.0), 0.3})
      for (int nv : {3, 4, 6}) {
        geom2::Loop l;
        for (int i = 0; i < nv; ++i) {
          const double a = k * 2 * kPi / 720.0 + 2 * kPi * i / nv;
          l.push_back(Vec2(r * std::cos(a), r * std::sin(a)));
        }
        ec.expectExactCut(l, "polygon k=" + std::to_string(k) + " r=" + std::to_string(r) + " n=" + std::to_string(nv));
      }
  for (double eps : {1e-17, 1e-15, 1e-12, 1e-8})
    ec.expectExactCut({{-0.4 + eps, -0.4 + eps}, {0.4 - eps, -0.4 + eps / 2}, {0.4 + eps, 0.4 - eps}, {-0.4 - eps / 3, 0.4 + eps}},
                      "near-coincident vertices eps=" + std::to_string(eps));
}

TEST(CutPattern, APatternTouchingTheRegionBorderIsRefused) {
  // Found in review: a pattern vertex on an inner border edge split it and cracked the mesh.
  const surface::Mesh grid = surface::makeGrid(10, 2.0, 0.0);
  std::vector<surface::FaceId> faces;
  for (std::size_t f = 0; f < grid.faceCount(); ++f) {
    const auto p = grid.facePositions(surface::FaceId(f));
    const Vec3 c = (p[0] + p[1] + p[2]) / 3.0;
    if (std::abs(c.x) < 0.6 && std::abs(c.y) < 0.6) faces.push_back(surface::FaceId(f));
  }
  param::Chart chart = param::Chart::fromFaces(grid, faces);
  chart.uv.resize(chart.vertices.size());
  for (std::size_t i = 0; i < chart.vertices.size(); ++i)
    chart.uv[i] = Vec2(grid.position(chart.vertices[i]).x, grid.position(chart.vertices[i]).y);
  for (const geom2::Loop& l : {geom2::Loop{{-0.2, -0.2}, {0.5, -0.1}, {0.6, 0.1}, {-0.2, 0.2}},   // on an edge
                               geom2::Loop{{-0.2, -0.2}, {0.3, -0.2}, {0.6, 0.6}, {-0.2, 0.2}}}) {  // on a vertex
    const geom2::PolygonSet set{{l, {}}};
    EXPECT_FALSE(trim::patternFitProblem(chart, set, 0).empty());
    EXPECT_THROW(trim::cutPattern(grid, chart, set), Error);
  }
}

// The chart policy's calibration asks about a chart at several scales through one ChartFit:
// the same answer and message as patternFitProblem of the scaled chart, fits and refusals
// (outside, crossing the border, too close to it) alike.
TEST(CutPattern, AChartFitAnswersForAScaledChartAsAFreshCheck) {
  const surface::Mesh grid = surface::makeGrid(12, 2.0, 0.3);
  param::Chart chart = param::computeLscm(grid, allFaces(grid));
  param::normalizeChart(grid, chart, param::ChartAnchor{grid.faceCount() / 2, Vec3(1.0 / 3)}, {});
  const trim::ChartFit fit(chart);
  std::size_t fits = 0, refusals = 0;
  for (double scale : {0.31, 0.8, 1.0, std::exp(0.07), 1.9, 3.7}) {
    param::Chart scaled = chart;
    for (Vec2& p : scaled.uv) p *= scale;
    for (double r : {0.05, 0.3, 0.6, 0.9, 1.2})
      for (const Vec2& c : {Vec2(0), Vec2(0.4, -0.2), Vec2(-0.7, 0.6)})
        for (double clearance : {0.0, 0.02, 0.2}) {
          const geom2::PolygonSet set{{regularPolygon(17, r, c), {regularPolygon(9, 0.4 * r, c, 0.3)}}};
          const std::string want = trim::patternFitProblem(scaled, set, clearance);
          EXPECT_EQ(fit.problem(set, clearance, scale), want) << "scale " << scale << " r " << r;
          (want.empty() ? fits : refusals) += 1;
        }
    // A pattern through the scaled chart's own vertices (between triangles, on its border).
    geom2::Loop through;
    for (std::size_t i = 0; i < scaled.uv.size(); i += scaled.uv.size() / 7) through.push_back(scaled.uv[i]);
    const geom2::PolygonSet set{{through, {}}};
    EXPECT_EQ(fit.problem(set, 0.0, scale), trim::patternFitProblem(scaled, set, 0.0));
  }
  EXPECT_GT(fits, 20u);
  EXPECT_GT(refusals, 20u);
}

TEST(CutPattern, EveryPatternOnARegularGridAtManyAnglesAndAnchors) {
  // An unjittered grid makes slivers in the chart's convex-hull fill, which must not be taken
  // for region faces: the region is decided by border parity.
  const surface::Mesh grid = surface::makeGrid(40, 4.0, 0.0);
  const std::size_t loops0 = surface::analyzeTopology(grid).boundaryLoops;
  const double area0 = test::totalArea(grid);
  for (const auto& info : pattern::allPatterns()) {
    if (info.needsRegion) continue;
    for (int rot : {0, 45, 90, 135}) {
      for (const Vec3 bary : {Vec3(1, 0, 0), Vec3(0.5, 0.5, 0), Vec3(0, 0.5, 0.5)}) {
        scene::Placement p;
        p.pattern = info.id;
        p.rotationDeg = rot;
        p.scale = 0.4;
        if (info.takesPoints()) p.points = {{-0.6, -0.1}, {-0.2, 0.15}, {0.3, 0.05}, {0.6, -0.2}};
        const scene::PlaceResult r = scene::placePattern(grid, p, {40 * 20 * 2 + 20 * 2, bary}, {});
        const auto t = surface::analyzeTopology(r.cut.mesh);
        EXPECT_TRUE(t.isManifold()) << info.id << " rot " << rot;
        EXPECT_EQ(t.boundaryLoops, loops0 + r.report.patternLoops) << info.id << " rot " << rot;
        EXPECT_NEAR(area0 - test::totalArea(r.cut.mesh), r.report.patternArea, 1e-9) << info.id << " rot " << rot;
      }
    }
  }
}

TEST(CutPattern, RandomPlacementsOnRealMeshesNeverBreakTheMesh) {
  // Random patterns, anchors, scales and rotations (fixed seed). Every placement either
  // cuts a manifold mesh with exactly the pattern's loops added, or is refused with one of
  // the documented user errors; never an internal error. (Fuzzing like this found charts
  // that wrap around a branch point.)
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(0, 1);
  for (const char* file : {"npm_bunny.obj", "cgal_cow.obj", "cgal_head.obj"}) {
    const surface::Mesh m = io::readMesh(test::dataPath(file));
    const std::size_t loops0 = surface::analyzeTopology(m).boundaryLoops;
    const double diag = m.bounds().diagonal();
    int cut = 0;
    for (int it = 0; it < 40; ++it) {
      const auto& pats = pattern::allPatterns();
      const auto& info = pats[rng() % pats.size()];
      if (info.needsRegion) continue;
      scene::Placement p;
      p.pattern = info.id;
      p.scale = diag * (0.01 + 0.1 * u(rng));
      p.rotationDeg = 360 * u(rng);
      if (info.takesPoints()) p.points = {{-0.6, -0.1}, {-0.2, 0.15}, {0.3, 0.05}, {0.6, -0.2}};
      const double a = u(rng), b = u(rng) * (1 - a);
      const scene::SurfaceAnchor anchor{surface::FaceId(rng() % m.faceCount()), Vec3(a, b, 1 - a - b)};
      try {
        const scene::PlaceResult r = scene::placePattern(m, p, anchor, {});
        const auto t = surface::analyzeTopology(r.cut.mesh);
        EXPECT_TRUE(t.isManifold()) << file << " " << p.pattern << " face " << anchor.face;
        EXPECT_EQ(t.boundaryLoops, loops0 + r.report.patternLoops) << file << " " << p.pattern << " face " << anchor.face;
        ++cut;
      } catch (const Error& e) {
        EXPECT_TRUE(e.code() == ErrorCode::NotADisk || e.code() == ErrorCode::PatternDoesNotFit)
            << file << " " << p.pattern << ": " << e.what();
      }
    }
    EXPECT_GE(cut, 20) << file;
  }
}

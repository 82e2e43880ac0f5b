// Inputs the fuzz targets (fuzz/) found to crash or to reach undefined behaviour, fed to the
// code they broke. Each file is also in the target's seed corpus (fuzz/corpus/<target>/), so
// `tools/jz fuzz` starts from it. Undefined behaviour such as an overflowing float-to-int
// conversion is silent in a plain build: `tools/jz test --sanitize` (UBSan) is where these
// tests fail if the bug comes back; the properties asserted here hold in both builds.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <iterator>
#include <limits>
#include <map>
#include <string>

#include "core/error.h"
#include "geom2/boolean.h"
#include "geom2/polygon.h"
#include "geom2/predicates.h"
#include "geom2/triangle_locator.h"
#include "io/mesh_io.h"
#include "io/svg_reader.h"
#include "pattern/named_patterns.h"
#include "pattern/pattern_registry.h"
#include "pattern/svg_design.h"
#include "pattern/svg_pattern.h"
#include "scene/engine.h"
#include "surface/primitives.h"
#include "surface/topology.h"
#include "test_support.h"

using namespace jz;

namespace {

std::string corpusFile(const std::string& target, const std::string& name) {
  std::ifstream in(std::string(JZ_SOURCE_DIR) + "/fuzz/corpus/" + target + "/" + name, std::ios::binary);
  EXPECT_TRUE(in) << target << "/" << name;
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

// fuzz_svg_path's input: byte 0 picks the grammar (0 = path data), the rest is the text.
pattern::SvgDesign pathDesign(const std::string& input) {
  pattern::SvgDesign d;
  d.source = "fuzz.svg";
  pattern::SvgShape shape;
  shape.element = "path";
  shape.line = 1;
  shape.subpaths = pattern::parsePathData(std::string_view(input).substr(1), "fuzz.svg:1");
  for (auto& sp : shape.subpaths) sp.closed = true;
  d.shapes.push_back(shape);
  return d;
}

}  // namespace

// An arc with radii 5 and 5e30: its step estimate (1.3e15) overflowed the conversion to int
// in the sampler (pattern/svg_pattern.cpp, UBSan: "outside the range of representable values
// of type 'int'"). Now it is clamped to the cap first; the region is built or refused.
TEST(FuzzRegressions, SvgArcWithAHugeRadiusIsSampledOrRefused) {
  const std::string input = corpusFile("svg_path", "huge_arc_radius");
  ASSERT_GT(input.size(), 1u);
  ASSERT_EQ(input[0], '\0');
  const pattern::SvgDesign d = pathDesign(input);
  ASSERT_EQ(d.shapes.size(), 1u);
  bool hasHugeArc = false;
  for (const auto& sp : d.shapes[0].subpaths)
    for (const auto& s : sp.segments)
      hasHugeArc |= s.kind == pattern::PathSegment::Kind::Arc && std::max(s.radii.x, s.radii.y) > 1e29;
  EXPECT_TRUE(hasHugeArc) << "the input no longer parses to the arc that broke the sampler";
  try {
    const geom2::PolygonSet r = pattern::designRegion(d, 1e-3 * 1410);
    for (const auto& p : r)
      for (const Vec2& q : p.outer) EXPECT_TRUE(std::isfinite(q.x) && std::isfinite(q.y));
  } catch (const Error& e) {
    EXPECT_TRUE(e.isUserError()) << e.what();
  }
}

// fuzz_place_cut: a placement built in code with region k = 0 (scene files hold k to [1, 10],
// scenes built in code were not checked) reached the assertion "geodesic distance needs sources
// and a radius" (a bug-class error, exit 1). The engine now refuses it as bad input naming k
// (scene::validate, what the scene reader uses), and stays as it was.
TEST(FuzzRegressions, RegionKOutOfRangeIsRefusedAsBadInput) {
  const surface::Mesh sphere = surface::makeIcosphere(3);
  for (const scene::RegionDistance distance : {scene::RegionDistance::Euclidean, scene::RegionDistance::Geodesic})
    for (double k : {0.0, -1.0, 0.5, 11.0, std::nan("")}) {
      SCOPED_TRACE(std::string(scene::toString(distance)) + " k = " + std::to_string(k));
      scene::Engine engine(sphere);
      scene::Scene doc;
      scene::Placement p;
      p.pattern = "circular";
      p.scale = 0.1;
      p.region.k = k;
      p.region.distance = distance;
      doc.placements.push_back(p);
      try {
        engine.update(doc, {{0, Vec3(1.0 / 3)}});
        ADD_FAILURE() << "cut with an out-of-range k";
      } catch (const Error& e) {
        EXPECT_EQ(e.code(), ErrorCode::InvalidArgument) << e.what();
        // Refused by scene::validate, as the file would be, with the same key path.
        EXPECT_NE(std::string(e.what()).find("placements[0].region.k: must be in [1, 10]"), std::string::npos)
            << e.what();
        EXPECT_EQ(e.context().key, "region.k") << e.what();
      }
      EXPECT_EQ(engine.live().faceCount(), sphere.faceCount());
      EXPECT_TRUE(engine.document().placements.empty());
    }
  // In range it cuts.
  scene::Engine engine(sphere);
  scene::Scene doc;
  scene::Placement p;
  p.pattern = "circular";
  p.scale = 0.1;
  p.region.k = 1.5;
  p.region.distance = scene::RegionDistance::Geodesic;
  doc.placements.push_back(p);
  engine.update(doc, {{0, Vec3(1.0 / 3)}});
  EXPECT_TRUE(engine.status().at(0).cut);
}

// An even-odd fuzz_svg_path input made of straight subpaths: its region must be exactly the
// points inside an odd number of them, checked on a grid of about 300 x 200 points over their
// bounds (points near an edge skipped). Returns the number of points checked.
static int expectOddPointsPainted(const std::string& name, std::size_t minSubpaths) {
  const std::string input = corpusFile("svg_path", name);
  EXPECT_GT(input.size(), 1u);
  EXPECT_EQ(static_cast<unsigned char>(input[0]) % 3, 0) << "byte 0 no longer picks the path grammar";
  EXPECT_NE(static_cast<unsigned char>(input[0]) & 0x80, 0) << "byte 0 no longer picks even-odd";
  pattern::SvgDesign d = pathDesign(input);
  d.shapes[0].fillRule = pattern::FillRule::EvenOdd;
  // Every subpath is straight lines: its loop is its corners.
  std::vector<geom2::Loop> loops;
  geom2::Box2 box;
  for (const auto& sp : d.shapes[0].subpaths) {
    geom2::Loop l{sp.start};
    for (const auto& s : sp.segments) {
      EXPECT_EQ(s.kind, pattern::PathSegment::Kind::Line);
      if (s.p3 != l.back() && s.p3 != l.front()) l.push_back(s.p3);
    }
    for (const Vec2& v : l) box.extend(v);
    loops.push_back(l);
  }
  EXPECT_GE(loops.size(), minSubpaths);
  const geom2::PolygonSet region = pattern::designRegion(d, 1e-3);
  EXPECT_FALSE(region.empty());
  const double tol = 1e-5 * glm::length(box.hi - box.lo);
  const auto nearAnEdge = [&](const Vec2& p) {
    for (const auto& l : loops)
      for (std::size_t i = 0; i < l.size(); ++i)
        if (geom2::pointSegmentDistance(p, l[i], l[(i + 1) % l.size()]) < tol) return true;
    return false;
  };
  // Steps that are not round numbers, so samples do not line up with the input's grid.
  const Vec2 step = (box.hi - box.lo) * Vec2(1.0 / 297.3, 1.0 / 203.7);
  int checked = 0, painted = 0;
  for (double x = box.lo.x - 0.31 * step.x; x < box.hi.x; x += step.x)
    for (double y = box.lo.y - 0.43 * step.y; y < box.hi.y; y += step.y) {
      const Vec2 p(x, y);
      if (nearAnEdge(p)) continue;
      int inside = 0;
      for (const auto& l : loops) inside += geom2::contains(l, p);
      const bool odd = inside % 2 == 1;
      EXPECT_EQ(geom2::contains(region, p), odd) << name << " at (" << x << ", " << y << "), inside " << inside << " subpaths";
      ++checked;
      painted += odd;
    }
  EXPECT_GT(painted, 100) << name;
  return checked;
}

// fuzz_svg_path: an even-odd path whose subpaths overlap and repeat. Its region was folded one
// subpath at a time (a - b and b - a, rounded to doubles, then united), and the rounded pieces
// handed back to CGAL had holes crossing their outer loops: CGAL's precondition (compiled out)
// failed and its sweep called a member on a null Multiset node (UBSan). Now the symmetric
// difference is exact throughout (geom2::evenOddRegion) and every loop CGAL gets is checked
// first. The region must be exactly the points inside an odd number of subpaths.
TEST(FuzzRegressions, EvenOddPathWithOverlappingSubpathsPaintsTheOddPoints) {
  EXPECT_GT(expectOddPointsPainted("evenodd-overlapping-subpaths", 4), 10000);
}

// fuzz_svg_path (fuzz/corpus/svg_path/evenodd_120_subpaths): 120 overlapping subpaths under
// the even-odd rule took 27 s under ASan (past libFuzzer's timeout under load): they were
// folded in one at a time, each step sweeping the whole region so far. Now they are combined
// pairwise (19 times faster at 128 crossing bars, bench_pattern BM_EvenOddRegion*); the region
// must still be exactly the points inside an odd number of them.
TEST(FuzzRegressions, EvenOddPathWithManySubpathsPaintsTheOddPoints) {
  EXPECT_GT(expectOddPointsPainted("evenodd_120_subpaths", 100), 10000);
}

// fuzz_svg_path (fuzz/corpus/svg_path/evenodd_deep_face_walk): 126 overlapping subpaths whose
// even-odd region CGAL builds as thousands of faces; reading its polygons back walks them
// recursively (Arr_bfs_scanner::all_incident_faces) and overflowed the main stack under
// ASan. geom2's Boolean operations now run on a deep stack (core/deep_stack.h); under
// `tools/jz test --sanitize` this test crashed before.
TEST(FuzzRegressions, EvenOddPathWithThousandsOfFacesIsReadBackOnADeepStack) {
  EXPECT_GT(expectOddPointsPainted("evenodd_deep_face_walk", 100), 10000);
}

// The same input through the old fold (a - b and b - a rounded to doubles, then united), done
// with the public operations: a rounded piece "crosses itself" in exact arithmetic (near
// (8.64, 8.64)), and is refused before CGAL sees it; without the exact checks in
// geom2/boolean.cpp it ran into the sweep's undefined behaviour (silent in a plain build).
TEST(FuzzRegressions, TheOldEvenOddFoldIsRefusedBeforeCgal) {
  const pattern::SvgDesign d = pathDesign(corpusFile("svg_path", "evenodd-overlapping-subpaths"));
  std::vector<geom2::Loop> loops;
  for (const auto& sp : d.shapes[0].subpaths) {
    geom2::Loop l{sp.start};
    for (const auto& s : sp.segments)
      if (s.p3 != l.back() && s.p3 != l.front()) l.push_back(s.p3);
    if (geom2::signedArea(l) < 0) std::reverse(l.begin(), l.end());
    loops.push_back(l);
  }
  std::string refused;
  try {
    geom2::PolygonSet acc{{loops[0], {}}};
    for (std::size_t i = 1; i < loops.size(); ++i) {
      const geom2::PolygonSet b{{loops[i], {}}};
      geom2::PolygonSet both = geom2::differenceOf(acc, b);
      const geom2::PolygonSet other = geom2::differenceOf(b, acc);
      both.insert(both.end(), other.begin(), other.end());
      acc = geom2::unionOfPolygons(both);
    }
  } catch (const Error& e) {
    EXPECT_EQ(e.code(), ErrorCode::InvalidArgument) << e.what();
    refused = e.what();
  }
  EXPECT_NE(refused.find("cannot be combined exactly"), std::string::npos) << "the old fold reached CGAL: " << refused;
}

// fuzz_svg_path (fuzz/corpus/svg_path/coordinate_6e116): a path through (6.7e116, 0) beside
// points near the origin. CGAL's interval filters overflowed on it and its sweep wrote a
// variant holding neither of its types (UBSan: a misaligned Lazy rep in the UBSan build, an
// unreachable point in boost::variant under ASan). Coordinates beyond geom2::kMaxExactCoordinate
// are now refused before CGAL sees them, naming the design; up to the bound the Booleans work.
TEST(FuzzRegressions, APathFarBeyondTheExactRangeIsRefusedBeforeCgal) {
  const pattern::SvgDesign d = pathDesign(corpusFile("svg_path", "coordinate_6e116"));
  std::string refused;
  try {
    (void)pattern::designRegion(d, 1e-3);
  } catch (const Error& e) {
    EXPECT_TRUE(e.isUserError()) << e.what();
    refused = e.what();
  }
  EXPECT_NE(refused.find("too far out"), std::string::npos) << refused;
  EXPECT_NE(refused.find("fuzz.svg"), std::string::npos) << refused;

  // At the bound, mixed with unit-sized loops: combined, and exactly enough to keep the areas.
  const double big = 0.99 * geom2::kMaxExactCoordinate;
  const geom2::Loop square{{0, 0}, {1, 0}, {1, 1}, {0, 1}};
  const geom2::Loop spike{{0.5, 0.25}, {big, 0.5}, {0.5, 0.75}};  // crosses the square
  const geom2::PolygonSet u = geom2::unionOfLoops({square, spike});
  ASSERT_EQ(u.size(), 1u);
  // Spike area 0.5 * 0.5 * (big - 0.5); inside the square it covers x in [0.5, 1], where its
  // height is 0.5 (big - x) / (big - 0.5).
  const double inside = 0.5 * (0.5 * big - 0.375) / (big - 0.5);
  const double expected = 1 + 0.25 * (big - 0.5) - inside;
  EXPECT_NEAR(geom2::signedArea(u[0].outer) / expected, 1.0, 1e-12);
  const geom2::Loop tooFar{{0.5, 0.25}, {2 * geom2::kMaxExactCoordinate, 0.5}, {0.5, 0.75}};
  EXPECT_THROW((void)geom2::unionOfLoops({square, tooFar}), Error);
}

// fuzz_svg (fuzz/corpus/svg/pinched_evenodd_and_rect): an even-odd path whose region touches
// itself at a vertex (0, 10), painted with a rounded rectangle. CGAL's join turns boundaries
// into x-monotone polylines first, which a loop pinched at a vertex does not survive: the
// sweep read freed curves (SEGV under ASan). Groups with such a polygon are now joined
// segment by segment. The union must paint exactly the points some shape paints.
TEST(FuzzRegressions, AShapePinchedAtAVertexIsUnitedWithTheOthers) {
  const pattern::SvgDesign d = io::svgDesignFromText(corpusFile("svg", "pinched_evenodd_and_rect"), "fuzz.svg");
  ASSERT_GE(d.shapes.size(), 2u);
  const double tol = 0.01;
  const geom2::PolygonSet all = pattern::designRegion(d, tol);
  std::vector<geom2::PolygonSet> each;
  geom2::Box2 box;
  for (const auto& shape : d.shapes) {
    pattern::SvgDesign one = d;
    one.shapes = {shape};
    try {
      each.push_back(pattern::designRegion(one, tol));
    } catch (const Error&) {
      continue;  // a shape that paints nothing on its own (an open polyline)
    }
    for (const auto& p : each.back())
      for (const Vec2& v : p.outer) box.extend(v);
  }
  ASSERT_GE(each.size(), 2u);
  bool pinched = false;  // the case this is about: some shape's region touches itself
  for (const auto& r : each)
    for (const auto& p : r) pinched = pinched || geom2::touchesItself(p);
  EXPECT_TRUE(pinched) << "the seed no longer makes a region pinched at a vertex";
  const auto nearAnEdge = [&](const Vec2& q) {
    for (const auto& r : each)
      for (const auto& p : r) {
        auto nearLoop = [&](const geom2::Loop& l) {
          for (std::size_t i = 0; i < l.size(); ++i)
            if (geom2::pointSegmentDistance(q, l[i], l[(i + 1) % l.size()]) < 1e-3) return true;
          return false;
        };
        if (nearLoop(p.outer)) return true;
        for (const auto& h : p.holes)
          if (nearLoop(h)) return true;
      }
    return false;
  };
  const Vec2 step = (box.hi - box.lo) * Vec2(1.0 / 151.3, 1.0 / 149.7);
  int painted = 0;
  for (double x = box.lo.x - 0.31 * step.x; x < box.hi.x; x += step.x)
    for (double y = box.lo.y - 0.43 * step.y; y < box.hi.y; y += step.y) {
      const Vec2 q(x, y);
      if (nearAnEdge(q)) continue;
      bool some = false;
      for (const auto& r : each) some = some || geom2::contains(r, q);
      EXPECT_EQ(geom2::contains(all, q), some) << "at (" << x << ", " << y << ")";
      painted += some;
    }
  EXPECT_GT(painted, 1000);
}

// fuzz_place_cut: a geodesic region anchored on the isolated zero-area face of defect_faces.obj
// (three collinear corners, face 5): the heat system had no mass and no stiffness there and
// failed to factor, reported as SolverFailed (a bug-class error, exit 1). It is the input's
// defect: now a MeshDefect (exit 2) naming where, as when a region touches a defect; the engine
// stays as it was.
TEST(FuzzRegressions, GeodesicRegionOnAZeroAreaFaceIsTheMeshsDefect) {
  const surface::Mesh mesh = io::readMesh(test::dataPath("defect_faces.obj"));
  surface::FaceId flat = -1;  // the last zero-area face: face 5 of the file, alone
  for (surface::FaceId f = 0; f < surface::FaceId(mesh.faceCount()); ++f) {
    const auto p = mesh.facePositions(f);
    if (glm::length(glm::cross(p[1] - p[0], p[2] - p[0])) == 0) flat = f;
  }
  ASSERT_GE(flat, 0) << "the test mesh no longer has a zero-area face";
  for (const char* pattern : {"flower", "circular"}) {
    SCOPED_TRACE(pattern);
    scene::Engine engine(mesh);
    scene::Scene doc;
    scene::Placement p;
    p.pattern = pattern;
    p.scale = 0.05 * mesh.bounds().diagonal();
    p.region.distance = scene::RegionDistance::Geodesic;
    doc.placements.push_back(p);
    try {
      engine.update(doc, {{flat, Vec3(1.0 / 3)}});
      ADD_FAILURE() << "cut on a zero-area anchor face";
    } catch (const Error& e) {
      EXPECT_TRUE(e.isUserError()) << e.what();
      EXPECT_EQ(e.code(), ErrorCode::MeshDefect) << e.what();
      EXPECT_NE(std::string(e.what()).find("zero-area"), std::string::npos) << e.what();
    }
    EXPECT_EQ(engine.live().faceCount(), mesh.faceCount());
    EXPECT_TRUE(engine.document().placements.empty());
  }
}

// fuzz_pattern (fuzz/corpus/pattern/crescent_region_dense): crescent-region on its built-in
// region with bars 0.0257 apart (d_s) and crescents 0.0098 wide (l_w), at scale 2.29: about
// 500 crescents, each overlapping those of the neighbouring bars, composed by CGAL's exact
// union. It took 24.5 s under UBSan (past libFuzzer's timeout at low priority): the vptr check
// ran its uncached slow path at every step of CGAL's arrangement iterators. Compiled without
// that check in CGAL's headers (tools/sanitize/ignorelist.txt) it takes 0.9 s. What must
// hold in every build: the pattern is built or refused as bad input, and what is built lies
// inside the region and covers less than it.
TEST(FuzzRegressions, CrescentRegionWithOverlappingBarsIsBuiltInsideItsRegionOrRefused) {
  pattern::PatternInput in;
  in.params = pattern::resolveParams("crescent-region", {{"d_s", 0.025669877861573723}, {"l_w", 0.009812341912140218}});
  in.scale = 2.29049;
  // As found: the defaults of a model-unit input (1e-3 and 0.01) at that scale.
  in.tolerance = 1e-3 / in.scale;
  in.minFeature = 0.01 / in.scale;
  const geom2::Loop region = pattern::defaultRegion();
  try {
    const geom2::PolygonSet set = pattern::buildPattern("crescent-region", in);
    ASSERT_FALSE(set.empty());
    EXPECT_LT(geom2::area(set), std::abs(geom2::signedArea(region)));
    for (const geom2::Polygon& p : set) {
      EXPECT_TRUE(geom2::isSimple(p.outer));
      for (const Vec2& q : p.outer) EXPECT_TRUE(geom2::contains(region, q)) << q.x << ", " << q.y;
    }
  } catch (const Error& e) {
    EXPECT_TRUE(e.isUserError()) << e.what();
  }
}

// fuzz_place_cut (fuzz/corpus/place_cut/geodesic_free_line_scale_1e307): a free line at scale
// 2.6e307 in a geodesic region on the 72-face grid. Its pattern radius overflowed to inf, and
// locating its points in the chart converted -2.2e307 cells to int (UBSan: outside the range
// of representable values; geom2/triangle_locator.cpp). Now such a point is simply not in the
// chart; and the geodesic region stops growing once it covers all the surface the anchor
// reaches (it charted the whole grid ten times over), refused naming the pattern.
TEST(FuzzRegressions, AGeodesicPatternLargerThanTheSurfaceIsRefusedOnceTheRegionStopsGrowing) {
  const surface::Mesh grid = surface::makeGrid(6, 1.0, 0.2);
  for (double scale : {2.6356042350953636e+307, 1e3, 5.0}) {
    SCOPED_TRACE("scale " + std::to_string(scale));
    scene::Engine engine(grid);
    scene::Scene doc;
    scene::Placement p;
    p.pattern = "free-line";
    p.points = {{-0.5, 0.1}, {-0.2, -0.1}, {0.1, 0.2}, {0.4, 0.0}};
    p.params["taper"] = 0.13042605696349105;
    p.scale = scale;
    p.rotationDeg = 529.206;
    p.region.k = 1.52176;
    p.region.distance = scene::RegionDistance::Geodesic;
    doc.placements.push_back(p);
    try {
      engine.update(doc, {{31, Vec3(1.0 / 3)}});
      ADD_FAILURE() << "a pattern larger than the whole grid was cut";
    } catch (const Error& e) {
      EXPECT_EQ(e.code(), ErrorCode::PatternDoesNotFit) << e.what();
      const std::string what = e.what();
      EXPECT_NE(what.find("pattern 'free-line'"), std::string::npos) << what;
      EXPECT_NE(what.find("whole surface its geodesic region reaches (72 faces)"), std::string::npos) << what;
    }
    EXPECT_EQ(engine.live().faceCount(), grid.faceCount());
    EXPECT_TRUE(engine.document().placements.empty());
  }
}

// The locator itself: points far outside its triangles, or not finite, are not located (and
// never reach an out-of-range conversion); points inside are.
TEST(FuzzRegressions, TriangleLocatorAnswersNothingForPointsFarOutsideOrNotFinite) {
  const std::vector<Vec2> pts{{0, 0}, {1, 0}, {0, 1}, {1, 1}};
  const std::vector<std::array<int, 3>> tris{{0, 1, 2}, {1, 3, 2}};  // the locator keeps references
  const geom2::TriangleLocator loc(pts, tris);
  const double inf = std::numeric_limits<double>::infinity();
  for (const Vec2& p : {Vec2(-2.2444e307, 0.5), Vec2(0.5, 1e300), Vec2(inf, 0), Vec2(0, -inf),
                        Vec2(std::nan(""), 0.5), Vec2(3, 0.5)})
    for (double tol : {0.0, 1e-6}) EXPECT_FALSE(loc.locate(p, tol).has_value()) << p.x << ", " << p.y;
  const auto in = loc.locate(Vec2(0.25, 0.25), 0.0);
  ASSERT_TRUE(in.has_value());
  EXPECT_EQ(in->triangle, 0);
  const auto in2 = loc.locate(Vec2(0.75, 0.75), 0.0);
  ASSERT_TRUE(in2.has_value());
  EXPECT_EQ(in2->triangle, 1);
}

// The chart slivers of that finding (a far vertex fanned to an earlier cut's tiny holes,
// nearly collinear): a point the CDT made on an edge, 4e-18 from it, lies 2e-9 outside
// triangle (0, 2, 3) in barycentric terms. The locator's tolerance is a distance, so it is
// found, and its coordinates (never negative) give it back; points off the sliver's far tip,
// near every edge line, are not taken for it.
TEST(FuzzRegressions, TriangleLocatorFindsAPointOnASliversEdge) {
  const std::vector<Vec2> pts{{0.057319318999096446, 0.029332270095129481},
                              {-0.044614744100333698, -0.019289159924536562},
                              {-0.044524032996336636, -0.019245889293332735},
                              {-0.044435104662296387, -0.019203469650111413}};
  const Vec2 q(-0.01001018989203031, -0.0027831655261048634);  // on edge 0-2
  ASSERT_LT(geom2::pointSegmentDistance(q, pts[0], pts[2]), 1e-16);
  const std::vector<std::array<int, 3>> fan{{0, 1, 2}, {0, 2, 3}}, one{{0, 2, 3}};
  for (const auto* tris : {&fan, &one}) {
    SCOPED_TRACE(tris->size() == 1 ? "triangle (0, 2, 3) alone" : "the fan");
    const geom2::TriangleLocator loc(pts, *tris);
    const auto at = loc.locate(q, 1e-9);
    ASSERT_TRUE(at.has_value());
    const Vec3 w = at->bary;
    EXPECT_GE(std::min({w.x, w.y, w.z}), 0.0);
    EXPECT_NEAR(w.x + w.y + w.z, 1.0, 1e-15);
    const auto& t = (*tris)[std::size_t(at->triangle)];
    const Vec2 back = w.x * pts[std::size_t(t[0])] + w.y * pts[std::size_t(t[1])] + w.z * pts[std::size_t(t[2])];
    EXPECT_LT(glm::length(back - q), 1e-15);
    // Beyond the far tip on the sliver's axis, 0.01 away: within 1e-4 x 0.113 of every edge
    // line there, so only the distance to the triangles refuses it.
    const Vec2 beyond = pts[2] + 0.01 * glm::normalize(pts[2] - pts[0]);
    EXPECT_FALSE(loc.locate(beyond, 1e-4).has_value());
    // 1e-6 off the outer edge 0-3: within a tolerance of 1e-4 of the diagonal (1.1e-5), not 1e-9.
    const Vec2 edge = 0.5 * (pts[0] + pts[3]), out = glm::normalize(Vec2(-(pts[3] - pts[0]).y, (pts[3] - pts[0]).x));
    const bool awayFrom2 = geom2::orientation(pts[0], pts[3], edge + out) != geom2::orientation(pts[0], pts[3], pts[2]);
    const Vec2 off = edge + 1e-6 * (awayFrom2 ? out : -out);
    EXPECT_FALSE(loc.locate(off, 1e-9).has_value());
    const auto near = loc.locate(off, 1e-4);
    ASSERT_TRUE(near.has_value());
    // Outside, the coordinates are those of the triangle's nearest point: 1e-6 back.
    const auto& tn = (*tris)[std::size_t(near->triangle)];
    const Vec2 snapped = near->bary.x * pts[std::size_t(tn[0])] + near->bary.y * pts[std::size_t(tn[1])] +
                         near->bary.z * pts[std::size_t(tn[2])];
    EXPECT_NEAR(glm::length(snapped - off), 1e-6, 1e-12);
  }
}

// Coordinates near the double range: cross products overflow; the locator answers nothing
// rather than coordinates that are not numbers.
TEST(FuzzRegressions, TriangleLocatorAnswersFiniteCoordinatesOrNothingAtHugeScales) {
  for (double scale : {1.0, 1e150, 1e160, 1e200, 1e300}) {
    SCOPED_TRACE("scale " + std::to_string(scale));
    const std::vector<Vec2> pts{{0, 0}, {scale, 0}, {0, scale}};
    const std::vector<std::array<int, 3>> tris{{0, 1, 2}};
    const geom2::TriangleLocator loc(pts, tris);
    for (const Vec2& p : {Vec2(0.25 * scale, 0.25 * scale), Vec2(3 * scale, 3 * scale), Vec2(scale, scale)})
      for (double tol : {0.0, 1e-9, 1e-6})
        if (const auto at = loc.locate(p, tol)) {
          EXPECT_TRUE(std::isfinite(at->bary.x) && std::isfinite(at->bary.y) && std::isfinite(at->bary.z));
          EXPECT_LT(p.x + p.y, 2 * scale);  // only the inside point can be found
        }
    if (scale <= 1e150) {
      EXPECT_TRUE(loc.locate(Vec2(0.25 * scale, 0.25 * scale), 0.0).has_value());
    }
  }
}

// fuzz_place_cut (fuzz/corpus/place_cut/crescent_bars_over_tiny_holes): on the pig, a
// crescent-bars at scale 0.087 anchored on the face where an earlier one at scale 0.0003 is
// already cut (126 bars, holes about 1e-5 wide). Its cut threw the bug-class error "cut: a
// vertex inside the region is in no chart triangle". Now every placement is cut or refused
// as input the user can change (the triangle locator took barycentric round-off in a chart
// sliver for distance; it now measures distance), and the mesh stays manifold.
TEST(FuzzRegressions, ALargePatternOverAnEarlierCutsTinyHolesIsCutOrRefusedNeverABug) {
  const surface::Mesh pig = io::readMesh(test::dataPath("cgal_pig.obj"));
  scene::Scene doc;
  std::vector<scene::SurfaceAnchor> anchors;
  auto add = [&](double scale, double rotation, double k, scene::RegionDistance distance, bool mirrored,
                 surface::FaceId face, const Vec3& bary, std::map<std::string, double> params = {}) {
    scene::Placement p;
    p.pattern = "crescent-bars";
    p.scale = scale;
    p.rotationDeg = rotation;
    p.region.k = k;
    p.region.distance = distance;
    p.mirrored = mirrored;
    p.params = std::move(params);
    doc.placements.push_back(p);
    anchors.push_back({face, bary});
  };
  add(0.00031676724881860165, -459.67409466489585, 2.5222922231317226, scene::RegionDistance::Euclidean, false, 476,
      Vec3(0.49999995785379631, 8.4175992029454799e-08, 0.49999995797021163),
      {{"camber", 1}, {"count", 126}, {"d_s", 1.2966414990612489}, {"l_s", 2.9999999999999933},
       {"l_w", 0.19124277105615023}, {"theta_s", 31.340332036509722},
       // Its crescents overlap (refused by default since): cut as the fuzzer found it, merged.
       {"check", 1}});
  add(0.087011333078167843, 386.82352941176487, 2.3294117647058821, scene::RegionDistance::Geodesic, true, 529,
      Vec3(0.2237623726785738, 0.38811881366071305, 0.38811881366071305));
  // k as the region it was cut in at first (grown from 3.306 to 7.438): growth now stops short
  // of regions over a quarter of the model, and this one is meant to reach the tiny holes.
  add(0.087011333078167843, 386.82352926639123, 7.4382352941176475, scene::RegionDistance::Euclidean, false, 476,
      Vec3(0.45289797694363892, 0.4512546981349041, 0.095847324921457006));
  scene::EngineOptions options;
  options.keepGoing = true;
  scene::Engine engine(pig, options);
  ASSERT_NO_THROW(engine.update(doc, anchors));
  ASSERT_EQ(engine.status().size(), 3u);
  EXPECT_TRUE(engine.status()[0].cut) << engine.status()[0].error();
  std::size_t loops = surface::analyzeTopology(pig).boundaryLoops;
  // The third, refused by the bug, is cut: the earlier cut's holes lie between its bars.
  EXPECT_TRUE(engine.status()[2].cut) << engine.status()[2].error();
  for (std::size_t i = 0; i < 3; ++i) {
    const scene::PlacementStatus& s = engine.status()[i];
    SCOPED_TRACE("placement " + std::to_string(i) + ": " + s.error());
    if (!s.cut) {
      EXPECT_TRUE(Error(s.errorCode(), s.error()).isUserError());
    }
    if (s.cut) loops += s.report.patternLoops;
  }
  // Every cut added exactly its pattern's loops: no hole merged with another, none lost.
  const auto t = surface::analyzeTopology(engine.exportMesh());
  EXPECT_TRUE(t.isManifold());
  EXPECT_EQ(t.boundaryLoops, loops);
}

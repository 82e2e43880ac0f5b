// SVG designs as patterns: the path-data and transform grammars, shapes with known
// areas, fill rules, errors that name the element, sizing, the manufacturability check, and a
// design cut into a plane removing exactly its area.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <iterator>
#include <random>
#include <sstream>

#include "core/error.h"
#include "geom2/polygon.h"
#include "io/svg_reader.h"
#include "pattern/manufacturability.h"
#include "pattern/pattern_registry.h"
#include "pattern/svg_pattern.h"
#include "scene/place_pattern.h"
#include "surface/primitives.h"
#include "surface/topology.h"
#include "mesh_checks.h"
#include "test_support.h"

using namespace jz;

namespace {

std::string svg(const std::string& body) {
  return "<?xml version=\"1.0\"?>\n<svg xmlns=\"http://www.w3.org/2000/svg\" viewBox=\"0 0 100 100\">\n" + body +
         "\n</svg>\n";
}

pattern::SvgDesign design(const std::string& body) { return io::svgDesignFromText(svg(body), "test.svg"); }

geom2::PolygonSet region(const std::string& body, double tol = 1e-3) {
  return pattern::designRegion(design(body), tol);
}

std::size_t holeCount(const geom2::PolygonSet& s) {
  std::size_t n = 0;
  for (const auto& p : s) n += p.holes.size();
  return n;
}

// Every polygon simple, outer counter-clockwise, holes clockwise.
void expectWellFormed(const geom2::PolygonSet& s) {
  for (const auto& p : s) {
    EXPECT_TRUE(geom2::isSimple(p.outer));
    EXPECT_GT(geom2::signedArea(p.outer), 0);
    for (const auto& h : p.holes) {
      EXPECT_TRUE(geom2::isSimple(h));
      EXPECT_LT(geom2::signedArea(h), 0);
    }
  }
}

std::string errorOf(const std::function<void()>& f) {
  try {
    f();
  } catch (const Error& e) {
    return e.what();
  }
  return "(no error)";
}

pattern::PatternInput inputFor(const std::string& body, pattern::ParamValues values = {}) {
  pattern::PatternInput in;
  in.svg = std::make_shared<const pattern::SvgDesign>(design(body));
  in.params = pattern::resolveParams(pattern::kSvgPatternId, values);
  in.tolerance = 1e-3;
  return in;
}

}  // namespace

TEST(SvgPathData, CommandsRepeatsAndCompactNumbers) {
  auto sp = pattern::parsePathData("M0 0L10 0 10 10 0 10z", "t");
  ASSERT_EQ(sp.size(), 1u);
  EXPECT_TRUE(sp[0].closed);
  EXPECT_EQ(sp[0].segments.size(), 3u);  // implicit repeats of L
  EXPECT_EQ(sp[0].segments[2].p3, Vec2(0, 10));
  // Numbers after M are linetos; relative forms; H and V.
  sp = pattern::parsePathData("m1 1 2 0 v2 h-2 z M20 20 l1 0", "t");
  ASSERT_EQ(sp.size(), 2u);
  EXPECT_EQ(sp[0].segments[0].p3, Vec2(3, 1));
  EXPECT_EQ(sp[0].segments[1].p3, Vec2(3, 3));
  EXPECT_EQ(sp[0].segments[2].p3, Vec2(1, 3));
  EXPECT_FALSE(sp[1].closed);
  EXPECT_EQ(sp[1].segments[0].p3, Vec2(21, 20));
  // ".5.5" is two numbers, "1e1-2" is 10 then -2.
  sp = pattern::parsePathData("M.5.5L1e1-2", "t");
  EXPECT_EQ(sp[0].start, Vec2(0.5, 0.5));
  EXPECT_EQ(sp[0].segments[0].p3, Vec2(10, -2));
  // Arc flags may run into the next number: large = 1, sweep = 0, end (10, 0).
  sp = pattern::parsePathData("M0 0a5 5 0 1010 0", "t");
  ASSERT_EQ(sp[0].segments.size(), 1u);
  const auto& a = sp[0].segments[0];
  EXPECT_EQ(a.kind, pattern::PathSegment::Kind::Arc);
  EXPECT_EQ(a.p3, Vec2(10, 0));
  EXPECT_NEAR(a.radii.x, 5, 1e-12);
  EXPECT_NEAR(std::abs(a.dtheta), kPi, 1e-12);
  // A drawing command after Z starts at the closed subpath's start.
  sp = pattern::parsePathData("M5 5 L6 5 L6 6 Z L9 9", "t");
  ASSERT_EQ(sp.size(), 2u);
  EXPECT_EQ(sp[1].start, Vec2(5, 5));
}

// Arcs far larger than doubles can square (SVG F.6.5 in its radii-normalized form): a quarter
// circle of radius 1e200 has its centre where it is at radius 1, scaled; past any number, the
// small arc is its chord and the large arc is refused (fuzz_svg_path: radii 5e31 and 5e302 made
// NaN angles, and an undefined NaN-to-int conversion in the sampler).
TEST(SvgPathData, ArcsOfHugeRadiiKeepTheirShapeOrBecomeTheirChord) {
  for (const double r : {5.0, 1e150, 1e200, 1e300}) {
    // Through (0, 0) and (r, r), turning clockwise (sweep 0): about (r, 0), from pi to pi / 2.
    std::ostringstream d;
    d.precision(17);
    d << "M0 0 A" << r << " " << r << " 0 0 0 " << r << " " << r;
    const auto sp = pattern::parsePathData(d.str(), "t");
    const auto& a = sp[0].segments.at(0);
    ASSERT_EQ(a.kind, pattern::PathSegment::Kind::Arc) << r;
    EXPECT_NEAR(a.centre.x / r, 1, 1e-12) << r;
    EXPECT_NEAR(a.centre.y / r, 0, 1e-12) << r;
    EXPECT_NEAR(a.radii.x / r, 1, 1e-12) << r;
    EXPECT_NEAR(a.dtheta, -kPi / 2, 1e-12) << r;
  }
  const auto chord = pattern::parsePathData("M0 0 A1e305 1e305 0 0 1 10 0", "t")[0].segments.at(0);
  EXPECT_EQ(chord.kind, pattern::PathSegment::Kind::Line);
  EXPECT_EQ(chord.p3, Vec2(10, 0));
  EXPECT_NE(errorOf([] { pattern::parsePathData("M0 0 A1e305 1e305 0 1 1 10 0", "f.svg:4"); }).find("f.svg:4"),
            std::string::npos);
  // The fuzz input: every arc that parses has finite angles and centre; sampling it is defined.
  const std::string seed = [] {
    std::ifstream in(std::string(JZ_SOURCE_DIR) + "/fuzz/corpus/svg_path/arc_radii_5e302", std::ios::binary);
    return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
  }();
  ASSERT_GT(seed.size(), 1u);
  try {
    for (const auto& path : pattern::parsePathData(std::string_view(seed).substr(1), "fuzz.svg:1"))
      for (const auto& s : path.segments)
        if (s.kind == pattern::PathSegment::Kind::Arc) {
          EXPECT_TRUE(std::isfinite(s.centre.x) && std::isfinite(s.centre.y));
          EXPECT_TRUE(std::isfinite(s.theta0) && std::isfinite(s.dtheta));
        }
  } catch (const Error& e) {
    EXPECT_TRUE(e.isUserError()) << e.what();
  }
}

TEST(SvgPathData, ErrorsSayWhatAndWhere) {
  EXPECT_NE(errorOf([] { pattern::parsePathData("L0 0", "f.svg:3"); }).find("moveto"), std::string::npos);
  const std::string e = errorOf([] { pattern::parsePathData("M0 0 L1", "f.svg:3"); });
  EXPECT_NE(e.find("f.svg:3"), std::string::npos) << e;
  EXPECT_NE(e.find("expected a number"), std::string::npos) << e;
  EXPECT_NE(errorOf([] { pattern::parsePathData("M0 0 X1 1", "t"); }).find("'X'"), std::string::npos);
  EXPECT_NE(errorOf([] { pattern::parsePathData("M0 0 A1 1 0 2 0 3 3", "t"); }).find("arc flag"), std::string::npos);
  EXPECT_NE(errorOf([] { pattern::parsePathData("M0 0 Z 1 2", "t"); }).find("after Z"), std::string::npos);
}

TEST(SvgTransform, EachFunctionAndTheirOrder) {
  auto at = [](const char* t, Vec2 p) { return pattern::parseTransform(t, "t").apply(p); };
  auto near = [](Vec2 a, Vec2 b) { return glm::length(a - b) < 1e-12; };
  EXPECT_TRUE(near(at("translate(3 4) scale(2)", {1, 1}), {5, 6}));  // right to left
  EXPECT_TRUE(near(at("scale(2) translate(3 4)", {1, 1}), {8, 10}));
  EXPECT_TRUE(near(at("rotate(90)", {1, 0}), {0, 1}));
  EXPECT_TRUE(near(at("rotate(90, 1, 1)", {2, 1}), {1, 2}));
  EXPECT_TRUE(near(at("skewX(45)", {0, 1}), {1, 1}));
  EXPECT_TRUE(near(at("skewY(45)", {1, 0}), {1, 1}));
  EXPECT_TRUE(near(at("matrix(1,2,3,4,5,6)", {1, 1}), {9, 12}));
  EXPECT_TRUE(near(at("translate(1)", {0, 0}), {1, 0}));
  EXPECT_NE(errorOf([] { pattern::parseTransform("scale(1,2,3)", "t"); }).find("scale takes"), std::string::npos);
  EXPECT_NE(errorOf([] { pattern::parseTransform("spin(3)", "t"); }).find("unknown transform"), std::string::npos);
}

TEST(SvgShapes, KnownAreas) {
  const double tol = 1e-3;
  // rect
  auto r = region("<rect x='5' y='5' width='10' height='20'/>", tol);
  ASSERT_EQ(r.size(), 1u);
  EXPECT_NEAR(geom2::area(r), 200, 1e-9);
  expectWellFormed(r);
  // A circle as the circle element and as two arcs of a path: within tol of pi r^2 (the
  // chords lie inside, at most tol from the curve: the area is short by less than perimeter*tol).
  for (const char* body : {"<circle cx='50' cy='50' r='10'/>",
                           "<path d='M40 50 A10 10 0 0 0 60 50 A10 10 0 0 0 40 50Z'/>",
                           "<ellipse cx='50' cy='50' rx='10' ry='10'/>"}) {
    r = region(body, tol);
    ASSERT_EQ(r.size(), 1u) << body;
    const double exact = kPi * 100;
    EXPECT_LE(geom2::area(r), exact) << body;
    EXPECT_GE(geom2::area(r), exact - 2 * kPi * 10 * tol) << body;
    expectWellFormed(r);
    // Every vertex on the circle (to rounding).
    for (const Vec2& p : r[0].outer) EXPECT_NEAR(glm::length(p - Vec2(50, 50)), 10, 1e-9);
  }
  // An ellipse rotated 30 degrees: pi a b.
  r = region("<ellipse cx='0' cy='0' rx='20' ry='5' transform='rotate(30)'/>", tol);
  EXPECT_NEAR(geom2::area(r), kPi * 100, 2 * kPi * 20 * tol);
  // A rounded rectangle: w h - (4 - pi) rx^2.
  r = region("<rect width='20' height='10' rx='3'/>", tol);
  EXPECT_NEAR(geom2::area(r), 200 - (4 - kPi) * 9, 4 * kPi * 3 * tol);
  // Quadratic and cubic Béziers, with the smooth T and S reflecting their control points: a
  // 20 x 20 square with a parabolic hump above (+2/3 * 50) and one below (-2/3 * 50) is 400;
  // without the reflections the second half would be a straight line (433.3).
  r = region("<path d='M0 0 Q5 -10 10 0 T20 0 L20 20 L0 20 Z'/>", tol);
  EXPECT_NEAR(geom2::area(r), 400, 20 * tol);
  r = region("<path d='M0 0 C3.3333333333333335 -6.666666666666667 6.666666666666667 -6.666666666666667 10 0 "
             "S16.666666666666668 6.666666666666667 20 0 L20 20 L0 20 Z'/>",
             tol);
  EXPECT_NEAR(geom2::area(r), 400, 20 * tol);
  // A lone quadratic hump closed by its chord: 2/3 of its control triangle.
  r = region("<path d='M0 0 Q5 -10 10 0 Z'/>", tol);
  EXPECT_NEAR(geom2::area(r), 2.0 / 3.0 * 50, 20 * tol);
  // polygon
  r = region("<polygon points='0,0 10,0 10,10'/>", tol);
  EXPECT_NEAR(geom2::area(r), 50, 1e-9);
}

TEST(SvgShapes, SamplingFollowsTheTolerance) {
  // The chord error bound: halving the tolerance roughly doubles sqrt-wise the vertex count,
  // and the area deficit of a circle stays below perimeter * tol at every tolerance.
  std::size_t last = 0;
  for (double tol : {1e-1, 1e-2, 1e-3, 1e-4}) {
    const auto r = region("<circle cx='0' cy='0' r='10'/>", tol);
    const double deficit = kPi * 100 - geom2::area(r);
    EXPECT_GT(deficit, 0);
    EXPECT_LT(deficit, 2 * kPi * 10 * tol) << tol;
    EXPECT_GT(r[0].outer.size(), last);
    last = r[0].outer.size();
  }
}

TEST(SvgShapes, RingWithEvenOddAndNonzero) {
  const double tol = 1e-3;
  const double R = 20, rr = 10;
  const double ring = kPi * (R * R - rr * rr), disc = kPi * R * R;
  // Both circles drawn the same way round (sweep 1 twice).
  const std::string same = "M30 50 A20 20 0 0 1 70 50 A20 20 0 0 1 30 50 Z M40 50 A10 10 0 0 1 60 50 A10 10 0 0 1 40 50 Z";
  // The inner one drawn the other way (sweep 0).
  const std::string opposite = "M30 50 A20 20 0 0 1 70 50 A20 20 0 0 1 30 50 Z M40 50 A10 10 0 0 0 60 50 A10 10 0 0 0 40 50 Z";
  auto r = region("<path fill-rule='evenodd' d='" + same + "'/>", tol);
  ASSERT_EQ(r.size(), 1u);
  EXPECT_EQ(holeCount(r), 1u);
  EXPECT_NEAR(geom2::area(r), ring, 2 * kPi * (R + rr) * tol);
  expectWellFormed(r);
  r = region("<path fill-rule='nonzero' d='" + same + "'/>", tol);
  EXPECT_EQ(holeCount(r), 0u);
  EXPECT_NEAR(geom2::area(r), disc, 2 * kPi * R * tol);
  r = region("<path d='" + opposite + "'/>", tol);  // nonzero is the default
  EXPECT_EQ(holeCount(r), 1u);
  EXPECT_NEAR(geom2::area(r), ring, 2 * kPi * (R + rr) * tol);
  // fill-rule inherited from a group and given in style="".
  r = region("<g style='fill-rule:evenodd'><path d='" + same + "'/></g>", tol);
  EXPECT_EQ(holeCount(r), 1u);
  // Three nested squares under nonzero, all the same direction: one filled square; under
  // evenodd: outer ring plus the innermost square.
  const std::string nested = "M0 0H30V30H0Z M5 5H25V25H5Z M10 10H20V20H10Z";
  EXPECT_NEAR(geom2::area(region("<path d='" + nested + "'/>")), 900, 1e-9);
  r = region("<path fill-rule='evenodd' d='" + nested + "'/>");
  EXPECT_EQ(r.size(), 2u);
  EXPECT_NEAR(geom2::area(r), 900 - 400 + 100, 1e-9);
  // Crossing subpaths under evenodd: two overlapping squares lose their overlap.
  r = region("<path fill-rule='evenodd' d='M0 0H10V10H0Z M5 5H15V15H5Z'/>");
  EXPECT_NEAR(geom2::area(r), 200 - 2 * 25, 1e-9);
  // ... and under nonzero (same direction) they unite.
  EXPECT_NEAR(geom2::area(region("<path d='M0 0H10V10H0Z M5 5H15V15H5Z'/>")), 175, 1e-9);
}

TEST(SvgShapes, TransformedAndNestedGroups) {
  auto r = region("<g transform='translate(100 0)'><g transform='scale(2 3)'><rect width='1' height='1'/></g></g>");
  ASSERT_EQ(r.size(), 1u);
  EXPECT_NEAR(geom2::area(r), 6, 1e-12);
  const auto b = geom2::bounds(r);
  EXPECT_NEAR(b.lo.x, 100, 1e-12);
  EXPECT_NEAR(b.hi.x, 102, 1e-12);
  EXPECT_NEAR(b.hi.y, 3, 1e-12);
  // A rotation keeps the area, a skew keeps it too (det 1); the element's own transform
  // comes after its group's.
  r = region("<g transform='rotate(30 50 50)'><rect x='40' y='40' width='20' height='10' transform='skewX(20)'/></g>");
  EXPECT_NEAR(geom2::area(r), 200, 1e-9);
  // A mirroring transform (det < 0) still gives counter-clockwise outer loops.
  r = region("<g transform='scale(-1 1)'><path d='M0 0H10V10H0Z M2 2V8H8V2Z'/></g>");
  EXPECT_EQ(holeCount(r), 1u);
  EXPECT_NEAR(geom2::area(r), 100 - 36, 1e-9);
  expectWellFormed(r);
  // Overlapping shapes are united (the overlap is cut once).
  r = region("<rect width='10' height='10'/><rect x='5' y='5' width='10' height='10'/>");
  ASSERT_EQ(r.size(), 1u);
  EXPECT_NEAR(geom2::area(r), 175, 1e-9);
  // Hidden, unfilled and defs content is not cut.
  r = region("<rect width='10' height='10'/><rect x='20' width='5' height='5' fill='none'/>"
             "<rect x='40' width='5' height='5' style='display:none'/><defs><rect x='60' width='5' height='5'/></defs>");
  EXPECT_NEAR(geom2::area(r), 100, 1e-9);
}

TEST(SvgShapes, BadDesignsGiveTheirErrors) {
  // Text must be converted to paths; images traced; clones unlinked: each names file and line.
  std::string e = errorOf([] { design("<rect width='1' height='1'/>\n<text x='0' y='0'>福</text>"); });
  EXPECT_NE(e.find("test.svg:4"), std::string::npos) << e;
  EXPECT_NE(e.find("convert the text to paths"), std::string::npos) << e;
  e = errorOf([] { design("<image href='x.png' width='10' height='10'/>"); });
  EXPECT_NE(e.find("trace the bitmap"), std::string::npos) << e;
  e = errorOf([] { design("<use href='#a'/>"); });
  EXPECT_NE(e.find("unlink the clone"), std::string::npos) << e;
  // A path that crosses itself is refused, naming its id.
  e = errorOf([] { region("<path id='bowtie' d='M0 0 L10 10 L10 0 L0 10 Z'/>"); });
  EXPECT_NE(e.find("path 'bowtie'"), std::string::npos) << e;
  EXPECT_NE(e.find("crosses itself"), std::string::npos) << e;
  // Nothing closed to cut: open paths, lines and polylines only.
  e = errorOf([] { region("<path d='M0 0 L10 10'/><line x1='0' y1='0' x2='5' y2='5'/><polyline points='0,0 1,0 1,1'/>"); });
  EXPECT_NE(e.find("no closed shapes"), std::string::npos) << e;
  e = errorOf([] { region("<g></g>"); });
  EXPECT_NE(e.find("no closed shapes"), std::string::npos) << e;
  // Not XML, not SVG, bad path data with its line.
  e = errorOf([] { io::svgDesignFromText("<svg><rect></svg>", "bad.svg"); });
  EXPECT_NE(e.find("bad.svg:1"), std::string::npos) << e;
  EXPECT_NE(e.find("XML"), std::string::npos) << e;
  e = errorOf([] { io::svgDesignFromText("<html/>", "x.svg"); });
  EXPECT_NE(e.find("not an SVG document"), std::string::npos) << e;
  e = errorOf([] { design("\n\n<path id='p7' d='M0 0 L 5'/>"); });
  EXPECT_NE(e.find("test.svg:5"), std::string::npos) << e;
  EXPECT_NE(e.find("p7"), std::string::npos) << e;
  // Crossing subpaths of opposite direction under nonzero.
  e = errorOf([] { region("<path id='x' d='M0 0H10V10H0Z M5 5V15H15V5Z'/>"); });
  EXPECT_NE(e.find("opposite directions"), std::string::npos) << e;
  EXPECT_EQ(errorOf([] { io::readSvgDesign("/nonexistent/design.svg"); }).find("cannot open"), std::string("/nonexistent/design.svg: ").size());
}

TEST(SvgPattern, SizeCentreAndYUp) {
  // A 40 x 20 rect at the top of the page and a small square below it.
  const std::string body = "<rect x='10' y='10' width='40' height='20'/><rect x='25' y='40' width='10' height='10'/>";
  auto r = pattern::buildSvgPatternDetailed(inputFor(body, {{"size", 2.0}}));
  geom2::Box2 b = geom2::bounds(r.polygons);
  // Bounds 40 x 40 (y from 10 to 50) -> larger side 2; centred on the anchor.
  EXPECT_NEAR(b.hi.x - b.lo.x, 2, 1e-9);
  EXPECT_NEAR(b.hi.y - b.lo.y, 2, 1e-9);
  EXPECT_NEAR(b.lo.x + b.hi.x, 0, 1e-9);
  EXPECT_NEAR(b.lo.y + b.hi.y, 0, 1e-9);
  EXPECT_NEAR(geom2::area(r.polygons), (800 + 100) * 0.05 * 0.05, 1e-9);
  // y up: the big rect (top of the page) is the upper piece.
  for (const auto& p : r.polygons) {
    const auto pb = geom2::bounds(p.outer);
    if (pb.hi.x - pb.lo.x > 1.5) EXPECT_GE(pb.lo.y, -1e-12); else EXPECT_LT(pb.hi.y, 0);
  }
  expectWellFormed(r.polygons);
  // width instead of size, and a given centre: the SVG point (10, 10) lands on the anchor.
  r = pattern::buildSvgPatternDetailed(inputFor(body, {{"width", 4.0}, {"centre", 1}, {"cx", 10}, {"cy", 10}}));
  b = geom2::bounds(r.polygons);
  EXPECT_NEAR(b.hi.x - b.lo.x, 4, 1e-9);
  EXPECT_NEAR(b.lo.x, 0, 1e-9);
  EXPECT_NEAR(b.hi.y, 0, 1e-9);
  EXPECT_NEAR(r.toSvg(Vec2(0)).x, 10, 1e-12);
  // The sampling tolerance is in model units: the same circle at size 10 gets more vertices.
  const auto small = pattern::buildSvgPattern(inputFor("<circle r='1'/>", {{"size", 1.0}}));
  const auto large = pattern::buildSvgPattern(inputFor("<circle r='1'/>", {{"size", 10.0}}));
  EXPECT_GT(large[0].outer.size(), 2 * small[0].outer.size());
  const double exact = kPi * 25;
  EXPECT_NEAR(geom2::area(large), exact, 2 * kPi * 5 * 1e-3);
  // Through the registry like any pattern; missing design is a clear error.
  EXPECT_NEAR(geom2::area(pattern::buildPattern("svg", inputFor(body, {{"size", 2.0}}))), 2.25, 1e-9);
  EXPECT_NE(errorOf([] { pattern::buildPattern("svg", pattern::PatternInput{}); }).find("needs a design"), std::string::npos);
  EXPECT_NE(errorOf([&] { pattern::buildPattern("svg", inputFor(body, {{"size", -1.0}})); }).find("out of range"), std::string::npos);
}

TEST(Manufacturability, ARingOfTouchingHolesFallsApart) {
  // Twelve circles on a ring, each overlapping its neighbours: the union is one piece with a
  // hole, and the paper disc inside it falls out.
  std::string body;
  const double R = 30, r = 8.5;  // neighbours 2 R sin(15 deg) = 15.5 apart < 2 r
  for (int i = 0; i < 12; ++i) {
    const double a = 2 * kPi * i / 12;
    body += "<circle cx='" + std::to_string(50 + R * std::cos(a)) + "' cy='" + std::to_string(50 + R * std::sin(a)) +
            "' r='" + std::to_string(r) + "'/>";
  }
  const geom2::PolygonSet set = region(body);
  ASSERT_EQ(set.size(), 1u);
  ASSERT_EQ(set[0].holes.size(), 1u);
  const auto rep = pattern::checkManufacturability(set, 0.5);
  EXPECT_FALSE(rep.onePiece());
  EXPECT_FALSE(rep.ok());
  EXPECT_NEAR(rep.islands[0].at.x, 50, 0.5);
  EXPECT_NEAR(rep.islands[0].at.y, 50, 0.5);
  EXPECT_NE(rep.problems().find("falls apart"), std::string::npos);
  // As a pattern it is refused by default, and cut with a warning when asked.
  const std::string e = errorOf([&] { pattern::buildSvgPattern(inputFor(body)); });
  EXPECT_NE(e.find("falls apart"), std::string::npos) << e;
  EXPECT_NE(e.find("params.check"), std::string::npos) << e;
  EXPECT_NO_THROW(pattern::buildSvgPattern(inputFor(body, {{"check", 1}})));
  // The same circles a little smaller no longer touch: one piece, bridges about 15.5 - 2 r.
  std::string apart;
  const double r2 = 6.5;
  for (int i = 0; i < 12; ++i) {
    const double a = 2 * kPi * i / 12;
    apart += "<circle cx='" + std::to_string(50 + R * std::cos(a)) + "' cy='" + std::to_string(50 + R * std::sin(a)) +
             "' r='" + std::to_string(r2) + "'/>";
  }
  const auto ok = pattern::checkManufacturability(region(apart), 0.5);
  EXPECT_TRUE(ok.onePiece());
  ASSERT_TRUE(ok.narrowestBridge);
  EXPECT_NEAR(ok.narrowestBridge->width, 2 * R * std::sin(kPi / 12) - 2 * r2, 0.01);
}

TEST(Manufacturability, NarrowestBridgeOfAKnownDesign) {
  // Three bars 10 wide: gaps of 3 and 5 between them. In model units at size 2.3 (width 23 ->
  // 0.1 per SVG unit) the narrowest bridge is 0.3 at x = 11.5 (SVG units).
  const std::string body = "<rect x='0' y='0' width='10' height='30'/><rect x='13' y='0' width='10' height='30'/>"
                           "<rect x='28' y='0' width='10' height='30'/>";
  const auto r = pattern::buildSvgPatternDetailed(inputFor(body, {{"width", 3.8}, {"min_width", 0.2}}));
  ASSERT_TRUE(r.check.narrowestBridge);
  EXPECT_NEAR(r.check.narrowestBridge->width, 0.3, 1e-9);
  EXPECT_NEAR(0.5 * (r.check.narrowestBridge->p.x + r.check.narrowestBridge->q.x), 11.5, 1e-9);
  EXPECT_TRUE(r.check.ok());
  // Ask for 0.35: refused, naming the bridge and where it is.
  const std::string e = errorOf([&] { pattern::buildSvgPattern(inputFor(body, {{"width", 3.8}, {"min_width", 0.35}})); });
  EXPECT_NE(e.find("narrowest paper bridge is 0.3 wide at (11.5"), std::string::npos) << e;
  // A thin hole (a slot 0.05 wide in model units) fails the width check too.
  const std::string slot = "<path d='M0 0 H10 H20 H30 H40 H50 H60 H70 H80 H90 H100 V0.5 H95 H85 H75 H65 H55 H45 H35 H25 H15 H5 H0 Z'/>";
  const std::string e2 = errorOf([&] { pattern::buildSvgPattern(inputFor(slot, {{"size", 10.0}, {"min_width", 0.1}})); });
  EXPECT_NE(e2.find("sliver"), std::string::npos) << e2;
}

TEST(SvgPattern, CutIntoAPlaneRemovesExactlyItsArea) {
  // A flower-like design: a centre disc and six petal ellipses around it, not touching.
  std::string body = "<circle cx='0' cy='0' r='10'/>";
  for (int i = 0; i < 6; ++i)
    body += "<ellipse cx='0' cy='-24' rx='5' ry='10' transform='rotate(" + std::to_string(60 * i) + ")'/>";
  const surface::Mesh grid = surface::makeGrid(48, 4.0, 0.25);
  scene::Placement p;
  p.pattern = "svg";
  p.svgDesign = std::make_shared<const pattern::SvgDesign>(design(body));
  p.params = {{"size", 1.2}};
  p.rotationDeg = 17;
  std::size_t seed = 0;
  double bd = 1e300;
  for (std::size_t f = 0; f < grid.faceCount(); ++f) {
    const auto q = grid.facePositions(surface::FaceId(f));
    const double d = glm::length((q[0] + q[1] + q[2]) / 3.0);
    if (d < bd) bd = d, seed = f;
  }
  const scene::PlaceResult r = scene::placePattern(grid, p, {surface::FaceId(seed), Vec3(0.2, 0.3, 0.5)}, {});
  EXPECT_EQ(r.report.patternLoops, 7u);
  EXPECT_NEAR(test::totalArea(grid) - test::totalArea(r.cut.mesh), r.report.patternArea, 1e-9);
  EXPECT_EQ(surface::analyzeTopology(r.cut.mesh).boundaryLoops, 1u + 7u);
  // And that area is the design's: disc + six ellipses, scaled by 1.2 / 68 per SVG unit,
  // within the sampling tolerance (0.002 model units) times the perimeter.
  const double s = 1.2 / 68.0;
  const double exact = (kPi * 100 + 6 * kPi * 50) * s * s;
  EXPECT_NEAR(r.report.patternArea, exact, 0.002 * (2 * kPi * 10 + 6 * 2 * kPi * 7.9) * s);
}

TEST(SvgPathData, RandomTextIsParsedOrRefusedNeverCrashes) {
  // A cheap stand-in for a fuzzer: random strings over the grammar's alphabet either parse or
  // throw jz::Error(ParseError); what parses samples into finite points.
  std::mt19937 rng(11);
  const std::string alphabet = "MmLlHhVvCcSsQqTtAaZz0123456789.-+eE ,\t";
  std::size_t parsed = 0;
  for (int i = 0; i < 20000; ++i) {
    std::string d = (i % 3 == 0) ? "M0 0" : "";
    const int len = int(rng() % 40);
    for (int k = 0; k < len; ++k) d += alphabet[rng() % alphabet.size()];
    try {
      const auto sp = pattern::parsePathData(d, "fuzz");
      ++parsed;
      pattern::SvgDesign des;
      des.source = "fuzz";
      pattern::SvgShape shape;
      shape.element = "path";
      shape.subpaths = sp;
      for (auto& s : shape.subpaths) s.closed = true;
      des.shapes.push_back(shape);
      try {
        const auto r = pattern::designRegion(des, 1e-2);
        for (const auto& p : r)
          for (const Vec2& v : p.outer) ASSERT_TRUE(std::isfinite(v.x) && std::isfinite(v.y)) << d;
      } catch (const Error& e) {
        EXPECT_NE(e.code(), ErrorCode::Internal) << d << ": " << e.what();
      }
    } catch (const Error& e) {
      EXPECT_EQ(e.code(), ErrorCode::ParseError) << d;
    }
    try {
      (void)pattern::parseTransform(d.substr(0, d.size() / 2), "fuzz");
    } catch (const Error& e) {
      EXPECT_EQ(e.code(), ErrorCode::ParseError) << d;
    }
  }
  EXPECT_GT(parsed, 100u);
}

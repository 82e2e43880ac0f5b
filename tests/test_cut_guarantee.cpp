// Every cut is the one that was asked for: a pattern whose motifs overlap is refused naming
// them (or, with params.check = 1, cut with a warning), a hole that encloses paper is refused,
// and a cut that succeeds removes between 0.67 and 1.5 times the pattern's area, never less.
#include <gtest/gtest.h>

#include <random>

#include "view/camera.h"
#include "core/error.h"
#include "geom2/boolean.h"
#include "io/mesh_io.h"
#include "io/scene_json.h"
#include "pattern/pattern_registry.h"
#include "pattern/piece_check.h"
#include "scene/engine.h"
#include "scene/place_pattern.h"
#include "surface/primitives.h"
#include "surface/ray_pick.h"
#include "surface/topology.h"
#include "mesh_checks.h"
#include "test_support.h"

using namespace jz;

namespace {

std::string errorOf(const std::function<void()>& f) {
  try {
    f();
  } catch (const Error& e) {
    return e.what();
  }
  return {};
}

struct Overlap {
  const char* pattern;
  std::map<std::string, double> params;
  const char* motif;    // what the message names
  const char* advice;   // a parameter the advice names
  std::size_t holes;    // the pattern's holes at these parameters, when none overlapped
};

// The three placements a user met on the bull (bull camera, pixel (930, 360), scale 0.13):
// every parameter inside its range, and the motifs overlap.
const std::vector<Overlap>& bullOverlaps() {
  static const std::vector<Overlap> cases = {
      {"circular", {{"l_w", 0.3}}, "crescent", "l_w", 8},
      {"flower", {{"n", 12}, {"w_p", 0.4}}, "petal", "w_p", 13},
      {"crescent-bars", {{"d_s", 0.02}, {"l_w", 0.08}}, "crescent", "d_s", 7},
  };
  return cases;
}

scene::Placement placementOf(const Overlap& o, int check) {
  scene::Placement p;
  p.pattern = o.pattern;
  p.params = o.params;
  if (check >= 0) p.params["check"] = check;
  p.scale = 0.13;
  return p;
}

// The bull and the surface point under pixel (930, 360) of its example camera.
struct Bull {
  surface::Mesh mesh;
  scene::SurfaceAnchor anchor;
};
const Bull& bull() {
  static const Bull b = [] {
    const scene::Scene s = io::readScene(test::examplePath("bull.scene.json"));
    Bull out{io::readMesh(test::examplePath("cgal_bull.obj")), {}};
    std::vector<surface::FaceId> faceOf;
    const TriangleSoup soup = out.mesh.toSoup(&faceOf);
    const auto hit = surface::pickRay(soup, s.camera.rayThroughPixel(930, 360));
    if (!hit) throw std::runtime_error("pixel (930, 360) misses the bull");
    const surface::FaceId f = faceOf[hit->triangle];
    out.anchor.face = f;
    // Barycentric coordinates of the hit in the face (the Gram system of its two edges).
    const auto q = out.mesh.facePositions(f);
    const Vec3 e1 = q[1] - q[0], e2 = q[2] - q[0], d = hit->point - q[0];
    const double a = glm::dot(e1, e1), bb = glm::dot(e1, e2), c = glm::dot(e2, e2);
    const double det = a * c - bb * bb, s1 = (c * glm::dot(d, e1) - bb * glm::dot(d, e2)) / det,
                 s2 = (a * glm::dot(d, e2) - bb * glm::dot(d, e1)) / det;
    out.anchor.bary = Vec3(1 - s1 - s2, s1, s2);
    return out;
  }();
  return b;
}

}  // namespace

TEST(PieceCheck, OverlappingMotifsAreRefusedNamingThemAndTheParameterToChange) {
  for (const Overlap& o : bullOverlaps()) {
    SCOPED_TRACE(o.pattern);
    pattern::PatternInput in;
    in.params = pattern::resolveParams(o.pattern, o.params);
    in.scale = 0.13;  // tolerance and minimum feature as a placement gives them (pattern units)
    in.tolerance = scene::kPatternTolerance;
    in.minFeature = scene::kPatternMinFeature;
    const std::string why = errorOf([&] { pattern::buildPattern(o.pattern, in); });
    EXPECT_NE(why.find(std::string("pattern '") + o.pattern + "'"), std::string::npos) << why;
    EXPECT_NE(why.find(o.motif), std::string::npos) << why;
    EXPECT_NE(why.find("overlap"), std::string::npos) << why;
    EXPECT_NE(why.find(o.advice), std::string::npos) << why;
    EXPECT_NE(why.find("params.check to 1"), std::string::npos) << why;
    // The defaults of the same pattern build, as many holes as motifs.
    pattern::PatternInput plain = in;
    plain.params = {};
    EXPECT_EQ(errorOf([&] { pattern::buildPattern(o.pattern, plain); }), "");
  }
}

TEST(PieceCheck, CheckOneBuildsTheMergedHolesAndSaysSo) {
  for (const Overlap& o : bullOverlaps()) {
    SCOPED_TRACE(o.pattern);
    pattern::PatternInput in;
    pattern::ParamValues given = o.params;
    given["check"] = 1;
    in.params = pattern::resolveParams(o.pattern, given);
    in.scale = 0.13;
    in.tolerance = scene::kPatternTolerance;
    in.minFeature = scene::kPatternMinFeature;
    std::vector<std::string> warnings;
    in.warnings = &warnings;
    const geom2::PolygonSet set = pattern::buildPattern(o.pattern, in);
    ASSERT_FALSE(warnings.empty());
    EXPECT_NE(warnings.front().find("overlap"), std::string::npos) << warnings.front();
    // The motifs merged: fewer holes than the pattern has.
    EXPECT_LT(set.size(), o.holes);
    // check = 0: the same, without a word.
    given["check"] = 0;
    in.params = pattern::resolveParams(o.pattern, given);
    warnings.clear();
    EXPECT_EQ(pattern::buildPattern(o.pattern, in).size(), set.size());
    EXPECT_TRUE(warnings.empty());
  }
}

TEST(PieceCheck, AHoleThatEnclosesPaperIsAnIslandAndAHoleInTwoPartsIsSaid) {
  // A square frame of four bars meant as one hole: the paper inside falls out.
  pattern::PatternBuild frame;
  auto bar = [](double x0, double y0, double x1, double y1) {
    return geom2::Loop{{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}};
  };
  frame.add(bar(0, 0, 4, 1), "the bottom");
  frame.add(bar(3, 0, 4, 4), "the right");
  frame.add(bar(0, 3, 4, 4), "the top");
  frame.add(bar(0, 0, 1, 4), "the left");
  frame.hole.assign(4, 0);
  EXPECT_FALSE(pattern::overlappingMotifs(frame));  // one hole: its motifs may overlap
  const auto united = geom2::unionOfLoops(frame.loops);
  const auto island = pattern::unitedHolesProblem(frame, united);
  ASSERT_TRUE(island);
  EXPECT_NE(island->find("island of paper (area 4 near (2, 2))"), std::string::npos) << *island;
  // The same bars as four holes: they overlap, and the message names two of them.
  pattern::PatternBuild four = frame;
  four.hole.clear();
  const auto overlap = pattern::overlappingMotifs(four);
  ASSERT_TRUE(overlap);
  EXPECT_NE(overlap->find("overlap or touch"), std::string::npos) << *overlap;
  EXPECT_NE(overlap->find("the "), std::string::npos) << *overlap;
  // Two bars apart, meant as one hole: two outlines where the pattern has one.
  pattern::PatternBuild apart;
  apart.add(bar(0, 0, 1, 1), "");
  apart.add(bar(2, 0, 3, 1), "");
  apart.hole = {0, 0};
  const auto split = pattern::unitedHolesProblem(apart, geom2::unionOfLoops(apart.loops));
  ASSERT_TRUE(split);
  EXPECT_NE(split->find("2 holes where the pattern has 1"), std::string::npos) << *split;
  // Apart and meant apart: nothing to say.
  apart.hole.clear();
  EXPECT_FALSE(pattern::overlappingMotifs(apart));
  EXPECT_FALSE(pattern::unitedHolesProblem(apart, geom2::unionOfLoops(apart.loops)));
}

TEST(CutGuarantee, TheBullsOverlapsAreRefusedAndCheckOneCutsThemWithAWarning) {
  const Bull& b = bull();
  const std::size_t components = surface::analyzeTopology(b.mesh).components;
  for (const Overlap& o : bullOverlaps()) {
    SCOPED_TRACE(o.pattern);
    scene::Scene doc;
    doc.placements = {placementOf(o, -1)};
    scene::Engine strict(b.mesh);
    try {
      strict.update(doc, {b.anchor});
      FAIL() << "overlapping motifs were cut";
    } catch (const Error& e) {
      EXPECT_TRUE(e.isUserError());
      EXPECT_NE(std::string(e.what()).find("placement 0"), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find("overlap"), std::string::npos) << e.what();
    }
    EXPECT_EQ(strict.live().faceCount(), b.mesh.faceCount());  // the engine stays as it was
    doc.placements = {placementOf(o, 1)};
    scene::Engine warned(b.mesh);
    ASSERT_NO_THROW(warned.update(doc, {b.anchor}));
    const scene::PlacementStatus& st = warned.status()[0];
    ASSERT_TRUE(st.cut);
    ASSERT_FALSE(st.report.warnings.empty());
    EXPECT_NE(st.report.warnings[0].find("overlap"), std::string::npos);
    const surface::Mesh cut = warned.exportMesh();
    EXPECT_LT(surface::analyzeTopology(cut).boundaryLoops, o.holes);  // merged
    // The fat circular crescents leave their star of paper loose: the warning was not idle.
    if (std::string(o.pattern) == "circular") {
      EXPECT_GT(surface::analyzeTopology(cut).components, components);
    }
  }
}

TEST(CutGuarantee, ACutThatSucceedsRemovesBetweenTwoThirdsAndOneAndAHalfOfThePattern) {
  // Random placements on a real model and a thin torus: whatever is cut keeps the band.
  const surface::Mesh cow = io::readMesh(test::dataPath("cgal_cow.obj"));
  const surface::Mesh tube = surface::makeTorus(1.0, 0.08, 96, 12);
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(0, 1);
  const char* patterns[] = {"eye1", "circular", "flower", "nose", "sawtooth", "mouth"};
  std::size_t cut = 0, small = 0;
  for (const surface::Mesh* m : {&cow, &tube}) {
    const double diag = m->bounds().diagonal();
    for (int i = 0; i < 24; ++i) {
      scene::Placement p;
      p.pattern = patterns[rng() % 6];
      p.scale = diag * (0.02 + 0.2 * u(rng));
      const scene::SurfaceAnchor a{surface::FaceId(rng() % m->faceCount()), Vec3(1.0 / 3)};
      try {
        const scene::PlaceResult r = scene::placePattern(*m, p, a);
        ++cut;
        const double ratio = r.cut.removedArea / r.report.patternArea;
        EXPECT_GE(ratio, 0.67 - 1e-9) << p.pattern << " scale " << p.scale;
        EXPECT_LE(ratio, 1.5 + 1e-9) << p.pattern << " scale " << p.scale;
        EXPECT_LE(r.report.reach, 1.25 + 1e-9);
      } catch (const Error& e) {
        EXPECT_TRUE(e.isUserError()) << e.what();
        if (std::string(e.what()).find("allowed 0.67 to 1.5") != std::string::npos) ++small;
      }
    }
  }
  EXPECT_GT(cut, 10u);   // the band is not kept by refusing everything
  EXPECT_GT(small, 0u);  // and the large ones on the tube met the guarantee, not another refusal
}

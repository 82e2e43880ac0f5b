// Every named pattern: well-formed over a sweep of each parameter's range, closed forms,
// symmetry, containment, monotone response, and the out-of-range message.
#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <set>

#include "core/error.h"
#include "geom2/polygon.h"
#include "pattern/common_params.h"
#include "pattern/feature_check.h"
#include "pattern/free_line.h"
#include "pattern/pattern_registry.h"

using namespace jz;
using namespace jz::pattern;

namespace {

/// Closed (>= 3 vertices, last != first: the loop closes implicitly), simple, oriented, pairwise
/// disjoint pieces, no thin feature (measured at featureThreshold, as buildPattern does).
void expectWellFormed(const geom2::PolygonSet& set, double minFeature, const std::string& what) {
  SCOPED_TRACE(what);
  ASSERT_FALSE(set.empty());
  for (const geom2::Polygon& p : set) {
    ASSERT_GE(p.outer.size(), 3u);
    EXPECT_NE(p.outer.front(), p.outer.back());
    EXPECT_TRUE(geom2::isSimple(p.outer));
    EXPECT_GT(geom2::signedArea(p.outer), 0);
    for (const geom2::Loop& h : p.holes) {
      EXPECT_TRUE(geom2::isSimple(h));
      EXPECT_LT(geom2::signedArea(h), 0);
      for (const Vec2& v : h) EXPECT_TRUE(geom2::contains(p.outer, v));
    }
  }
  // Pieces are disjoint: no vertex of one piece is inside another.
  for (std::size_t i = 0; i < set.size(); ++i)
    for (std::size_t j = 0; j < set.size(); ++j)
      if (i != j) {
        const geom2::Box2 bi = geom2::bounds(set[i].outer), bj = geom2::bounds(set[j].outer);
        if (bi.hi.x < bj.lo.x || bj.hi.x < bi.lo.x || bi.hi.y < bj.lo.y || bj.hi.y < bi.lo.y)
          continue;
        for (const Vec2& v : set[i].outer) EXPECT_FALSE(geom2::contains(set[j], v));
      }
  EXPECT_FALSE(findThinFeature(set, minFeature).has_value());
}

double areaOf(const std::string& id, const ParamValues& v, double tol = 1e-4) {
  PatternInput in;
  in.params = resolveParams(id, v);
  in.tolerance = tol;
  return geom2::area(buildPattern(id, in));
}

}  // namespace

TEST(AllPatterns, DefaultsBuildWellFormed) {
  for (const PatternInfo& info : allPatterns()) {
    PatternInput in;
    expectWellFormed(buildPattern(info.id, in), featureThreshold(in.minFeature, in.tolerance), info.id);
  }
}

TEST(AllPatterns, SweepOfEveryParameterRangeIsWellFormedOrRejectedByName) {
  for (const PatternInfo& info : allPatterns()) {
    int built = 0, total = 0;
    for (const ParamSpec& s : info.params) {
      int builtHere = 0;
      // 41 samples: a shared length such as l_w has a range of which only the first few
      // percent keep one pattern's motifs apart (crescent-bars at its default spacing).
      for (int k = 0; k <= 40; ++k) {
        PatternInput in;
        in.tolerance = 2e-3;
        in.minFeature = 0.002;
        const double value = s.minValue + (s.maxValue - s.minValue) * k / 40.0;
        ++total;
        try {
          in.params = resolveParams(info, {{s.name, value}});  // the last sample may round past max
          const geom2::PolygonSet set = buildPattern(info.id, in);
          expectWellFormed(set, featureThreshold(in.minFeature, in.tolerance),
                           info.id + "." + s.name + "=" + formatNumber(value));
          ++built;
          ++builtHere;
        } catch (const Error& e) {
          EXPECT_EQ(e.code(), ErrorCode::InvalidArgument) << e.what();
          EXPECT_EQ(std::string(e.what()).rfind("pattern '" + info.id + "': ", 0), 0u) << e.what();
        }
      }
      // Every parameter has a usable stretch of its range around the defaults.
      EXPECT_GE(builtHere, 3) << info.id << "." << s.name;
    }
    EXPECT_GE(built, total / 2) << info.id;
  }
}

TEST(AllPatterns, OutOfRangeValuesFailNamingPatternParameterAndRange) {
  for (const PatternInfo& info : allPatterns())
    for (const ParamSpec& s : info.params)
      for (double bad : {s.maxValue + 1.0, s.minValue - 1.0}) {
        PatternInput in;
        try {
          in.params = resolveParams(info, {{s.name, bad}});  // what buildPattern builds from
          buildPattern(info.id, in);
          ADD_FAILURE() << info.id << "." << s.name << " = " << bad << " accepted";
        } catch (const Error& e) {
          EXPECT_EQ(e.code(), ErrorCode::InvalidArgument);
          EXPECT_EQ(std::string(e.what()),
                    "pattern '" + info.id + "': parameter '" + s.name + "' = " +
                        formatNumber(bad) + " is out of range [" + formatNumber(s.minValue) +
                        ", " + formatNumber(s.maxValue) + "]");
        }
      }
}

TEST(AllPatterns, ASharedParameterHasOneUnitAndRangeEverywhere) {
  // One declaration each (pattern/common_params.h): a name two patterns share means the same
  // quantity with the same unit and range in both (scene files, `jianzhi patterns`, the
  // viewer's sliders and animation keys read these tables). Three are other quantities under
  // a name another pattern uses, and keep their own ranges: the flower's petal count (against
  // circular's axis count), the region's bar direction (against the bars' angle from their
  // central line) and the region's crescent slot (against a crescent's base length).
  const std::set<std::string> ownRanges{"flower.n", "crescent-region.theta_s", "crescent-region.l_cs"};
  std::map<std::string, std::pair<std::string, const ParamSpec*>> first;
  std::size_t shared = 0;
  for (const PatternInfo& info : allPatterns())
    for (const ParamSpec& s : info.params) {
      if (ownRanges.count(info.id + "." + s.name)) continue;
      const auto [it, inserted] = first.emplace(s.name, std::make_pair(info.id, &s));
      if (inserted) continue;
      ++shared;
      const ParamSpec& f = *it->second.second;
      const std::string both = s.name + " in " + it->second.first + " and " + info.id;
      EXPECT_EQ(s.unit, f.unit) << both;
      EXPECT_EQ(s.minValue, f.minValue) << both;
      EXPECT_EQ(s.maxValue, f.maxValue) << both;
      EXPECT_EQ(s.integer, f.integer) << both;
    }
  EXPECT_GE(shared, 15u);  // l_w alone is in seven patterns
  // The reused declaration is what the patterns hold.
  EXPECT_EQ(findParam(patternInfo("eye1"), "l_w")->maxValue, common::crescentWidth(0.1).maxValue);
  EXPECT_EQ(findParam(patternInfo("sawtooth"), "l_w")->minValue, common::crescentWidth(0.1).minValue);
}

TEST(Circular, AreaIsNCrescentsAndSymmetryIsNFold) {
  for (int n : {2, 3, 5, 8, 13}) {
    const ParamValues v{{"n", n}, {"d_c", 0.15}};
    PatternInput in;
    in.params = resolveParams("circular", v);
    in.tolerance = 1e-4;
    const geom2::PolygonSet set = buildPattern("circular", in);
    ASSERT_EQ(set.size(), std::size_t(n));
    EXPECT_NEAR(geom2::area(set), n * 0.625 * 0.05 * 0.4, 1e-3 * n * 0.0125);
    // Rotating by 2 pi / n maps every vertex onto a vertex of the pattern.
    std::vector<Vec2> all;
    for (const auto& p : set) all.insert(all.end(), p.outer.begin(), p.outer.end());
    auto nearestDist = [&](const Vec2& q) {
      double d = 1e9;
      for (const Vec2& v : all) d = std::min(d, glm::length(v - q));
      return d;
    };
    for (std::size_t i = 0; i < all.size(); i += 3)
      EXPECT_LT(nearestDist(rotate2(all[i], 2 * kPi / n)), 1e-9) << n;
    // ... but not by half that angle (the symmetry is exactly n-fold, not 2n-fold).
    double worst = 0;
    for (const Vec2& v : all) worst = std::max(worst, nearestDist(rotate2(v, kPi / n)));
    EXPECT_GT(worst, 1e-3) << n;
  }
}

TEST(CrescentRegion, CrescentsStayInsideAConcaveRegion) {
  // An L-shaped region (concave): bars cross it in one or two intervals.
  const geom2::Loop L{{-1, -1}, {1, -1}, {1, 0}, {0, 0}, {0, 1}, {-1, 1}};
  for (double theta : {0.0, 30.0, 90.0, -45.0})
    for (double lcs : {0.12, 0.2, 0.35}) {
      PatternInput in;
      in.region = L;
      in.params = resolveParams("crescent-region", {{"theta_s", theta}, {"l_cs", lcs}, {"d_s", 0.6 * lcs}});
      const geom2::PolygonSet set = buildPattern("crescent-region", in);
      expectWellFormed(set, featureThreshold(in.minFeature, in.tolerance), "L region");
      EXPECT_GT(set.size(), 5u);
      for (const auto& p : set)
        for (const Vec2& v : p.outer) EXPECT_TRUE(geom2::contains(L, v));
      // Every crescent is the same motif: total area = count * 0.625 * l_w * (l_cs - gap).
      EXPECT_NEAR(geom2::area(set), set.size() * 0.625 * 0.03 * (lcs - 0.03),
                  0.01 * set.size() * 0.625 * 0.03 * lcs);
    }
}

TEST(CrescentRegion, EveryOtherBarIsOffsetByHalfAStep) {
  PatternInput in;
  in.region = {{-2, -2}, {2, -2}, {2, 2}, {-2, 2}};
  in.params = resolveParams("crescent-region", {{"l_cs", 0.2}, {"d_s", 0.15}, {"theta_s", 0}});
  const PatternBuild parts = buildPatternParts("crescent-region", in);
  // Group the crescents' first horns (vertex 0) by bar (y) and compare x phases of rows.
  std::map<long, std::vector<double>> rows;
  for (const auto& l : parts.loops) rows[std::lround(l[0].y / 0.15)].push_back(l[0].x);
  ASSERT_GE(rows.size(), 4u);
  for (const auto& [row, xs] : rows) {
    const double phase = (row % 2 != 0) ? 0.1 : 0.0;
    for (double x : xs) {
      const double r = std::remainder(x - 0.015 - phase, 0.2);
      EXPECT_NEAR(r, 0.0, 1e-9) << "row " << row;
    }
  }
}

TEST(CrescentRegion, ThousandCrescents) {
  PatternInput in;
  geom2::Loop big;
  for (int i = 0; i < 128; ++i) {
    const double a = 2 * kPi * i / 128;
    big.push_back({2.3 * std::cos(a), 1.7 * std::sin(a)});
  }
  in.region = big;
  in.params = resolveParams("crescent-region", {{"l_cs", 0.16}, {"d_s", 0.07}});
  const geom2::PolygonSet set = buildPattern("crescent-region", in);
  EXPECT_GE(set.size(), 1000u);
  EXPECT_LT(set.size(), 1300u);
}

// Rows closer than the crescents are tall overlap: refused before any union, naming two
// crescents and d_s (fuzz_pattern: 2,807 such crescents merged into one hole took CGAL over a
// minute; fuzz/corpus/pattern/crescent_region_overlapping_rows). Rows just apart still build,
// every crescent a hole of its own.
TEST(CrescentRegion, OverlappingRowsAreRefusedAndSeparateRowsBuilt) {
  PatternInput in;
  in.region = {{-0.6, -0.6}, {0.6, -0.6}, {0.6, 0.6}, {-0.6, 0.6}};
  const double lcs = 0.25, camber = 0.9, gap = 0.03, lw = 0.03;
  const double top = camber * (lcs - gap) + 0.5 * lw;  // the crescent's apex above its bar
  in.params = resolveParams("crescent-region", {{"l_cs", lcs}, {"camber", camber}, {"gap", gap}, {"l_w", lw}, {"d_s", 0.15 * top}});
  try {
    (void)buildPattern("crescent-region", in);
    ADD_FAILURE() << "overlapping rows were built";
  } catch (const Error& e) {
    EXPECT_TRUE(e.isUserError());
    const std::string m = e.what();
    EXPECT_NE(m.find("overlap or touch"), std::string::npos) << m;
    EXPECT_NE(m.find("d_s = " + formatNumber(0.15 * top)), std::string::npos) << m;
    EXPECT_EQ(m.rfind("pattern 'crescent-region': crescents ", 0), 0u) << m;
  }
  in.params = resolveParams("crescent-region", {{"l_cs", lcs}, {"camber", camber}, {"gap", gap}, {"l_w", lw}, {"d_s", 1.1 * top}});
  const PatternBuild parts = buildPatternParts("crescent-region", in);
  const geom2::PolygonSet set = buildPattern("crescent-region", in);
  EXPECT_GT(parts.loops.size(), 6u);
  EXPECT_EQ(set.size(), parts.loops.size());
}

TEST(Monotone, AreaGrowsWithWidthLengthAndPetalLength) {
  struct Case {
    std::string id, param;
    double lo, hi;
  };
  for (const Case& c : std::vector<Case>{{"eye1", "l_w", 0.02, 0.2},
                                         {"eye1", "l_e", 0.5, 3.0},
                                         {"eye2", "l_w", 0.02, 0.2},
                                         {"circular", "l_w", 0.015, 0.1},
                                         {"circular", "l_cs", 0.1, 1.0},
                                         {"crescent-bars", "l_w", 0.01, 0.08},
                                         {"crescent-bars", "l_s", 0.2, 1.5},
                                         {"crescent-region", "l_w", 0.01, 0.05},
                                         {"sawtooth", "h_t", 0.02, 0.3},
                                         {"sawtooth", "l_w", 0.05, 0.2},
                                         {"free-line", "w_f", 0.01, 0.1},
                                         {"flower", "l_p", 0.05, 0.8},
                                         {"flower", "w_p", 0.02, 0.3},
                                         {"mouth", "w_m", 0.5, 2.0},
                                         {"nose", "l_w", 0.02, 0.1}}) {
    double prev = 0;
    for (int k = 0; k <= 8; ++k) {
      const double v = c.lo + (c.hi - c.lo) * k / 8;
      const double a = areaOf(c.id, {{c.param, v}});
      EXPECT_GT(a, prev) << c.id << "." << c.param << " = " << v;
      prev = a;
    }
  }
}

TEST(ClosedForms, BarsAndFlowerAreas) {
  const double bars = areaOf("crescent-bars", {{"count", 5}, {"l_s", 0.6}, {"l_w", 0.04}}, 1e-5);
  EXPECT_NEAR(bars, 5 * 0.625 * 0.04 * 0.6, 1e-4);
  const double flower =
      areaOf("flower", {{"n", 7}, {"l_p", 0.4}, {"w_p", 0.1}, {"r_c", 0.1}}, 1e-5);
  EXPECT_NEAR(flower, 7 * 0.625 * 0.1 * 0.4 + kPi * 0.01, 1e-4);
}

TEST(Sawtooth, TeethAddAreaAndUnionWithTheBack) {
  const double back = 0.625 * 0.1 * 1.0;
  for (int n : {1, 5, 9, 20}) {
    PatternInput in;
    in.params = resolveParams("sawtooth", {{"n_t", n}, {"w_t", 0.04}});
    const geom2::PolygonSet set = buildPattern("sawtooth", in);
    ASSERT_EQ(set.size(), 1u) << n;  // teeth are unioned with the crescent back
    // Each tooth adds at most its triangle (0.5 w h) and at least most of it.
    const double teeth = geom2::area(set) - back;
    EXPECT_LT(teeth, n * 0.5 * 0.04 * 0.12 * 1.05);
    EXPECT_GT(teeth, n * 0.5 * 0.04 * 0.12 * 0.8);
  }
}

TEST(FreeLine, TipsAreTheEndPointsAndWidthTapers) {
  PatternInput in;
  in.points = {{0, 0}, {0.3, 0.2}, {0.7, 0.1}, {1.0, 0.3}};
  in.params = resolveParams("free-line", {{"w_f", 0.06}, {"taper", 0.3}});
  const geom2::PolygonSet set = buildPattern("free-line", in);
  ASSERT_EQ(set.size(), 1u);
  const geom2::Loop& l = set[0].outer;
  EXPECT_NE(std::find(l.begin(), l.end(), in.points.front()), l.end());
  EXPECT_NE(std::find(l.begin(), l.end(), in.points.back()), l.end());
  EXPECT_DOUBLE_EQ(freeLineWidth({0.06, 0.3}, 0.0, 1.0), 0.0);
  EXPECT_DOUBLE_EQ(freeLineWidth({0.06, 0.3}, 0.5, 1.0), 0.06);
  EXPECT_GT(freeLineWidth({0.06, 0.3}, 0.01, 1.0), 0.0);  // linear start: a sharp tip
  // Coinciding points and too few points are user errors.
  in.points = {{0, 0}, {0, 0}, {1, 0}};
  EXPECT_THROW(buildPattern("free-line", in), Error);
  in.points = {{0, 0}};
  EXPECT_THROW(buildPattern("free-line", in), Error);
  // A hairpin tighter than the half width is reported.
  in.points = {{0, 0}, {0.5, 0}, {0.52, 0.03}, {0, 0.06}};
  in.params = resolveParams("free-line", {{"w_f", 0.2}});
  EXPECT_THROW(buildPattern("free-line", in), Error);
}

TEST(Flower, PetalsDoNotTouchAcrossTheBloomingRange) {
  for (int k = 0; k <= 10; ++k) {
    const double t = k / 10.0;
    PatternInput in;
    in.params = resolveParams("flower", {{"l_p", 0.05 + 0.4 * t}, {"w_p", 0.02 + 0.16 * t}});
    const geom2::PolygonSet set = buildPattern("flower", in);
    EXPECT_EQ(set.size(), 7u);  // 6 petals + centre
    expectWellFormed(set, featureThreshold(in.minFeature, in.tolerance), "bloom");
  }
}

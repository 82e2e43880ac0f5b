// eye1 / eye2 and the registry API the pipeline consumes: composition, orientation, bridges
// between holes, out-of-range errors.
#include <gtest/gtest.h>

#include "core/error.h"
#include "geom2/polygon.h"
#include "pattern/crescent.h"
#include "pattern/feature_check.h"
#include "pattern/pattern_registry.h"

using namespace jz;
using namespace jz::pattern;

namespace {

std::string errorOf(const std::function<void()>& f) {
  try {
    f();
  } catch (const Error& e) {
    EXPECT_EQ(e.code(), ErrorCode::InvalidArgument);
    return e.what();
  }
  return "";
}

void expectWellFormed(const geom2::PolygonSet& set) {
  for (const geom2::Polygon& p : set) {
    EXPECT_TRUE(geom2::isSimple(p.outer));
    EXPECT_GT(geom2::signedArea(p.outer), 0);
    for (const geom2::Loop& h : p.holes) {
      EXPECT_TRUE(geom2::isSimple(h));
      EXPECT_LT(geom2::signedArea(h), 0);
    }
  }
}

}  // namespace

TEST(Eye1, DefaultsAreAboutOneUnitLongCentredOnTheAnchor) {
  const geom2::PolygonSet set = buildPattern("eye1", {});
  ASSERT_EQ(set.size(), 3u);  // two crescents and a circle, all separate holes
  expectWellFormed(set);
  const geom2::Box2 b = geom2::bounds(set);
  EXPECT_NEAR(b.hi.x - b.lo.x, 1.0, 1e-9);  // horns exactly at +-l_e/2
  EXPECT_NEAR(b.lo.x, -b.hi.x, 1e-12);
  EXPECT_NEAR(b.lo.y, -b.hi.y, 1e-12);
  EXPECT_TRUE(geom2::contains(set, Vec2(0, 0)));  // the pupil is on the anchor
  EXPECT_LT(geom2::radiusAboutOrigin(set), 0.75);  // fits the 1.5 * l_e / 2 circular region
}

TEST(Eye1, AreaIsTwoCrescentsPlusTheCircle) {
  PatternInput in;
  in.tolerance = 1e-5;
  for (double le : {0.5, 1.0, 2.0})
    for (double lw : {0.02, 0.08, 0.15}) {
      in.params = resolveParams("eye1", {{"l_e", le}, {"l_w", lw}, {"w_e", 0.6}, {"r_e", 0.08}, {"gap", 0.03}});
      const geom2::PolygonSet set = buildPattern("eye1", in);
      const double expected = 2 * 0.625 * lw * le + kPi * 0.08 * 0.08;
      EXPECT_NEAR(geom2::area(set), expected, 1e-3 * expected);
    }
}

TEST(Eye1, WellFormedOverEveryParameterRange) {
  const PatternInfo& info = patternInfo("eye1");
  PatternInput in;
  in.tolerance = 1e-3;
  in.minFeature = 0.002;
  int built = 0, rejected = 0;
  for (const ParamSpec& s : info.params)
    for (int k = 0; k <= 8; ++k) {
      in.params = resolveParams("eye1", {{s.name, s.minValue + (s.maxValue - s.minValue) * k / 8.0}});
      try {
        const geom2::PolygonSet set = buildPattern("eye1", in);
        expectWellFormed(set);
        // Holes never touch: every pair of pieces keeps at least minFeature of paper.
        EXPECT_FALSE(findThinFeature(set, featureThreshold(in.minFeature, in.tolerance)).has_value());
        ++built;
      } catch (const Error& e) {
        // Rejections are user errors that name the pattern.
        EXPECT_EQ(e.code(), ErrorCode::InvalidArgument);
        EXPECT_NE(std::string(e.what()).find("pattern 'eye1'"), std::string::npos) << e.what();
        ++rejected;
      }
    }
  EXPECT_GT(built, 20);
}

TEST(Eye1, AreaGrowsWithLengthAndWidth) {
  PatternInput in;
  double prev = 0;
  for (double le = 0.4; le <= 3.0; le += 0.2) {
    in.params = resolveParams("eye1", {{"l_e", le}});
    const double a = geom2::area(buildPattern("eye1", in));
    EXPECT_GT(a, prev);
    prev = a;
  }
  prev = 0;
  for (double lw = 0.01; lw <= 0.2; lw += 0.01) {
    in.params = resolveParams("eye1", {{"l_w", lw}});
    const double a = geom2::area(buildPattern("eye1", in));
    EXPECT_GT(a, prev);
    prev = a;
  }
}

TEST(Eye1, TouchingHornsAreReportedAsABridgeProblem) {
  PatternInput in;
  in.params = resolveParams("eye1", {{"gap", 0.0}});
  const std::string msg = errorOf([&] { buildPattern("eye1", in); });
  EXPECT_NE(msg.find("pattern 'eye1'"), std::string::npos) << msg;
  EXPECT_NE(msg.find("bridge"), std::string::npos) << msg;
  // A gap below the minimum feature size is reported too; above it, it builds.
  in.params = resolveParams("eye1", {{"gap", 0.005}});
  EXPECT_NE(errorOf([&] { buildPattern("eye1", in); }), "");
  in.minFeature = 0.004;
  EXPECT_EQ(errorOf([&] { buildPattern("eye1", in); }), "");
}

TEST(Eye1, CircleTouchingTheCrescentsIsReported) {
  PatternInput in;
  in.params = resolveParams("eye1", {{"r_e", 0.3}});
  const std::string msg = errorOf([&] { buildPattern("eye1", in); });
  EXPECT_NE(msg.find("pattern 'eye1'"), std::string::npos) << msg;
  EXPECT_NE(msg.find("r_e"), std::string::npos) << msg;
}

TEST(Eye1, ThinCrescentIsASliver) {
  PatternInput in;
  in.params = resolveParams("eye1", {{"l_w", 0.004}});
  const std::string msg = errorOf([&] { buildPattern("eye1", in); });
  EXPECT_NE(msg.find("sliver"), std::string::npos) << msg;
}

// The input's lengths are the pattern's own (a placement multiplies the built pattern by its
// scale): a model-unit threshold is given divided by the scale, and the scale alone changes
// nothing that is built.
TEST(Eye1, ToleranceAndMinFeatureArePatternUnits) {
  PatternInput in;
  in.params = resolveParams("eye1", {{"gap", 0.03}});
  in.minFeature = 0.01 / 0.2;  // 0.01 model units at scale 0.2: the gap (0.006 model units) is too thin
  in.scale = 0.2;
  EXPECT_NE(errorOf([&] { buildPattern("eye1", in); }), "");
  in.minFeature = 0.01;
  in.scale = 1.0;
  const std::size_t n1 = geom2::loopCount(buildPattern("eye1", in));
  EXPECT_EQ(n1, 3u);
  in.scale = 0.2;
  EXPECT_EQ(geom2::loopCount(buildPattern("eye1", in)), n1) << "the scale alone changes nothing built";
  // A larger placement at the same model-unit tolerance samples finer in pattern units: more vertices.
  in.scale = 1.0;
  std::size_t v10 = 0, v1 = 0;
  in.tolerance = 1e-3 / 10;
  for (const auto& p : buildPattern("eye1", in)) v10 += p.outer.size();
  in.tolerance = 1e-3;
  for (const auto& p : buildPattern("eye1", in)) v1 += p.outer.size();
  EXPECT_GT(v10, v1);
}

TEST(Eye2, IsTheRotatedTemplateWithoutTheCircle) {
  const geom2::PolygonSet set = buildPattern("eye2", {});
  ASSERT_EQ(set.size(), 2u);
  expectWellFormed(set);
  const geom2::Box2 b = geom2::bounds(set);
  EXPECT_NEAR(b.hi.y - b.lo.y, 1.0, 1e-9);  // l_e now runs vertically
  EXPECT_FALSE(geom2::contains(set, Vec2(0, 0)));
  // Same area as eye1 minus its circle.
  const double circle = geom2::area(buildPattern("eye1", {})) - geom2::area(set);
  EXPECT_NEAR(circle, kPi * 0.01, 2e-3);
}

TEST(Registry, ThePatternsInStableOrderWithSaneSchemas) {
  const auto& all = allPatterns();
  const std::vector<std::string> ids{"eye1",          "eye2",            "nose",      "mouth",
                                     "circular",      "sawtooth",        "crescent-bars",
                                     "crescent-region", "free-line",     "flower",
                                     "crescent",      "circle",          "triangle"};
  ASSERT_EQ(all.size(), ids.size());
  for (std::size_t i = 0; i < ids.size(); ++i) {
    EXPECT_EQ(all[i].id, ids[i]);
    EXPECT_FALSE(all[i].params.empty()) << ids[i];
    for (const ParamSpec& s : all[i].params) {
      EXPECT_LE(s.minValue, s.defaultValue) << ids[i] << "." << s.name;
      EXPECT_LE(s.defaultValue, s.maxValue) << ids[i] << "." << s.name;
      EXPECT_LT(s.minValue, s.maxValue) << ids[i] << "." << s.name;
      EXPECT_FALSE(s.meaning.empty());
      EXPECT_FALSE(s.unit.empty());
    }
  }
}

TEST(Registry, UnknownPatternAndOutOfRangeMessages) {
  EXPECT_EQ(errorOf([] { patternInfo("eye3"); }).substr(0, 22), "unknown pattern 'eye3'");
  EXPECT_NE(errorOf([] { patternInfo("eye3"); }).find("eye1"), std::string::npos);
  EXPECT_EQ(errorOf([] { resolveParams("eye1", {{"l_e", 5}}); }),
            "pattern 'eye1': parameter 'l_e' = 5 is out of range [0.1, 3]");
  EXPECT_NE(errorOf([] { resolveParams("eye1", {{"bogus", 1}}); }).find("unknown parameter 'bogus'"),
            std::string::npos);
  EXPECT_NE(errorOf([] { resolveParams("eye1", {{"l_e", std::nan("")}}); }), "");
  // The builder's parameters are resolved first: an out-of-range one is refused there.
  PatternInput in;
  EXPECT_EQ(errorOf([&] {
              in.params = resolveParams("eye1", {{"l_e", 0.01}});
              buildPattern("eye1", in);
            }),
            "pattern 'eye1': parameter 'l_e' = 0.01 is out of range [0.1, 3]");
  // Defaults fill in missing keys.
  const ParamValues v = resolveParams("eye1", {{"l_e", 2}}).values();
  EXPECT_EQ(v.at("l_e"), 2);
  EXPECT_EQ(v.at("w_e"), patternInfo("eye1").params[1].defaultValue);
  EXPECT_EQ(v.size(), patternInfo("eye1").params.size());
}

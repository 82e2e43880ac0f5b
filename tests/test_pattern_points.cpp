// Which patterns take points (PatternInfo::points) is said once, in each pattern's info: the
// builder, the listing, region mode strip and the viewer's stroke all read it there.
#include <gtest/gtest.h>

#include "core/error.h"
#include "pattern/pattern_registry.h"

using namespace jz;

namespace {

// The block of `jianzhi patterns` text that describes one pattern.
std::string listingOf(const std::string& id) {
  const std::string t = pattern::patternsText();
  const std::size_t at = t.find(id + " - ");
  EXPECT_NE(at, std::string::npos) << id;
  return t.substr(at, t.find("\n\n", at) - at);
}

}  // namespace

TEST(PatternPoints, EachPatternThatTakesPointsUsesThemAndTheOthersRefuseThem) {
  int takers = 0, curves = 0;
  for (const auto& info : pattern::allPatterns()) {
    pattern::PatternInput plain;
    pattern::PatternInput with;
    // An outline for crescent-region, a bending line for the others.
    with.points = info.points == pattern::PointsUse::Outline
                      ? std::vector<Vec2>{{-0.6, -0.5}, {0.7, -0.4}, {0.6, 0.6}, {-0.5, 0.5}}
                      : std::vector<Vec2>{{-0.6, -0.1}, {-0.2, 0.15}, {0.3, 0.05}, {0.6, -0.2}};
    if (!info.takesPoints()) {
      try {
        (void)pattern::buildPattern(info.id, with);
        ADD_FAILURE() << info.id << " built with points it does not take";
      } catch (const Error& e) {
        EXPECT_NE(std::string(e.what()).find("takes no points"), std::string::npos) << e.what();
        EXPECT_NE(std::string(e.what()).find("crescent-bars"), std::string::npos) << e.what();
      }
      EXPECT_EQ(listingOf(info.id).find("input:"), std::string::npos) << info.id;
      continue;
    }
    ++takers;
    curves += info.followsCurve();
    // The points change the cut: they are used, not ignored.
    const geom2::PolygonSet a = pattern::buildPattern(info.id, plain);
    const geom2::PolygonSet b = pattern::buildPattern(info.id, with);
    const geom2::Box2 ba = geom2::bounds(a), bb = geom2::bounds(b);
    EXPECT_GT(std::abs(geom2::area(a) - geom2::area(b)) + glm::length(ba.lo - bb.lo) + glm::length(ba.hi - bb.hi), 1e-3)
        << info.id;
    EXPECT_NE(listingOf(info.id).find("  input: "), std::string::npos) << info.id;
  }
  // sawtooth and crescent-bars (central line), free-line (stroke), crescent-region (outline);
  // the first three follow a drawn curve.
  EXPECT_EQ(takers, 4);
  EXPECT_EQ(curves, 3);
  EXPECT_TRUE(pattern::patternInfo("sawtooth").followsCurve());
  EXPECT_TRUE(pattern::patternInfo("crescent-bars").followsCurve());
  EXPECT_TRUE(pattern::patternInfo("free-line").followsCurve());
  EXPECT_FALSE(pattern::patternInfo("crescent-region").followsCurve());
}

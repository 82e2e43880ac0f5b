// Cut files (io/cut_svg.h): a placement's pattern in real units with cut and score layers.
// The cut layer's loops enclose exactly the pattern's area at the chosen scale, the score
// loop (the region border) encloses every cut, the page is the drawing plus its margin.
#include <gtest/gtest.h>

#include <cmath>
#include <regex>

#include "core/error.h"
#include "geom2/polygon.h"
#include "io/cut_svg.h"
#include "scene/place_pattern.h"
#include "surface/primitives.h"
#include "test_support.h"

using namespace jz;

namespace {

// The loops of every <path> inside the layer with the given id.
std::vector<geom2::Loop> layerLoops(const std::string& svg, const std::string& id) {
  const std::size_t start = svg.find("<g id=\"" + id + "\"");
  const std::size_t end = svg.find("</g>", start);
  EXPECT_NE(start, std::string::npos) << id;
  const std::string layer = svg.substr(start, end - start);
  std::vector<geom2::Loop> loops;
  const std::regex path(" d=\"([^\"]*)\"");
  const std::regex point("([-0-9.]+),([-0-9.]+)");
  for (auto it = std::sregex_iterator(layer.begin(), layer.end(), path); it != std::sregex_iterator(); ++it) {
    const std::string d = (*it)[1];
    geom2::Loop loop;
    for (auto p = std::sregex_iterator(d.begin(), d.end(), point); p != std::sregex_iterator(); ++p)
      loop.emplace_back(std::stod((*p)[1]), std::stod((*p)[2]));
    loops.push_back(loop);
  }
  return loops;
}

TEST(CutSvg, PatternAreaAtScaleAndScoreLoopAroundTheCuts) {
  const surface::Mesh sphere = surface::makeIcosphere(4);
  scene::Placement p;
  p.pattern = "eye1";
  p.scale = 0.3;
  const auto pp = scene::preparePlacement(sphere, p, {0, Vec3(1.0 / 3)});
  const auto score = io::chartBorderLoops(pp.chart);
  ASSERT_EQ(score.size(), 1u);  // the region is a disk
  io::CutSvgOptions o;
  o.mmPerUnit = 50;
  const std::string svg = io::cutSvg(pp.patternInChart, score, o);
  const auto dir = test::freshTempDir("cut-svg");
  io::writeCutSvg(dir / "cut.svg", pp.patternInChart, score, o);
  int status = std::system(("xmllint --noout '" + (dir / "cut.svg").string() + "'").c_str());
  EXPECT_EQ(status, 0) << "not well-formed XML";

  const auto cuts = layerLoops(svg, "cut");
  ASSERT_EQ(cuts.size(), geom2::loopCount(pp.patternInChart));
  double signedSum = 0;
  for (const auto& l : cuts) signedSum += geom2::signedArea(l);
  // y is flipped on the page, so outer loops turn clockwise there: the sum is negative.
  const double expected = geom2::area(pp.patternInChart) * o.mmPerUnit * o.mmPerUnit;
  EXPECT_NEAR(-signedSum, expected, 1e-3 * expected);

  const auto scoreLoops = layerLoops(svg, "score");
  ASSERT_EQ(scoreLoops.size(), 1u);
  for (const auto& l : cuts)
    for (const Vec2& q : l) EXPECT_TRUE(geom2::contains(scoreLoops[0], q));

  // The page: the drawing's bounds at scale plus the margin on each side, in mm.
  geom2::Box2 box;
  for (const Vec2& q : score[0]) box.extend(q);
  std::smatch m;
  ASSERT_TRUE(std::regex_search(svg, m, std::regex("width=\"([0-9.]+)mm\" height=\"([0-9.]+)mm\"")));
  EXPECT_NEAR(std::stod(m[1]), (box.hi.x - box.lo.x) * 50 + 10, 1e-3);
  EXPECT_NEAR(std::stod(m[2]), (box.hi.y - box.lo.y) * 50 + 10, 1e-3);
  EXPECT_NE(svg.find("inkscape:label=\"cut\""), std::string::npos);
  EXPECT_NE(svg.find("inkscape:label=\"score\""), std::string::npos);
}

TEST(CutSvg, BadScaleOrNothingToDrawIsAClearError) {
  geom2::PolygonSet set{{geom2::Loop{{0, 0}, {1, 0}, {0, 1}}, {}}};
  io::CutSvgOptions o;
  o.mmPerUnit = 0;
  EXPECT_THROW(io::cutSvg(set, {}, o), Error);
  EXPECT_THROW(io::cutSvg({}, {}, {}), Error);
  EXPECT_NO_THROW(io::cutSvg(set, {}, {}));
}

}  // namespace

// SVG output parses as XML (xmllint) and has one closed path per loop; the gallery writes every
// file and its PNGs are real PNGs.
#include <gtest/gtest.h>

#include <cstdlib>
#include <fstream>
#include <regex>
#include <sstream>

#include "geom2/polygon.h"
#include "io/gallery.h"
#include "io/svg.h"
#include "pattern/pattern_registry.h"
#include "test_support.h"

using namespace jz;

namespace {

std::string readFile(const std::filesystem::path& p) {
  std::ifstream f(p, std::ios::binary);
  std::stringstream ss;
  ss << f.rdbuf();
  return ss.str();
}

bool haveXmllint() { return std::system("command -v xmllint > /dev/null 2>&1") == 0; }

bool parsesAsXml(const std::filesystem::path& p) {
  return std::system(("xmllint --noout '" + p.string() + "' 2>/dev/null").c_str()) == 0;
}

std::size_t closedPaths(const std::string& svg) {
  std::size_t n = 0;
  const std::regex path("<path [^>]*d=\"M[^\"]*Z\"");
  for (auto it = std::sregex_iterator(svg.begin(), svg.end(), path); it != std::sregex_iterator();
       ++it)
    ++n;
  return n;
}

}  // namespace

TEST(Svg, OneClosedPathPerLoopAndValidXml) {
  const auto dir = test::freshTempDir("svg");
  for (const auto& info : pattern::allPatterns()) {
    const geom2::PolygonSet set = pattern::buildPattern(info.id, {});
    const std::string svg = io::patternToSvg(set);
    EXPECT_EQ(closedPaths(svg), geom2::loopCount(set)) << info.id;
    const auto path = dir / (info.id + ".svg");
    io::writePatternSvg(path, set);
    EXPECT_EQ(readFile(path), svg);
    if (haveXmllint()) {
      EXPECT_TRUE(parsesAsXml(path)) << info.id;
    }
  }
}

TEST(Svg, HolesAreSeparatePathsAndTextIsEscaped) {
  geom2::PolygonSet set{{{{0, 0}, {3, 0}, {3, 3}, {0, 3}}, {{{1, 1}, {1, 2}, {2, 2}, {2, 1}}}}};
  const std::string svg = io::patternToSvg(set);
  EXPECT_EQ(closedPaths(svg), 2u);
  EXPECT_NE(svg.find("class=\"island\""), std::string::npos);
  io::SvgDocument doc(100, 100);
  doc.addText(10, 10, "a<b & \"c\"");
  EXPECT_NE(doc.str().find("a&lt;b &amp; &quot;c&quot;"), std::string::npos);
}

TEST(Gallery, WritesEveryPatternAndSheetAsSvgAndPng) {
  if (!io::haveRsvgConvert()) GTEST_SKIP() << "rsvg-convert not installed";
  const auto dir = test::freshTempDir("gallery");
  io::writeGallery(dir);
  std::vector<std::string> stems;
  for (const auto& info : pattern::allPatterns()) stems.push_back(info.id);
  for (const auto& s : io::gallerySheets()) stems.push_back(s.name);
  for (const char* fig : {"fig2", "fig4a", "fig4b", "fig5", "fig6", "fig7", "fig13a"})
    EXPECT_NE(std::find(stems.begin(), stems.end(), fig), stems.end()) << fig;
  for (const std::string& stem : stems) {
    const auto svg = dir / (stem + ".svg"), png = dir / (stem + ".png");
    ASSERT_TRUE(std::filesystem::exists(svg)) << stem;
    ASSERT_TRUE(std::filesystem::exists(png)) << stem;
    if (haveXmllint()) {
      EXPECT_TRUE(parsesAsXml(svg)) << stem;
    }
    const std::string head = readFile(png).substr(0, 8);
    EXPECT_EQ(head, std::string("\x89PNG\r\n\x1a\n", 8)) << stem;
    EXPECT_GT(std::filesystem::file_size(png), 1000u) << stem;
  }
  // Captions carry parameter values.
  EXPECT_NE(readFile(dir / "fig5.svg").find("n=12"), std::string::npos);
  // No temporary files are left behind.
  for (const auto& e : std::filesystem::directory_iterator(dir))
    EXPECT_EQ(e.path().string().find(".tmp-"), std::string::npos) << e.path();
}

// The zlib PNG writer used for animation frames (io/png.h): what it writes reads back (through
// stb, an independent decoder) as exactly the pixels given, opaque (RGB) or not (RGBA), and
// like every output it replaces the file atomically.
#include <gtest/gtest.h>

#include "core/error.h"
#include "io/png.h"
#include "test_support.h"

using namespace jz;

namespace {

std::vector<std::uint8_t> pattern(int w, int h, bool opaque) {
  std::vector<std::uint8_t> rgba(std::size_t(w) * h * 4);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      std::uint8_t* p = rgba.data() + (std::size_t(y) * w + x) * 4;
      p[0] = std::uint8_t(x * 7 + y);
      p[1] = std::uint8_t(y * 13);
      p[2] = std::uint8_t((x ^ y) * 3);
      p[3] = opaque ? 255 : std::uint8_t(x + 2 * y);
    }
  return rgba;
}

}  // namespace

TEST(FramePng, ReadsBackExactly) {
  const auto dir = test::freshTempDir("anim-png");
  for (bool opaque : {true, false})
    for (int level : {0, 1, 9}) {
      const int w = 37, h = 23;
      const auto rgba = pattern(w, h, opaque);
      const auto path = dir / "f.png";
      io::writePng(path, w, h, rgba, level);
      int rw = 0, rh = 0;
      EXPECT_EQ(io::readPng(path, &rw, &rh), rgba) << "opaque " << opaque << " level " << level;
      EXPECT_EQ(rw, w);
      EXPECT_EQ(rh, h);
    }
  // Opaque images are stored as RGB: smaller than the same pixels with a varying alpha.
  io::writePng(dir / "a.png", 64, 64, pattern(64, 64, true), 1);
  io::writePng(dir / "b.png", 64, 64, pattern(64, 64, false), 1);
  EXPECT_LT(std::filesystem::file_size(dir / "a.png"), std::filesystem::file_size(dir / "b.png"));
}

TEST(FramePng, BadInputIsAnErrorAndLeavesNoFile) {
  const auto dir = test::freshTempDir("anim-png-bad");
  EXPECT_THROW(io::writePng(dir / "x.png", 4, 4, std::vector<std::uint8_t>(10), 1), Error);
  EXPECT_THROW(io::writePng(dir / "x.png", 4, 4, pattern(4, 4, true), 12), Error);
  EXPECT_TRUE(std::filesystem::is_empty(dir));
}

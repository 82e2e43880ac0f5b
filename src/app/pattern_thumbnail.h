#pragma once
// Pattern menu thumbnails: each pattern of the registry at its defaults, triangulated once
// (the same polygons `jianzhi gallery` draws), scaled into a unit square for drawing as
// filled triangles in the menu.
#include <string>
#include <vector>

#include "core/math.h"

namespace jz::app {

struct PatternThumbnail {
  std::string id, title;
  std::vector<Vec2> triangles;            // 3 corners each, in [0, 1]^2, y down
  std::vector<std::vector<Vec2>> outlines;  // the loops, same square
  double unitRadius = 1;                  // radius about the anchor at scale 1, pattern units
  std::string error;                      // when the pattern cannot be built at its defaults
};

/// One thumbnail per pattern of pattern::allPatterns(), in that order.
std::vector<PatternThumbnail> makePatternThumbnails();

}  // namespace jz::app

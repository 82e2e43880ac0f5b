#pragma once
// Builders of the named patterns other than the eyes (pattern/eye.h). One file each:
// nose.cpp, mouth.cpp, circular.cpp, sawtooth.cpp, crescent_bars.cpp, crescent_region.cpp,
// free_line_pattern.cpp, flower.cpp.
#include "pattern/pattern_input.h"

namespace jz::pattern {

PatternInfo noseInfo();
PatternBuild buildNose(const BuildContext& ctx);
PatternInfo mouthInfo();
PatternBuild buildMouth(const BuildContext& ctx);
PatternInfo circularInfo();
PatternBuild buildCircular(const BuildContext& ctx);
PatternInfo sawtoothInfo();
PatternBuild buildSawtooth(const BuildContext& ctx);
PatternInfo crescentBarsInfo();
PatternBuild buildCrescentBars(const BuildContext& ctx);
/// The irregular blob crescent-region uses when PatternInput::region is empty (about 1.3 x 1).
geom2::Loop defaultRegion();
PatternInfo crescentRegionInfo();
PatternBuild buildCrescentRegion(const BuildContext& ctx);
PatternInfo freeLineInfo();
PatternBuild buildFreeLine(const BuildContext& ctx);
PatternInfo flowerInfo();
PatternBuild buildFlower(const BuildContext& ctx);
// The motifs on their own (pattern/motif_patterns.cpp).
PatternInfo crescentInfo();
PatternBuild buildCrescent(const BuildContext& ctx);
PatternInfo circleInfo();
PatternBuild buildCircle(const BuildContext& ctx);
PatternInfo triangleInfo();
PatternBuild buildTriangle(const BuildContext& ctx);

}  // namespace jz::pattern

#pragma once
// The two eye patterns of Fig. 2 (left two), constructed on the cross template (§3.2, Fig. 6).
//  eye1: a circle of radius r_e at the centre of the cross and two crescents above and below it.
//  eye2: the same template rotated by 90 degrees, without the circle.
// Anchor: the centre of the cross. Default eye1 is 1 unit long (l_e = 1).
// Paper bridges: the crescents' horns are `gap` apart, and the circle must keep at least the
// minimum feature size from the crescents (otherwise the build fails naming the pattern).
#include "pattern/pattern_input.h"

namespace jz::pattern {

PatternInfo eye1Info();
PatternBuild buildEye1(const BuildContext& ctx);
PatternInfo eye2Info();
PatternBuild buildEye2(const BuildContext& ctx);

}  // namespace jz::pattern

#pragma once
// The circle motif (§2): a regular polygon inscribed in the circle, with as many sides as the
// tolerance needs: n = ceil(pi / acos(1 − tol/r)) keeps the sagitta r(1 − cos(pi/n)) <= tol.
#include "core/math.h"
#include "geom2/polygon.h"

namespace jz::pattern {

/// Circle of radius r (model units, > 0) around centre, counter-clockwise, max chord deviation
/// tol; at least 8 sides.
geom2::Loop circleMotif(const Vec2& centre, double radius, double tol);

/// Number of sides circleMotif uses.
int circleSides(double radius, double tol);

}  // namespace jz::pattern

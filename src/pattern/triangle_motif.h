#pragma once
// The triangle motif (§3.3): an isosceles triangle with base w_t and height h_t. Exact, three
// vertices; area w_t·h_t/2.
#include "core/math.h"
#include "geom2/polygon.h"

namespace jz::pattern {

/// Base from (−w/2, 0) to (w/2, 0), apex (0, h); counter-clockwise. w, h > 0 (model units).
geom2::Loop triangleMotif(double baseWidth, double height);

/// The same triangle standing on point base with its apex in direction up (unit vector).
geom2::Loop triangleAt(const Vec2& base, const Vec2& up, double baseWidth, double height);

}  // namespace jz::pattern

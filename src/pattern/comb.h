#pragma once
// The comb template of the saw-toothed patterns (§3.3, Fig. 7): `count` triangles of base w_t and
// height h_t stand on the outer curve of a crescent (the crescent-shaped skeleton), evenly spaced
// by arc length over its middle part, pointing along the outward normal. Each tooth's base
// corners lie on the exact curve and the tooth is extended into the crescent body by half the
// local crescent width (a "house" shape), so the union with the crescent is clean (no sliver
// between the chord of the tooth base and the curved back). Teeth are exact polygons: no
// sampling tolerance is involved.
#include <functional>
#include <vector>

#include "core/math.h"
#include "geom2/polygon.h"
#include "pattern/crescent.h"
#include "pattern/spline.h"

namespace jz::pattern {

struct CombTemplate {
  CrescentParams back;       // the crescent the teeth stand on (local frame of crescent())
  int count = 9;             // number of teeth (the density)
  double toothWidth = 0.08;  // w_t, chord of the tooth base
  double toothHeight = 0.1;  // h_t
  double span = 0.8;         // fraction of the base length (centred) over which teeth stand
};

/// The teeth as loops (counter-clockwise), in the crescent's local frame.
std::vector<geom2::Loop> combTeeth(const CombTemplate& t);

/// The same teeth on the left side of a band along skeleton of full width width(u) (the
/// saw-tooth's back following a drawn curve, pattern/free_line.h's bandAlong), over the middle
/// span of its parameter.
std::vector<geom2::Loop> combTeethAlong(const NaturalSpline2& skeleton, const std::function<double(double)>& width,
                                        const CombTemplate& t);

/// The outer curve (skeleton of the teeth) as an open polyline, for drawing.
std::vector<Vec2> combSkeleton(const CombTemplate& t, double tol);

}  // namespace jz::pattern

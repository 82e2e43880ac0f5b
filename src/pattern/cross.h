#pragma once
// The cross template of the eye patterns (§3.2, Fig. 6): two perpendicular lines through the
// anchor, of lengths l_e (along the template's x axis) and w_e (along its y axis). Two crescents
// are placed symmetrically across the long line: each has its horns near the ends of the l_e
// line and its skeleton apex at an end of the w_e line, bulging away from the centre. The horns
// of the two crescents are kept apart by a paper bridge `gap` (model units): the upper crescent's
// base runs at y = +gap/2, the lower one's at y = −gap/2, so the horns are exactly gap apart.
#include <vector>

#include "core/math.h"
#include "geom2/polygon.h"

namespace jz::pattern {

struct CrossTemplate {
  double length = 1.0;    // l_e: the line the crescent bases lie along
  double width = 0.5;     // w_e: the perpendicular line; the skeleton apexes are at its ends
  double rotation = 0.0;  // radians, counter-clockwise; pi/2 gives the second eye
};

/// The two crescents of the template (crescent width lineWidth = l_w, horn bridge gap), in the
/// template's frame rotated by t.rotation. Precondition: t.width > gap.
std::vector<geom2::Loop> crossCrescents(const CrossTemplate& t, double lineWidth, double gap,
                                        double tol);

/// The template's two lines, as open polylines (grey guides).
std::vector<std::vector<Vec2>> crossGuides(const CrossTemplate& t);

/// Rotates every vertex of the loops about the origin.
std::vector<geom2::Loop> rotated(std::vector<geom2::Loop> loops, double angle);

}  // namespace jz::pattern

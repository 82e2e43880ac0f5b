#pragma once
// The free line motif (§3.4): the user's control points are interpolated by a natural cubic
// spline skeleton (chord-length parameter; see pattern/spline.h for the choice), and two curves
// are offset at equal distance w(u)/2 on both sides. The width tapers to zero over the first and
// last `taper` fraction of the skeleton with the profile w(σ) = w·σ(2 − σ), σ = u/τ in [0, 1]:
// its slope at the tip is 2w/τ ≠ 0, so both tips are sharp points (half-angle atan(w/τ)) exactly
// at the first and last control point, never rounded by sampling.
#include <functional>
#include <vector>

#include "core/math.h"
#include "geom2/polygon.h"
#include "pattern/spline.h"

namespace jz::pattern {

struct FreeLineParams {
  double width = 0.05;  // w: full width where not tapered, model units
  double taper = 0.25;  // fraction of the skeleton length tapered at each end, in (0, 0.5]
};

/// Full width at parameter u of a skeleton of parameter length len.
double freeLineWidth(const FreeLineParams& p, double u, double len);

/// The free line's outline: counter-clockwise, tips exactly at points.front() and points.back().
/// Preconditions: >= 2 distinct consecutive points. The result may self-intersect where the
/// skeleton bends tighter than the half width (the caller checks isSimple).
geom2::Loop freeLine(const std::vector<Vec2>& points, const FreeLineParams& p, double tol);

/// A band along skeleton of full width width(u) at parameter u (zero at both ends: the tips),
/// counter-clockwise, tips exactly at the skeleton's first and last point. The free line is the
/// band of freeLineWidth; the saw-tooth's back along a curve is the band of a crescent's width.
geom2::Loop bandAlong(const NaturalSpline2& skeleton, const std::function<double(double)>& width, double tol);

/// Smallest radius of curvature of the skeleton, sampled (infinity for a straight line).
double minCurvatureRadius(const NaturalSpline2& skeleton);

}  // namespace jz::pattern

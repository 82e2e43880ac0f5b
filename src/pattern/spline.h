#pragma once
// Interpolating splines and tolerance-driven curve sampling, shared by every motif.
//
// Which spline, and why: the natural cubic spline (C2, interpolates every control point, zero
// second derivative at the ends), the paper's "interpolate ... with the spline" (§3.1, §3.4).
//  - Crescent (§3.1): through p1, p0, p2 parameterised by the base coordinate x it has the closed
//    form y = h * f(|x| / (l/2)), f(t) = 1 - 1.5 t^2 + 0.5 t^3 (crescentProfile below). Each
//    boundary curve through p1, p3 (or p4), p2 is then (h +- l_w/2) * f, so the crescent is the
//    region between two graphs over the same base: simple by construction, with horns exactly at
//    p1 and p2 whose two sides leave at different slopes (sharp, never rounded by sampling), and
//    area l_w * l * integral_0^1 f = 0.625 * l_w * l exactly.
//  - Free lines and central lines (§3.4, §4.2): a natural cubic spline through the user's points
//    parameterised by chord length (so uneven spacing does not make it overshoot much). C2 means
//    the offset curves at +-w/2 have continuous tangents and curvature, which a C1 Catmull-Rom
//    would not give; the price (non-locality) is irrelevant for a handful of points.
// Sampling is adaptive: an interval is split until the curve deviates from its chord by at most
// the tolerance (model units), so density follows curvature and size, not a fixed count.
#include <functional>
#include <vector>

#include "core/math.h"
#include "core/natural_spline.h"

namespace jz::pattern {

/// The natural-cubic-spline profile through (−1,0), (0,1), (1,0): f(t) = 1 − 1.5t² + 0.5t³ for
/// t = |x| in [0, 1]. f(0) = 1, f(±1) = 0, f''(±1) = 0, f'(0) = 0 (C2 at the apex).
double crescentProfile(double t);
/// Derivative df/dx of crescentProfile at x in [−1, 1] (sign follows x).
double crescentProfileSlope(double x);

/// The natural cubic spline in the plane (chord-length parameter u in [0, paramLength()]).
using NaturalSpline2 = NaturalSpline<Vec2>;

/// Samples c on [t0, t1] so that every chord deviates from the curve by at most tol (checked at
/// the quarter, half and three-quarter points of each interval). Returns points including both
/// ends, c(t0) first. minSegments uniform intervals are the starting point (guards against a
/// curve that crosses its chord at the midpoint); maxDepth bounds recursion.
std::vector<Vec2> sampleCurve(const std::function<Vec2(double)>& c, double t0, double t1,
                              double tol, int minSegments = 4, int maxDepth = 24);

/// Same, but returns the parameters of the samples instead of the points.
std::vector<double> sampleCurveParams(const std::function<Vec2(double)>& c, double t0, double t1,
                                      double tol, int minSegments = 4, int maxDepth = 24);

}  // namespace jz::pattern

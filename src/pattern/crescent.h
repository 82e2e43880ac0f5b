#pragma once
// The crescent motif (CM) of §3.1, Fig. 3.
//
// Local frame: the base p1 p2 lies on the x axis, p1 = (−l/2, 0), p2 = (l/2, 0); the skeleton is
// the natural cubic spline through p1, p0 = (0, h), p2 (closed form in pattern/spline.h); the
// width line l_w crosses p0 along the skeleton's normal there (vertical, the skeleton is flat at
// its apex) and ends at p3 = (0, h + l_w/2) and p4 = (0, h − l_w/2). The two boundary curves are
// the splines through p1, p3, p2 and p1, p4, p2:
//     upper(x) = (h + l_w/2) f(x),  lower(x) = (h − l_w/2) f(x),  f = crescentProfile(2x/l),
// so the crescent is the region between two graphs: simple for every l_w > 0, horns exactly at
// p1 and p2 (both curves reach 0 there with slopes −1.5(h ± l_w/2)·2/l, which differ, so the
// horns are sharp), area = 0.625 · l_w · l exactly (the polygon converges to it as tol -> 0).
// Camber = h / l (§3.1: "alternating the ratio of l_cs to h_cs").
#include "core/math.h"
#include "geom2/polygon.h"

namespace jz::pattern {

struct CrescentParams {
  double length = 0.3;  // l_cs: base p1 p2, model units, > 0
  double height = 0.06; // h_cs: skeleton apex above the base, model units, >= 0
  double width = 0.04;  // l_w: width across p0, model units, > 0
};

/// The crescent in its local frame (see above), counter-clockwise, horns exactly at (±l/2, 0).
/// tol: max chord deviation of the sampled curves, model units.
geom2::Loop crescent(const CrescentParams& p, double tol);

/// Exact area of the crescent: 0.625 · l_w · l_cs.
double crescentArea(const CrescentParams& p);

/// A crescent whose base p1 p2 is mapped rigidly onto the segment a -> b (|b − a| is used as
/// l_cs; height and width from p), bulging to the left of a -> b. Counter-clockwise.
geom2::Loop crescentOnSegment(const Vec2& a, const Vec2& b, double height, double width,
                              double tol);

/// Rigid map of a loop from the crescent's local frame (base on the x axis, centred at the
/// origin) onto the segment a -> b: rotation to the direction of b − a, translation to its
/// midpoint. No scaling.
geom2::Loop placeOnSegment(const geom2::Loop& local, const Vec2& a, const Vec2& b);

}  // namespace jz::pattern

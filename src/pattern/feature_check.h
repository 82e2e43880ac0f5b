#pragma once
// Minimum-feature-size check of a cut pattern. Paper-cut holes must keep paper bridges between
// them (the sheet stays in one piece) and must not have hair-thin necks that would tear.
//
// Findings, measured on the composed (unioned) boundary:
//  - Bridge: two different pieces (polygons of the set) come closer than minFeature, touching
//    included: the strip of paper between two holes would be too thin or absent.
//  - Neck: one piece's boundary comes closer than minFeature to itself at a discrete double
//    normal: a vertex v and its closest point q on a non-adjacent edge such that v−q lies in the
//    normal cones of the boundary at both ends. That is a local minimum of a width (of the cut,
//    where two motifs overlap only a little, or of the paper, where two lobes of one piece almost
//    close on each other), and zero where the boundary touches itself. Wedges with straight
//    sides — crescent horns, free-line tips, the paper between saw teeth — have no double normal
//    (the closest point on the other side is always nearer the apex), so the sharp tips the
//    patterns want are never reported.
//  - Graze: a vertex where the paper between two cut boundaries forms a wedge sharper than
//    kMinPaperAngleDeg: two motifs that meet at a grazing angle leave a paper sliver that tears.
//  - Shard: a piece whose area is below (minFeature/2)^2.
// A sampled smooth strip (a crescent whose l_w is below minFeature) has no exact discrete double
// normal, so motif widths are checked analytically by the builders (BuildContext::requireWidth).
#include <optional>
#include <string>

#include "geom2/polygon.h"

namespace jz::pattern {

struct ThinFeature {
  enum class Kind { Bridge, Neck, Graze, Shard } kind = Kind::Bridge;
  Vec2 p{0}, q{0};        // the two closest points (p == q for a shard: its first vertex)
  double distance = 0;    // |p − q|, the shard's area, or the graze angle (degrees)
  [[nodiscard]] std::string describe(double minFeature) const;
};

/// The threshold buildPattern checks with: the sampled boundary is within tol of the exact
/// curves, so a width measured on it may read up to 2 tol short, and features of exactly
/// minFeature (accepted analytically) must pass: max(minFeature − 2 tol, minFeature / 2).
inline double featureThreshold(double minFeature, double tol) {
  return minFeature - 2 * tol > 0.5 * minFeature ? minFeature - 2 * tol : 0.5 * minFeature;
}

/// Smallest paper wedge angle allowed at a vertex, degrees.
inline constexpr double kMinPaperAngleDeg = 10.0;

/// Thinnest feature found (a graze or shard when there is no bridge or neck), or nothing. minFeature > 0 in the set's units.
std::optional<ThinFeature> findThinFeature(const geom2::PolygonSet& set, double minFeature);

}  // namespace jz::pattern

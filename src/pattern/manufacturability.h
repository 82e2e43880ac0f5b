#pragma once
// Can the design be cut out of one sheet? Checked on the composed cut (the
// pieces that will be removed, pairwise disjoint, outer loops counter-clockwise):
//  - one piece: the paper left around the cut, within the region, must stay connected. A
//    cut piece with a hole leaves an island of paper inside it that falls out; so does a
//    ring of cut pieces that touch (the union makes them one piece with a hole).
//  - bridges: the paper between two cut pieces must be at least minWidth wide; the narrowest
//    bridge is always reported (where and how wide), whether or not it passes.
//  - widths: a cut piece narrower than minWidth, or paper pinched to less than that between two
//    lobes of one piece (findThinFeature's necks and bridges, pattern/feature_check.h).
#include <optional>
#include <string>
#include <vector>

#include "geom2/polygon.h"
#include "pattern/feature_check.h"

namespace jz::pattern {

struct Bridge {
  Vec2 p{0}, q{0};       // closest points, one on each piece's boundary
  double width = 0;      // |p - q|
  std::size_t pieceA = 0, pieceB = 0;  // indices into the checked set
};

struct Island {
  std::size_t piece = 0;  // the cut piece that surrounds it
  Vec2 at{0};             // centre of its bounding box
  double area = 0;
};

struct ManufacturabilityReport {
  std::vector<Island> islands;             // empty: the paper stays one piece
  std::optional<Bridge> narrowestBridge;   // between two different cut pieces (none if < 2)
  std::optional<ThinFeature> thin;         // a feature thinner than minWidth, if any
  double minWidth = 0;
  [[nodiscard]] bool onePiece() const { return islands.empty(); }
  [[nodiscard]] bool ok() const {
    return onePiece() && !thin && (!narrowestBridge || narrowestBridge->width >= minWidth);
  }
  /// The problems, "; "-separated ("" when ok).
  [[nodiscard]] std::string problems() const;
  /// One line for users: "one piece; narrowest bridge 0.031 at (0.2, -0.1)".
  [[nodiscard]] std::string summary() const;
};

/// cut: pairwise disjoint polygons (holes = paper islands). minWidth > 0, same units as cut.
/// Cost: O(E log E + pairs of edges closer than the narrowest bridge found so far).
ManufacturabilityReport checkManufacturability(const geom2::PolygonSet& cut, double minWidth);

}  // namespace jz::pattern

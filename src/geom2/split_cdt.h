#pragma once
// The fast path of geom2::constrainedDelaunay (cdt.h): crossings computed exactly once and
// rounded, constraints split there beforehand, a CDT of the rounded points with exact
// predicates on doubles (CGAL's Epick, filtered), then a certificate that the triangulation
// is also one of the exact arrangement; see split_cdt.cpp for the argument.
#include <optional>

#include "geom2/cdt.h"

namespace jz::geom2 {

/// The CDT of input with every crossing a vertex, or nullopt when the certificate does not
/// hold (constraints that touch or overlap other than at shared end points, three through
/// one point, a crossing that rounds onto another vertex, onto the hull or folds a triangle
/// in exact coordinates): the caller then takes the exact path. Preconditions: as
/// constrainedDelaunay checks (finite points in the exact range, indices in range).
std::optional<CdtResult> splitConstrainedDelaunay(const CdtInput& input);

}  // namespace jz::geom2

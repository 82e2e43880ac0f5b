#pragma once
// One elimination order per region for the sparse factorizations of its solvers (LSCM,
// Tutte's embedding, ARAP's global step: systems on the same vertex graph), computed once and
// restricted by each solver to its own unknowns.
#include <cstddef>
#include <vector>

#include "param/chart.h"

namespace jz::param {

/// Below this many vertices chartVertexOrder orders by approximate minimum degree.
inline constexpr int kMinimumDegreeBelow = 30000;

/// The elimination order of all of a chart's vertices (the triangles' edges as the graph): the
/// one order the solvers of a region share (LscmOptions, TutteOptions and ArapOptions::vertexOrder),
/// each keeping it restricted to its own unknowns (restrictOrder). Below kMinimumDegreeBelow
/// vertices approximate minimum degree (Amestoy, Davis, Duff, SIAM J. Matrix Anal. Appl. 1996;
/// Eigen's AMDOrdering): on regions of a scanned mesh it leaves less fill than
/// nestedDissectionOrder, which pays for its higher cost once three factorizations share it
/// (bench/README.md, "One order per region"); from there on nestedDissectionOrder of the
/// positions, whose separators win on the largest charts. Dropping a few vertices (LSCM's pins,
/// ARAP's fixed vertex, Tutte's outer border) keeps either order a good one for the rest: a
/// nested-dissection separator stays a separator, and minimum degree eliminates the border's
/// low-degree vertices early anyway. Charts that Chart::fromFaces builds from the same faces
/// number their vertices alike, so one order serves all of them.
std::vector<int> chartVertexOrder(const Chart& chart);

/// The vertices of order that are unknowns (unknownOf[v] >= 0), as unknown numbers, in order.
std::vector<int> restrictOrder(const std::vector<int>& order, const std::vector<int>& unknownOf);

/// Throws jz::Error(InvalidArgument) naming `who` unless order is a permutation of 0 .. n - 1.
void checkVertexOrder(const std::vector<int>& order, std::size_t n, const char* who);

}  // namespace jz::param

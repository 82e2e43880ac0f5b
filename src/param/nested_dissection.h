#pragma once
// A fill-reducing ordering for the sparse Cholesky of a mesh's vertex system (LSCM) from
// the vertices' positions: nested dissection (George, "Nested dissection of a regular finite
// element mesh", SIAM J. Numer. Anal. 1973) with coordinate bisection, as in the geometric
// partitioners of Miller, Teng, Thurston and Vavasis. On a surface patch of n vertices the
// separators have about sqrt(n) vertices, which bounds the factor's fill by O(n log n) and
// its flops by O(n^1.5), like METIS's orderings, at a fraction of their cost (no graph
// coarsening: a median split per level).
#include <vector>

#include "core/math.h"
#include "param/chart.h"

namespace jz::param {

/// The elimination order of the n = points.size() vertices of a graph given in CSR form
/// (vertex v's neighbours are neighbours[offsets[v] .. offsets[v + 1]); repeats are fine):
/// order[k] is the vertex eliminated k-th. Each level splits the vertices of a part at the
/// median of their widest coordinate; the vertices of the upper half with a neighbour in the
/// lower half are the separator, numbered after both halves. Deterministic: ties broken by
/// vertex index. Cost O(n log n).
std::vector<int> nestedDissectionOrder(const std::vector<Vec3>& points, const std::vector<int>& offsets,
                                       const std::vector<int>& neighbours);

/// The order of all of a chart's vertices (its positions, the triangles' edges as the graph):
/// the one order the solvers of a region share (LscmOptions::vertexOrder,
/// TutteOptions::vertexOrder). Each solver keeps it restricted to its own unknowns (restrictOrder):
/// removing vertices from a graph keeps every separator a separator, so the restriction is a
/// nested-dissection order of what is left. Charts built by Chart::fromFaces from the same faces
/// number their vertices alike, so one order serves all of them.
std::vector<int> chartVertexOrder(const Chart& chart);

/// The vertices of order that are unknowns (unknownOf[v] >= 0), as unknown numbers, in order.
std::vector<int> restrictOrder(const std::vector<int>& order, const std::vector<int>& unknownOf);

/// Throws jz::Error(InvalidArgument) naming `who` unless order is a permutation of 0 .. n - 1.
void checkVertexOrder(const std::vector<int>& order, std::size_t n, const char* who);

}  // namespace jz::param

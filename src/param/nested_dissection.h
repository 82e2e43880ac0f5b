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

namespace jz::param {

/// The elimination order of the n = points.size() vertices of a graph given in CSR form
/// (vertex v's neighbours are neighbours[offsets[v] .. offsets[v + 1]); repeats are fine):
/// order[k] is the vertex eliminated k-th. Each level splits the vertices of a part at the
/// median of their widest coordinate; the vertices of the upper half with a neighbour in the
/// lower half are the separator, numbered after both halves. Deterministic: ties broken by
/// vertex index. Cost O(n log n).
std::vector<int> nestedDissectionOrder(const std::vector<Vec3>& points, const std::vector<int>& offsets,
                                       const std::vector<int>& neighbours);

}  // namespace jz::param

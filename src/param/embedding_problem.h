#pragma once
// The check every chart passes before a pattern is cut through it: an embedding (a flat copy
// of the region that does not overlap itself), which the cut's point location and stitching
// rely on. One rule for every region kind (circles, strips, drawn regions).
#include <string>
#include <utility>
#include <vector>

#include "param/chart.h"
#include "surface/mesh.h"

namespace jz::param {

/// A face counts as having no 3D area (its chart orientation is rounding noise, not a fold)
/// when its area is at most kNoAreaShare times the square of the model's bounding-box
/// diagonal: relative to the model, so the same face is judged alike in every region.
inline constexpr double kNoAreaShare = 1e-12;

/// Empty if chart is an embedding of its region; else why not, starting with "its chart "
/// (folds over: flipped triangles of non-zero 3D area; overlaps itself: border crossings;
/// wraps around itself: branch points). modelDiagonal: the mesh's bounding-box diagonal.
/// border: chart.borderEdges() where the caller has them (they depend on the triangles only).
std::string embeddingProblem(const surface::Mesh& mesh, const Chart& chart, double modelDiagonal,
                             const std::vector<std::pair<int, int>>* border = nullptr);

}  // namespace jz::param

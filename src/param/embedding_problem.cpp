#include "param/embedding_problem.h"

namespace jz::param {

std::string embeddingProblem(const surface::Mesh& mesh, const Chart& chart, double modelDiagonal,
                             const std::vector<std::pair<int, int>>* border) {
  const double noArea = kNoAreaShare * modelDiagonal * modelDiagonal;
  std::size_t folded = 0;
  for (std::size_t i = 0; i < chart.faces.size(); ++i)
    if (!(chart.signedArea(i) > 0) && chart.faceArea(mesh, i) > noArea) ++folded;
  if (folded > 0) return "its chart folds over (" + std::to_string(folded) + " flipped triangles)";
  if (const std::size_t c = border ? chart.borderCrossings(*border) : chart.borderCrossings(); c > 0)
    return "its chart overlaps itself (" + std::to_string(c) + " border crossings)";
  if (const std::size_t b = chart.branchVertices(); b > 0)
    return "its chart wraps around itself (" + std::to_string(b) + " branch points)";
  return {};
}

}  // namespace jz::param

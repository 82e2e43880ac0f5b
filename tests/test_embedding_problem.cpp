// The one chart check (param/embedding_problem.h) every region kind passes before a cut: a
// flipped triangle counts as a fold unless its 3D area is at most kNoAreaShare times the
// model's diagonal squared, whatever the region; a chart that overlaps its own border is
// refused; a flat copy of the region passes.
#include <gtest/gtest.h>

#include <cmath>
#include <utility>

#include "param/embedding_problem.h"
#include "surface/primitives.h"
#include "mapped_chart.h"

using namespace jz;

namespace {

// The grid's chart: its own x, y (an embedding of the flat grid).
param::Chart flatChart(const surface::Mesh& grid) {
  return test::mappedChart(grid, [](const Vec3& p) { return Vec2(p.x, p.y); });
}

}  // namespace

TEST(EmbeddingProblem, AFlatCopyPasses) {
  const surface::Mesh grid = surface::makeGrid(8, 1.0);
  EXPECT_EQ(param::embeddingProblem(grid, flatChart(grid), grid.bounds().diagonal()), "");
}

TEST(EmbeddingProblem, AFlippedFaceIsAFoldUnlessItHasNoAreaAgainstTheModel) {
  const surface::Mesh grid = surface::makeGrid(8, 1.0);
  param::Chart chart = flatChart(grid);
  const std::size_t i = chart.triangles.size() / 2;  // an inner triangle, turned over
  std::swap(chart.triangles[i][1], chart.triangles[i][2]);
  ASSERT_LT(chart.signedArea(i), 0);
  const double area = grid.faceArea(chart.faces[i]);
  // The rule's threshold, on either side: the model's diagonal, not the region, sets it.
  const double atThreshold = std::sqrt(area / param::kNoAreaShare);
  const std::string folds = param::embeddingProblem(grid, chart, 0.99 * atThreshold);
  EXPECT_EQ(folds.rfind("its chart folds over (1 flipped triangles)", 0), 0u) << folds;
  EXPECT_EQ(param::embeddingProblem(grid, chart, 1.01 * atThreshold), "");
  // At the model's own size the face is far above the threshold: a fold.
  EXPECT_NE(param::embeddingProblem(grid, chart, grid.bounds().diagonal()), "");
}

TEST(EmbeddingProblem, AChartThatOverlapsItselfIsRefused) {
  // Two corner vertices pulled across the grid: the border crosses itself.
  const surface::Mesh grid = surface::makeGrid(8, 1.0);
  param::Chart chart = flatChart(grid);
  for (Vec2& p : chart.uv)
    if (p.x > 0.49 && p.y > 0.49) p = Vec2(-p.x * 2, p.y * 0.5);  // folds the top-right corner over
  const std::string why = param::embeddingProblem(grid, chart, grid.bounds().diagonal());
  EXPECT_EQ(why.rfind("its chart ", 0), 0u) << why;
  EXPECT_FALSE(why.empty());
}

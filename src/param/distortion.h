#pragma once
// How much a chart stretches the surface: per face the singular values of the affine map 3D
// triangle -> chart triangle, and over a pattern laid out in the chart the figures a cut through
// that chart would have (scene/chart_policy.h judges charts by them): the 3D area of the hole
// against the pattern's area, the extremes of the local scale, and how far from the anchor the
// hole reaches.
#include <array>
#include <vector>

#include "geom2/loop_index.h"
#include "param/chart.h"
#include "surface/mesh.h"

namespace jz::param {

/// The triangle p0 p1 p2 in its own plane: an isometric copy with q0 = (0,0), q1 on +x and
/// q2 above the x axis (counter-clockwise, as the face is seen from outside). A degenerate
/// face gives q2.y = 0.
std::array<Vec2, 3> triangleInPlane(const std::array<Vec3, 3>& p);

/// The 2x2 Jacobian J of the affine map q_k -> uv_k (columns: images of the plane's x and y
/// axes), i.e. J [q1-q0, q2-q0] = [uv1-uv0, uv2-uv0]. Zero for a degenerate q.
struct Jacobian2 {
  double a = 0, b = 0, c = 0, d = 0;  // [[a, b], [c, d]]
};
Jacobian2 affineJacobian(const std::array<Vec2, 3>& q, const std::array<Vec2, 3>& uv);

/// Singular values of J: sigma1 >= |sigma2|, sigma2 carrying the sign of det J (negative
/// for a triangle the chart flips). Closed form for 2x2 matrices: with E = (a+d)/2,
/// F = (a-d)/2, G = (c+b)/2, H = (c-b)/2, sigma1 = hypot(E,H) + hypot(F,G) and
/// sigma2 = hypot(E,H) - hypot(F,G).
struct SingularValues {
  double sigma1 = 0, sigma2 = 0;
};
SingularValues singularValues(const Jacobian2& j);

/// Singular values of chart face i's map (surface -> chart; > 1 = the chart is larger).
SingularValues faceSingularValues(const surface::Mesh& mesh, const Chart& chart, std::size_t i);

/// Figures of a pattern laid out in a chart, over the chart faces it covers.
struct PatternDistortion {
  double patternArea = 0;    // area of the loops in the chart (holes subtracted)
  double holeArea = 0;       // 3D area under the pattern: sum_T area(P n T) * A_3D(T) / A_chart(T)
  double areaRatio = 0;      // holeArea / patternArea (1 = the hole has the pattern's size)
  double maxScale = 0;       // largest sigma1 over covered faces
  double minScale = 0;       // smallest sigma2 over covered faces (<= 0: a covered face folds)
  double maxAnisotropy = 1;  // largest sigma1 / sigma2 over covered faces (inf if folded)
  double reach = 0;          // largest 3D distance from anchor3 of any covered surface point
  std::size_t coveredFaces = 0;
  std::size_t foldedCovered = 0;  // covered faces the chart flips
};

/// Exact, not sampled: each loop is clipped against each chart triangle one of its edges meets
/// (Sutherland-Hodgman against the convex triangle, signed areas so holes subtract and concave
/// loops come out right); a triangle no edge meets lies wholly inside or outside the loop, and
/// counts whole or not at all (geom2::LoopIndex finds the edges near a triangle). The covered
/// points are mapped to 3D through the triangle's barycentric coordinates, and the farthest
/// of them from anchor3 is the reach (distance is convex, so its maximum over a clipped
/// polygon is at a vertex).
/// loops: closed loops in chart coordinates, outer counter-clockwise, holes clockwise.
/// Cost: O(faces in the loops' bounding boxes + sum over loops of |loop| * faces its edges meet).
PatternDistortion patternDistortion(const surface::Mesh& mesh, const Chart& chart,
                                    const std::vector<geom2::LoopIndex>& loops, const Vec3& anchor3);
/// The same, indexing the loops first (a caller that measures many charts indexes them once).
PatternDistortion patternDistortion(const surface::Mesh& mesh, const Chart& chart,
                                    const std::vector<std::vector<Vec2>>& loops,
                                    const Vec3& anchor3);

}  // namespace jz::param

#pragma once
// The preview before trimming (the paper's "stencil" mode, §6): the pattern laid out in the
// region's chart (scene::preparePlacement) is triangulated in the chart and mapped onto the
// surface through the barycentric coordinates of the chart triangle under each vertex, lifted
// a little along the face normal, and drawn over the model without cutting anything.
#include <vector>

#include "core/triangle_soup.h"
#include "scene/place_pattern.h"
#include "surface/mesh.h"

namespace jz::app {

struct PatternOverlay {
  TriangleSoup soup;                       // world positions, lifted off the surface
  std::vector<surface::FaceId> faceOfTriangle;  // mesh face under each overlay triangle
  std::vector<std::size_t> chartFaces;     // chart face indices the pattern covers (sorted)
};

/// Triangulates prep.patternInChart with interior points about one chart edge apart (so the
/// overlay follows a curved surface), maps it onto mesh (the mesh prep was computed on).
/// Triangles whose corners fall outside the chart are left out.
PatternOverlay makePatternOverlay(const surface::Mesh& mesh, const scene::PreparedPlacement& prep);

/// Distortion of a chart over some of its faces (docs/architecture.md, "Units"): sigma1 >= sigma2
/// are the singular values of the map from a surface triangle to its chart triangle (chart units
/// are model units, so sigma1 = sigma2 = 1 is an isometry).
struct ChartDistortion {
  double maxAngle = 1, meanAngle = 1;  // sigma1 / sigma2 (1 = conformal); mean weighted by area
  double minArea = 1, maxArea = 1;     // sigma1 * sigma2 (1 = area kept)
  std::size_t faces = 0;
};
/// Over chart faces `which` (indices into chart.faces); all faces when which is empty.
ChartDistortion chartDistortion(const surface::Mesh& mesh, const param::Chart& chart,
                                const std::vector<std::size_t>& which);

}  // namespace jz::app

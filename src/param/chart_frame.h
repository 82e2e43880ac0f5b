#pragma once
// Fixing the similarity LSCM leaves free (docs/architecture.md, "Units"): after normalization the
// anchor is at the chart origin, lengths are model units at the anchor, the chart has the
// surface's orientation (counter-clockwise seen from outside), and +y is the given 3D "up"
// direction projected onto the anchor's tangent plane (for screen placement: the screen's up).
#include "param/chart.h"
#include "surface/mesh.h"

namespace jz::param {

struct ChartAnchor {
  std::size_t chartFace = 0;  // index into chart.faces of the face holding the anchor
  Vec3 bary{1.0 / 3.0};       // barycentric coordinates of the anchor in that face
};

struct ChartFrameOptions {
  Vec3 up{0, 1, 0};            // world direction that becomes +y in the chart
  double scaleRadius = 0;      // faces within this 3D distance of the anchor set the scale;
                               // 0 = the anchor face and its edge neighbours
  bool keepScale = false;      // leave the scale as it is (a chart already in model units,
                               // e.g. param/arap.h's): only translate, rotate, un-mirror
};

struct ChartFrame {
  double scale = 1;        // applied to LSCM output (model units per LSCM unit)
  double rotation = 0;     // applied rotation, radians
  bool reflected = false;  // LSCM output was mirrored and has been flipped
};

/// Applies the similarity in place and returns what it did.
ChartFrame normalizeChart(const surface::Mesh& mesh, Chart& chart, const ChartAnchor& anchor,
                          const ChartFrameOptions& options = {});

/// Area-weighted ratio sqrt(A_3D / A_chart) over the given chart faces: 1 means the chart
/// keeps model units there.
double chartScaleRatio(const surface::Mesh& mesh, const Chart& chart,
                       const std::vector<std::size_t>& chartFaces);

}  // namespace jz::param

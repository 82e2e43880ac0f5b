#pragma once
// A mirror partner's pattern as the mirror image of its original's laid-out pattern
// (scene/mirror.h): the original's pattern, as laid out in its chart, is lifted onto the
// surface (each vertex through the chart triangle that holds it), reflected in the mirror
// plane and put into the partner's chart (each point through the closest point of the
// partner's region). The partner so cuts the same elements, at the mirrored places, as its
// original, whatever its own region would have made of the pattern (a crescent-region
// fills a region slightly different from the reflected one with a different count).
#include <optional>
#include <vector>

#include "core/math.h"
#include "geom2/polygon.h"
#include "param/chart.h"
#include "scene/place_pattern.h"
#include "scene/scene.h"
#include "surface/mesh.h"

namespace jz::scene {

/// A laid-out pattern on the surface: per polygon, its outer loop then its holes, 3D points.
struct SurfaceLayout {
  std::vector<std::vector<std::vector<Vec3>>> polygons;
  Vec3 anchor{0};  // the placement's anchor point
  double patternArea = 0;  // the laid-out pattern's area (model units^2): what its hole is held to
};

/// pattern (chart coordinates of chart, a chart of mesh) on the surface. A vertex outside
/// every chart triangle (round-off at the border) takes the closest triangle's point.
SurfaceLayout liftLayout(const surface::Mesh& mesh, const param::Chart& chart, const geom2::PolygonSet& pattern);

struct MirroredLayout {
  geom2::PolygonSet pattern;  // in the partner's chart; outer loops counter-clockwise
  double worstOffSurface = 0;  // largest distance from a reflected point to the partner's region
};

/// layout reflected in the plane through point with unit normal and moved so that its
/// reflected anchor falls on partnerAnchor (the partner's anchor is the closest surface point
/// to the reflected one: on a model that is not quite symmetric the image stays centred on
/// it), in chart (the partner's chart, of mesh): every point by the closest point of chart's
/// faces, ties to the first face in the chart's (canonical) order, so the result does not
/// depend on face ids.
MirroredLayout mirrorLayout(const surface::Mesh& mesh, const param::Chart& chart, const SurfaceLayout& layout,
                            const Vec3& planePoint, const Vec3& planeNormal, const Vec3& partnerAnchor);

/// The region of chart's faces widened by `rings` rings of edge neighbours, charted by LSCM and
/// normalized at (anchorFace, anchorBary) (model units there), faces in canonical order: room
/// for a mirror image that the partner's own region, whose border runs along other faces than
/// its original's, holds too tightly. Any embedding serves, since the image goes through the
/// surface. visited receives every face read. nullopt when the widened region touches a
/// defect or is not planar, or its chart is not an embedding.
std::optional<param::Chart> widenedChart(const surface::Mesh& mesh, const param::Chart& chart, int rings,
                                         surface::FaceId anchorFace, const Vec3& anchorBary, const Vec3& up,
                                         std::vector<surface::FaceId>& visited);

/// A mirror partner's prepared placement takes the mirror image of its original's layout:
/// `original` reflected in the plane through planePoint with unit normal planeNormal, centred
/// on the partner's anchor `at`, in prep's chart or in one widened by up to three rings of
/// faces when the image comes too close to its border (a drawn region's border runs along
/// other faces than its original's); prep's pattern, region and report follow. Where the model
/// is too far from symmetric for the image (its points more than half the pattern's radius off
/// the surface, a loop that crosses itself once put on it, or no widening that holds it), prep
/// keeps the partner's own layout and its report's note says why. The image is held to the
/// guarantee every cut keeps (scene/chart_policy.h, `limits`): its hole against the original's
/// pattern area and, for a circle region (`circle`), its reach from the partner's anchor; an
/// image that breaks it is not used either. Once used, the report's figures are the image's.
/// visited receives every face a widening reads.
void useMirrorImage(const surface::Mesh& mesh, const SurfaceLayout& original, const Vec3& planePoint,
                    const Vec3& planeNormal, const SurfaceAnchor& at, const Vec3& up, bool circle,
                    const ChartLimits& limits, PreparedPlacement& prep, std::vector<surface::FaceId>& visited);

}  // namespace jz::scene

#pragma once
// Which chart a placement is cut through (docs/architecture.md, "Charts"). LSCM first, as the
// paper (§5.1); when it folds, overlaps, or stretches the surface under the pattern beyond
// ChartLimits' "good" band: LSCM of a smaller region (the pattern's reach plus a margin, not
// k * R), then a fold-free chart (Tutte + ARAP, param/tutte.h, param/arap.h) of the smaller and
// of the full region; when none is in the band, each chart with its scale calibrated to the
// pattern's area (a few secant steps on the area ratio against the scale). A chart is never used
// past the guarantee: a hole less than minAreaRatio or more than maxAreaRatio times the pattern's
// area, or reaching farther than maxReach pattern radii from the anchor, is refused with the
// figures. Deterministic: the same region gives bit-identical charts.
#include <limits>
#include <memory>
#include <string>
#include <vector>

#include "core/math.h"
#include "geom2/polygon.h"
#include "param/chart.h"
#include "param/distortion.h"
#include "surface/mesh.h"
#include "surface/region.h"

namespace jz::scene {

struct ChartLimits {
  // The guarantee: never cut past these.
  double minAreaRatio = 0.67; // 3D area of the hole / pattern area, at least
  double maxAreaRatio = 1.5;  // and at most
  double maxReach = 1.25;     // farthest hole point from the anchor (3D) / pattern radius
  // The band in which the first chart tried is taken without looking further.
  double goodAreaLow = 0.85, goodAreaHigh = 1.2;
  double goodReach = 1.2;
};

/// What chooseChart found for the smaller region, which does not depend on the region it is
/// given: a caller that grows its region and asks again passes the same memo, and the smaller
/// region is neither grown nor charted again (a placement that grew five times charted it
/// five times, the same charts each time). Opaque; one per placement.
class ChartMemo {
 public:
  ChartMemo();
  ~ChartMemo();
  ChartMemo(const ChartMemo&) = delete;
  ChartMemo& operator=(const ChartMemo&) = delete;
  struct Impl;
  std::unique_ptr<Impl> impl;
};

struct ChartRequest {
  surface::FaceId anchorFace = 0;  // the face holding the anchor
  Vec3 anchorBary{1.0 / 3.0};
  Vec3 centre{0};                  // the anchor in 3D
  Vec3 up{0, 1, 0};
  const geom2::PolygonSet* pattern = nullptr;  // in chart coordinates (model units)
  double patternRadius = 0;
  double clearance = 0;
  surface::FaceDistanceFn distance;  // for the smaller region (as region growth uses it)
  double diagonal = 0;               // of the mesh's bounding box (degenerate-face threshold)
  std::vector<surface::FaceId>* visited = nullptr;  // receives the faces the smaller region reads
  ChartLimits limits;
  ChartMemo* memo = nullptr;  // the same for every request of one placement (or none)
  bool lscmOnly = false;  // LSCM of the given region alone (no distortion limit, no
                          // guarantee): the baseline bench_charts compares with
  /// The given region's fold-free chart computed on a second thread while the smaller
  /// region's charts are (the same choice, bit for bit; false: one after the other).
  bool concurrent = true;
};

struct ChartChoice {
  bool ok = false;
  param::Chart chart;              // normalized (param/chart_frame.h)
  double chartScale = 0;           // the normalization's scale
  std::string method;              // "lscm", "lscm, smaller region", "tutte+arap", ...
  std::size_t regionFaces = 0;     // of the region the chart covers
  param::PatternDistortion distortion;
  std::string problem;             // why not ok
  /// !ok: some chart was measured (distortion holds the best one's figures), so what failed
  /// is the guarantee, not the fit; guaranteeExcess of those figures says by how much.
  bool measured = false;
  /// !ok: the smallest guaranteeExcess among the charts of the given region itself (not of the
  /// smaller one, which growing does not change); infinite if none was measured.
  double regionExcess = std::numeric_limits<double>::infinity();
  std::string whyNotLscm;          // when another chart was chosen: what LSCM's chart did
  double chartMs = 0;              // time spent computing and normalizing charts
  double checkMs = 0;              // time spent checking them (folds, fit, distortion)
};

/// Chooses the chart for a placement whose region (grown at k * R by the caller, topology
/// checked, in canonical order, region.faces[anchorIndex] the anchor face) is given. On !ok,
/// problem says why, naming the figures when the guarantee refused every chart; the caller
/// may grow the region and ask again. The smaller region is grown, hole-filled and sorted
/// like the caller's (surface/region.h), so the result depends on geometry, not on ids.
ChartChoice chooseChart(const surface::Mesh& mesh, const surface::Region& region,
                        std::size_t anchorIndex, const ChartRequest& request);

/// The guarantee alone: empty if d is within limits, else the refusal naming the figures.
/// patternRadius 0: no limit on the reach (a strip's or a drawn region's pattern follows its
/// curve, not a circle about the anchor).
std::string guaranteeProblem(const param::PatternDistortion& d, double patternRadius,
                             const ChartLimits& limits);

/// How far d is outside the guarantee, on a log scale: 0 within it, else the sum of the
/// area ratio's and the reach's excess over their limits (log(0.5 / 0.67) for a hole of half
/// the pattern's area). What growing a region is judged by: it must come down.
double guaranteeExcess(const param::PatternDistortion& d, double patternRadius, const ChartLimits& limits);

/// The pattern's figures in a chart (param::patternDistortion over its loops), and the
/// guarantee on them: what every region mode measures before it cuts.
param::PatternDistortion measurePattern(const surface::Mesh& mesh, const param::Chart& chart,
                                        const geom2::PolygonSet& pattern, const Vec3& anchor3);

}  // namespace jz::scene

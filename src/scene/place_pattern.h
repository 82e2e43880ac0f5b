#pragma once
// One placement through the pipeline: circular region (§4.1) -> LSCM chart (§5.1) oriented by
// the camera -> the pattern laid out at the anchor (§5.2) -> CDT and trimming (§5.3).
#include <functional>
#include <map>
#include <string>

#include "geom2/polygon.h"
#include "pattern/pattern_input.h"
#include "param/chart.h"
#include "scene/chart_policy.h"
#include "scene/scene.h"
#include "surface/region.h"
#include "trim/cut_pattern.h"

namespace jz::scene {

class ValidPlacement;  // scene/validate.h

/// Wall-clock milliseconds of each stage of one placement's (re)cut.
struct StageTimes {
  double pattern = 0;  // build (or cache hit) of the pattern's polygons, layout in the chart
  double region = 0;   // region growth, hole filling, topology check
  double lscm = 0;     // the charts tried (LSCM, fallbacks: scene/chart_policy.h), normalization
  double fit = 0;      // fold / overlap / fit checks, distortion measures
  double cdt = 0;      // exact CDT of the chart triangles the pattern touches
  double weld = 0;     // edit of the mesh (delete, add, bookkeeping)
  [[nodiscard]] double total() const { return pattern + region + lscm + fit + cdt + weld; }
};

/// Built patterns by everything they depend on (id, parameters, points, scale, tolerances):
/// an edit that moves or rotates a placement, or re-cuts it because a neighbour changed,
/// does not rebuild its polygons (the saw-tooth's CGAL union costs 0.25 ms).
class PatternCache {
 public:
  /// The polygons of key, built by build on a miss; warnings receives the build's warnings
  /// (the manufacturability check with params.check = 1), on a hit as on the miss.
  const geom2::PolygonSet& get(const std::string& key,
                               const std::function<geom2::PolygonSet(std::vector<std::string>&)>& build,
                               std::vector<std::string>& warnings);
  [[nodiscard]] std::size_t size() const { return entries_.size(); }

 private:
  struct Entry {
    geom2::PolygonSet set;
    std::vector<std::string> warnings;
  };
  std::map<std::string, Entry> entries_;
};

/// Default of PlaceOptions::growFaceBudget. Each face of a region costs every chart tried
/// on it (LSCM, Tutte + ARAP, their checks), and a region grows by the square of its radius:
/// growing a large region to find that no chart keeps the guarantee made a refusal cost
/// most of a second, and growth from regions this large almost never finds a chart that
/// does (docs/failure_cost.md).
inline constexpr std::size_t kGrowFaceBudget = 8000;

struct PlaceOptions {
  Vec3 up{0, 1, 0};        // world direction that is "up" for the pattern (screen up)
  int maxGrowSteps = 3;    // how often the region may grow by 1.5x if the pattern overflows
  /// Automatic growth's work bound (scene/growth_cap.h): a region is grown only while the
  /// next one would have at most this many faces. The first region is charted whatever its
  /// size (a larger region.k or strip width asks for a larger one directly).
  std::size_t growFaceBudget = kGrowFaceBudget;
  /// Optional per-face distance (e.g. from the GPU kernel); default is the CPU twin.
  surface::FaceDistanceFn distance;
  /// Optional per-face distance from a strip's curve (polyline through the located samples),
  /// e.g. from the GPU kernel; default: the strip's growth measures each face it reaches.
  std::function<surface::FaceDistanceFn(const std::vector<Vec3>& curve)> curveDistance;
  /// The model's bounding-box diagonal (size checks); 0 = computed from the mesh, O(mesh).
  /// The engine passes the base mesh's, so checks do not depend on earlier cuts.
  double modelDiagonal = 0;
  /// The model's surface area (the growth cap below); 0 = computed from the mesh, O(mesh).
  double modelArea = 0;
  /// Receives every face the placement reads (region growth, hole filling): what its result
  /// depends on.
  std::vector<surface::FaceId>* visited = nullptr;
  StageTimes* times = nullptr;     // stage timings, added to (if given)
  PatternCache* patterns = nullptr;  // reuse built patterns (if given)
  /// The chart choice (scene/chart_policy.h): limits of the guarantee and of the good band;
  /// lscmOnlyCharts = LSCM of the grown region alone: the baseline bench_charts compares with.
  ChartLimits chartLimits;
  bool lscmOnlyCharts = false;
  /// ChartRequest::concurrent: a region's fold-free chart computed on a second thread beside
  /// the smaller region's charts (the same result; false for the comparison).
  bool concurrentCharts = true;
};

/// A placement whose region covers more than this share of the model's surface area is
/// warned about (apply, the viewer): its chart stretches over much of the model, and the cut
/// may take more than the user meant.
inline constexpr double kCoverageWarning = 0.25;

/// A region is not grown past this share of the model's surface area: a placement whose
/// pattern fits only in a region that large is cut far from where it was put, and charting
/// regions of most of the model made a placement that cannot be cut cost seconds.
inline constexpr double kMaxGrownShare = kCoverageWarning;

struct PlaceReport {
  double patternRadius = 0;   // model units, after scale
  double k = 0;               // the region factor finally used (grown if needed)
  std::size_t regionFaces = 0;
  std::size_t patternLoops = 0;
  std::size_t patternVertices = 0;  // after sampling
  std::size_t bandFaces = 0;        // chart faces the cut retriangulated (engine cuts)
  double patternArea = 0;     // in the chart, model units^2
  double chartScale = 0;      // scale applied to the chart's raw output
  // Distortion of the chosen chart over the faces the pattern covers (param/distortion.h).
  std::string chartMethod;    // "lscm", "lscm, smaller region", "tutte+arap", ...
  double holeArea = 0;        // 3D area the cut removes (exact, from the chart)
  double areaRatio = 0;       // holeArea / patternArea
  double minScale = 0;        // smallest local scale (sigma2) of the chart over the pattern
  double maxScale = 0;        // largest local scale (sigma1)
  double maxAnisotropy = 0;   // largest sigma1 / sigma2
  double reach = 0;           // farthest hole point from the anchor (3D) / patternRadius
  double regionShare = 0;     // area of the region charted / area of the model (engine cuts)
  std::string note;           // e.g. "region grown to k = 2.25"
  /// What the user should know about a cut that was made anyway: the manufacturability
  /// check's findings with params.check = 1 (pattern/piece_check.h, feature_check.h).
  std::vector<std::string> warnings;
};

struct PlaceResult {
  trim::CutResult cut;
  PlaceReport report;
  param::Chart chart;              // normalized chart of the region
  geom2::PolygonSet patternInChart;
};

/// Everything up to the cut: the region, its normalized chart, and the pattern laid out in
/// it (chart coordinates = model units at the anchor). The viewer's preview draws this
/// without cutting. Throws like placePattern; never modifies mesh.
struct PreparedPlacement {
  PlaceReport report;
  param::Chart chart;
  geom2::PolygonSet patternInChart;
  double clearance = 0;  // what the cut must keep from the region border
  /// Strip / boundary / geodesic placements (scene/curve_placement.h): every face the region
  /// code read, sorted, no repeats (the engine's dependencies). Empty for circle placements.
  std::vector<surface::FaceId> visited;
  /// Strip / boundary: the curve's samples in the chart (model units at the anchor).
  std::vector<Vec2> curveInChart;
};
/// The report's chart figures (hole area and its ratio, local scale, reach in pattern radii).
void setDistortionFigures(PlaceReport& rep, const param::PatternDistortion& d);

/// A placement's pattern is sampled to this many pattern units (1/500 of one), and its paper
/// bridges and holes are held to kPatternMinFeature (1/100): both follow the pattern's size
/// on the model, times the placement's scale.
inline constexpr double kPatternTolerance = 0.002;
inline constexpr double kPatternMinFeature = 0.01;

/// The pattern's input for placement p, for every region mode: its resolved parameters,
/// points, scale, design, kPatternTolerance and kPatternMinFeature.
pattern::PatternInput patternInputFor(const ValidPlacement& p);

/// Below this many round-off units of the model's coordinates a length of the pattern is not
/// represented (checkRepresentable).
inline constexpr double kMinRepresentable = 1e5;

/// Refuses (PatternDoesNotFit, naming the pattern, the scale or the parameter, and the
/// smallest scale that works) a pattern whose sampling tolerance or length parameters, in
/// model units, are below kMinRepresentable round-off units of coordinates up to
/// coordinateBound (|anchor| + model diagonal): its cut faces would be degenerate.
void checkRepresentable(const ValidPlacement& p, const pattern::PatternInput& input, double coordinateBound);

/// p checked by scene::validate; the overloads taking a Placement check it first (and throw
/// its errors, the key path relative to the placement).
PreparedPlacement preparePlacement(const surface::Mesh& mesh, const ValidPlacement& p,
                                   const SurfaceAnchor& anchor, const PlaceOptions& options = {});
PreparedPlacement preparePlacement(const surface::Mesh& mesh, const Placement& p,
                                   const SurfaceAnchor& anchor, const PlaceOptions& options = {});

/// Cuts placement p into mesh at the resolved surface anchor (face, bary of *mesh*).
/// Throws jz::Error: InvalidArgument (the anchor, the pattern's input), NotADisk,
/// PatternDoesNotFit.
PlaceResult placePattern(const surface::Mesh& mesh, const ValidPlacement& p,
                         const SurfaceAnchor& anchor, const PlaceOptions& options = {});
PlaceResult placePattern(const surface::Mesh& mesh, const Placement& p,
                         const SurfaceAnchor& anchor, const PlaceOptions& options = {});

/// The same, cutting into mesh in place (what recompute does on its working copy): costs
/// what the region costs. faceSource receives, per face of the result, its face in the input.
/// On any jz::Error before the cut (params, region, fit) the mesh is unchanged.
PlaceReport placePatternInPlace(surface::Mesh& mesh, const ValidPlacement& p,
                                const SurfaceAnchor& anchor, const PlaceOptions& options,
                                std::vector<surface::FaceId>* faceSource);
PlaceReport placePatternInPlace(surface::Mesh& mesh, const Placement& p,
                                const SurfaceAnchor& anchor, const PlaceOptions& options,
                                std::vector<surface::FaceId>* faceSource);

}  // namespace jz::scene

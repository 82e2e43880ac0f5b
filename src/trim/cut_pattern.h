#pragma once
// Cutting a pattern out of a surface through its flat chart (paper §5.3). The paper maps the
// pattern boundary back through the depth buffer; we map through barycentric coordinates of
// the chart triangle that holds each new vertex (docs/architecture.md, "Mapping back"), so the
// result does not depend on the view:
//   1. CDT of the chart triangles the pattern touches (the band) with every band edge and
//      every pattern edge as a constraint, crossings split exactly where they meet (exact
//      constructions); chart triangles wholly inside the pattern are dropped as they are,
//      the others are left alone;
//   2. a triangle is in the region / in the pattern by the parity of region-border / pattern
//      edges between it and the outside (topological, no tolerance); each region triangle
//      lies in one chart triangle (its source), found by point location;
//   3. CDT vertices that are region vertices stay the mesh's vertices (so the region's outer
//      border welds back without cracks); new ones are placed by barycentric interpolation;
//   4. triangles inside the pattern are dropped: each pattern loop becomes a boundary loop.
#include <memory>
#include <string>
#include <vector>

#include "geom2/cdt.h"
#include "geom2/polygon.h"
#include "param/chart.h"
#include "surface/face_replacement.h"
#include "surface/mesh.h"

namespace jz::trim {

struct CutOptions {
  /// The pattern must keep at least this distance (model units) from the region's border:
  /// paper left around a hole, and room for the region border to stay untouched.
  double clearance = 0;
  /// The caller has already checked patternFitProblem (scene::preparePlacement does): skip
  /// the second check.
  bool fitChecked = false;
  /// How the band is triangulated (geom2/cdt.h): Auto takes the certified split path and
  /// falls back to the exact one; Exact is the reference the tests compare against.
  geom2::CdtMethod cdtMethod = geom2::CdtMethod::Auto;
};

struct CutStats {
  std::size_t regionFaces = 0;   // faces of the chart (the region)
  std::size_t bandFaces = 0;     // chart faces the pattern's edges touch: retriangulated
  std::size_t insideFaces = 0;   // chart faces wholly inside the pattern: dropped as they are
  std::size_t keptFaces = 0;     // CDT faces kept in the region
  std::size_t removedFaces = 0;  // CDT faces inside the pattern (dropped)
  double removedArea = 0;        // 3D area dropped
  bool cdtExact = false;         // the band CDT took the exact path (the split one refused)
};

struct CutResult : CutStats {
  surface::Mesh mesh;
  /// For each face of the result, the face of the input it lies in.
  std::vector<surface::FaceId> faceSource;
};

/// Why a pattern does not fit a chart, or empty if it fits: every pattern vertex inside a
/// chart triangle, no pattern edge crossing the chart border, clearance kept.
std::string patternFitProblem(const param::Chart& chart, const geom2::PolygonSet& pattern,
                              double clearance);

/// patternFitProblem for one chart asked several times, also about the chart scaled about its
/// origin (the chart policy's calibration tries a chart at several scales): the point locator
/// and the border are built once. problem(pattern, clearance, scale) is patternFitProblem of
/// the chart with every uv times scale, the same answer and message. The chart must outlive it
/// and keep its uv and triangles.
class ChartFit {
 public:
  explicit ChartFit(const param::Chart& chart);
  /// The same, given chart.borderEdges() (they depend on the triangles only).
  ChartFit(const param::Chart& chart, std::vector<std::pair<int, int>> border);
  ~ChartFit();
  ChartFit(const ChartFit&) = delete;
  ChartFit& operator=(const ChartFit&) = delete;
  [[nodiscard]] std::string problem(const geom2::PolygonSet& pattern, double clearance, double scale = 1) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

/// What a cut changes, without changing anything: the faces to remove (chart faces the
/// pattern touches or covers), the new vertices and faces (the CDT of the touched faces with
/// the pattern, outside the pattern), each new face's source face. Only the chart faces that
/// pattern edges cross or touch (the band) are triangulated; faces wholly inside the pattern
/// are removed as they are and the rest of the region is left alone, so the cost follows the
/// pattern's outline, not the region. Throws jz::Error(PatternDoesNotFit) like cutPattern.
struct CutPlan : CutStats {
  surface::FaceReplacement replacement;
};
CutPlan planCut(const surface::Mesh& mesh, const param::Chart& chart,
                const geom2::PolygonSet& pattern, const CutOptions& options = {});

/// The CDT planCut triangulates: the band's vertices (local numbering in chart order) and
/// the pattern's, every band edge (tag 1 on the band's border) and every pattern edge (tag 2)
/// a constraint. For benchmarks and tests of the CDT (bench_cdt, test_cdt_split).
geom2::CdtInput bandCdtInput(const param::Chart& chart, const geom2::PolygonSet& pattern);

/// Cuts pattern (in the chart's coordinates) out of mesh. Preconditions: chart.uv set, no
/// folded chart triangles under the pattern. Throws jz::Error(PatternDoesNotFit) with the
/// reason if patternFitProblem is not empty; the input mesh is never modified.
CutResult cutPattern(const surface::Mesh& mesh, const param::Chart& chart,
                     const geom2::PolygonSet& pattern, const CutOptions& options = {});

/// The same, editing mesh in place (cost of the region plus a linear compaction, instead of
/// a copy of the mesh). faceSource (if given) receives, per face of the result, the face of
/// the input it lies in. On PatternDoesNotFit the mesh is unchanged; an Internal error
/// leaves it broken (surface/face_replacement.h), so edit a working copy.
CutStats cutPatternInPlace(surface::Mesh& mesh, const param::Chart& chart,
                           const geom2::PolygonSet& pattern, const CutOptions& options,
                           std::vector<surface::FaceId>* faceSource);

}  // namespace jz::trim

#include "scene/place_pattern.h"

#include <cmath>
#include <sstream>

#include "core/error.h"
#include "core/log.h"
#include "param/chart_frame.h"
#include "param/lscm.h"
#include "pattern/pattern_registry.h"
#include "surface/region_defects.h"

namespace jz::scene {
namespace {

std::string fmt(double v) {
  std::ostringstream os;
  os << v;
  return os.str();
}

}  // namespace

PreparedPlacement preparePlacement(const surface::Mesh& mesh, const Placement& p, const SurfaceAnchor& anchor,
                 const PlaceOptions& options) {
  if (anchor.face < 0 || std::size_t(anchor.face) >= mesh.faceCount())
    throw Error(ErrorCode::InvalidArgument,
                "anchor face " + std::to_string(anchor.face) + " is not a face of the mesh (" +
                    std::to_string(mesh.faceCount()) + " faces)");
  if (!(p.scale > 0) || !std::isfinite(p.scale))
    throw Error(ErrorCode::InvalidArgument, "scale must be > 0, got " + fmt(p.scale));

  // The pattern in its own units, then scaled and rotated about its anchor (chart origin).
  pattern::PatternInput input;
  input.values = pattern::resolveParams(p.pattern, p.params);
  input.points = p.points;
  // Sampling tolerance and the paper's minimum feature are model units on the surface; by
  // default they follow the pattern's size (1/500 and 1/100 of a pattern unit).
  input.scale = p.scale;
  input.tolerance = options.tolerance > 0 ? options.tolerance : 0.002 * p.scale;
  input.minFeature = 0.01 * p.scale;
  const geom2::PolygonSet unitPattern = pattern::buildPattern(p.pattern, input);
  if (unitPattern.empty())
    throw Error(ErrorCode::InvalidArgument, "pattern '" + p.pattern + "' produced no shape");
  const double rotation = glm::radians(p.rotationDeg);
  PreparedPlacement result;
  result.patternInChart = geom2::transformed(unitPattern, p.scale, rotation, Vec2(0));
  PlaceReport& rep = result.report;
  rep.patternRadius = geom2::radiusAboutOrigin(result.patternInChart);
  rep.patternLoops = geom2::loopCount(result.patternInChart);
  rep.patternArea = geom2::area(result.patternInChart);

  const auto fp = mesh.facePositions(anchor.face);
  const Vec3 centre = anchor.bary.x * fp[0] + anchor.bary.y * fp[1] + anchor.bary.z * fp[2];
  const double diag = mesh.bounds().diagonal();
  const double clearance = 0.02 * rep.patternRadius;

  double k = p.region.k;
  std::string lastProblem;
  for (int step = 0; step <= options.maxGrowSteps; ++step, k *= 1.5) {
    const double radius = k * rep.patternRadius;
    if (radius > diag)
      throw Error(ErrorCode::PatternDoesNotFit,
                  "pattern '" + p.pattern + "' (radius " + fmt(rep.patternRadius) +
                      " after scale) is larger than the model (bounding box diagonal " +
                      fmt(diag) + ")" + (lastProblem.empty() ? "" : ": " + lastProblem));
    surface::Region region =
        surface::growCircularRegion(mesh, anchor.face, centre, radius, options.distance);
    surface::fillRegionHoles(mesh, region, std::max<std::size_t>(8, region.faces.size() / 8));
    // Input defects (surface/mesh_defects.h) cannot be charted or stitched: refuse, naming one.
    if (const auto bad = surface::firstDefectVertex(mesh, region))
      throw Error(ErrorCode::MeshDefect,
                  "the surface region of pattern '" + p.pattern + "' touches a defect of the input mesh at vertex " +
                      std::to_string(mesh.inputVertex(*bad) + 1) +
                      " (non-manifold edge or vertex, degenerate, duplicate or zero-area face; `jianzhi info MESH -v`"
                      " lists them): move the anchor away or repair the mesh");
    const surface::RegionTopology topo = surface::regionTopology(mesh, region);
    if (topo.boundaryLoops == 0)
      throw Error(ErrorCode::PatternDoesNotFit,
                  "pattern '" + p.pattern + "' covers a whole closed part of the model (region of " +
                      std::to_string(region.faces.size()) + " faces has no border); scale it down");
    if (!topo.isPlanar()) {
      std::ostringstream os;
      os << "the surface region of pattern '" << p.pattern << "' (" << region.faces.size()
         << " faces, " << topo.boundaryLoops << " border loops, Euler characteristic "
         << topo.eulerCharacteristic << ") is not a disk: it wraps a handle or is not manifold;"
         << " move the anchor or scale the pattern down";
      throw Error(ErrorCode::NotADisk, os.str());
    }
    param::Chart chart = param::computeLscm(mesh, region.faces);
    param::ChartFrameOptions frameOptions;
    frameOptions.up = options.up;
    const param::ChartFrame frame =
        param::normalizeChart(mesh, chart, param::ChartAnchor{0, anchor.bary}, frameOptions);
    rep.chartScale = frame.scale;
    std::size_t folded = 0;
    for (std::size_t i = 0; i < chart.faces.size(); ++i)
      if (!(chart.signedArea(i) > 0) && mesh.faceArea(chart.faces[i]) > 1e-12 * diag * diag)
        ++folded;
    if (folded > 0) {
      lastProblem = "its chart folds over (" + std::to_string(folded) + " flipped triangles)";
      continue;
    }
    if (const std::size_t crossings = chart.borderCrossings(); crossings > 0) {
      lastProblem = "its chart overlaps itself (" + std::to_string(crossings) + " border crossings)";
      continue;
    }
    if (const std::size_t branches = chart.branchVertices(); branches > 0) {
      lastProblem = "its chart wraps around itself (" + std::to_string(branches) + " branch points)";
      continue;
    }
    lastProblem = trim::patternFitProblem(chart, result.patternInChart, clearance);
    if (!lastProblem.empty()) continue;
    rep.k = k;
    rep.regionFaces = region.faces.size();
    if (step > 0) {
      rep.note = "region grown to k = " + fmt(k) + " so that the pattern fits";
      log::info("pattern '", p.pattern, "': ", rep.note);
    }
    result.chart = std::move(chart);
    result.clearance = clearance;
    return result;
  }
  throw Error(ErrorCode::PatternDoesNotFit,
              "pattern '" + p.pattern + "' does not fit its surface region even at k = " +
                  fmt(k / 1.5) + ": " + lastProblem);
}

PlaceResult placePattern(const surface::Mesh& mesh, const Placement& p,
                         const SurfaceAnchor& anchor, const PlaceOptions& options) {
  PreparedPlacement prep = preparePlacement(mesh, p, anchor, options);
  PlaceResult result;
  trim::CutOptions cutOptions;
  cutOptions.clearance = prep.clearance;
  result.cut = trim::cutPattern(mesh, prep.chart, prep.patternInChart, cutOptions);
  result.report = prep.report;
  result.chart = std::move(prep.chart);
  result.patternInChart = std::move(prep.patternInChart);
  return result;
}

PlaceReport placePatternInPlace(surface::Mesh& mesh, const Placement& p,
                                const SurfaceAnchor& anchor, const PlaceOptions& options,
                                std::vector<surface::FaceId>* faceSource) {
  const PreparedPlacement prep = preparePlacement(mesh, p, anchor, options);
  trim::CutOptions cutOptions;
  cutOptions.clearance = prep.clearance;
  trim::cutPatternInPlace(mesh, prep.chart, prep.patternInChart, cutOptions, faceSource);
  return prep.report;
}

}  // namespace jz::scene

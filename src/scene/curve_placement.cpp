#include "scene/curve_placement.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <sstream>
#include <unordered_map>

#include "core/error.h"
#include "core/log.h"
#include "core/number_text.h"
#include "core/timing.h"
#include "param/chart_frame.h"
#include "param/embedding_problem.h"
#include "param/lscm.h"
#include "pattern/pattern_registry.h"
#include "scene/validate.h"
#include "scene/growth_cap.h"
#include "surface/boundary_region.h"
#include "surface/region_defects.h"
#include "surface/strip_region.h"

namespace jz::scene {
namespace {

// f(), its time added to stage m of options.times (if given), whether it returns or throws.
template <class F>
decltype(auto) timed(const PlaceOptions& options, double StageTimes::*m, F&& f) {
  struct Add {
    double* slot;
    Clock::time_point t0 = Clock::now();
    ~Add() {
      if (slot) *slot += msSince(t0);
    }
  } add{options.times ? &(options.times->*m) : nullptr};
  return f();
}
// Chart point -> pattern units (undo the placement's scale and rotation).
Vec2 toPattern(const Vec2& c, const Placement& p) {
  return rotate2(c, -glm::radians(p.rotationDeg)) / p.scale;
}

void checkTopology(const surface::Mesh& mesh, const surface::Region& region, const Placement& p,
                   bool requireDisk) {
  // Input defects (surface/mesh_defects.h) cannot be charted or stitched, as for circles.
  if (const auto bad = surface::firstDefectVertex(mesh, region))
    throw Error(ErrorCode::MeshDefect,
                "the " + std::string(toString(p.region.mode)) + " region of pattern '" + p.pattern +
                    "' touches a defect of the input mesh at vertex " + std::to_string(mesh.inputVertex(*bad) + 1) +
                    " (non-manifold edge or vertex, degenerate, duplicate or zero-area face; `jianzhi info MESH -v`"
                    " lists them): draw it away from the defect or " + surface::kRepairHint);
  const surface::RegionTopology topo = surface::regionTopology(mesh, region);
  if (topo.boundaryLoops == 0)
    throw Error(ErrorCode::PatternDoesNotFit,
                "the " + std::string(toString(p.region.mode)) + " region covers a whole closed part of the model (" +
                    std::to_string(region.faces.size()) + " faces, no border)");
  if (requireDisk ? !topo.isDisk() : !topo.isPlanar()) {
    std::ostringstream os;
    os << "the " << toString(p.region.mode) << " region of pattern '" << p.pattern << "' ("
       << region.faces.size() << " faces, " << topo.boundaryLoops << " border loops, Euler characteristic "
       << topo.eulerCharacteristic << ") is not a disk";
    throw Error(ErrorCode::NotADisk, os.str());
  }
}

std::size_t chartIndex(const param::Chart& chart, surface::FaceId f) {
  const auto it = std::find(chart.faces.begin(), chart.faces.end(), f);
  JZ_ASSERT(it != chart.faces.end(), "face not in the chart");
  return std::size_t(it - chart.faces.begin());
}

param::Chart flatten(const surface::Mesh& mesh, const surface::Region& region,
                     const surface::SurfacePoint& origin, const PlaceOptions& options,
                     PlaceReport& rep) {
  // Canonical order: the chart and the cut depend on the region's geometry only (engine.h).
  std::vector<surface::FaceId> faces = region.faces;
  surface::sortCanonically(mesh, faces);
  param::Chart chart = param::computeLscm(mesh, faces);
  param::ChartFrameOptions frameOptions;
  frameOptions.up = options.up;
  const param::ChartFrame frame = param::normalizeChart(
      mesh, chart, param::ChartAnchor{chartIndex(chart, origin.face), origin.bary}, frameOptions);
  rep.chartScale = frame.scale;
  return chart;
}

// Fewer, evenly spread points of a dense polyline (both ends kept): the spline through them
// reproduces the curve without the sampling noise of the dense chain.
std::vector<Vec2> decimate(const std::vector<Vec2>& pts, double spacing) {
  std::vector<Vec2> out{pts.front()};
  for (std::size_t i = 1; i + 1 < pts.size(); ++i)
    if (glm::length(pts[i] - out.back()) >= spacing) out.push_back(pts[i]);
  if (out.size() > 1 && glm::length(pts.back() - out.back()) < 0.5 * spacing) out.pop_back();
  out.push_back(pts.back());
  return out;
}

// The guarantee every cut keeps (scene/chart_policy.h): the hole between minAreaRatio and
// maxAreaRatio times the pattern's area, and for a circle no farther from the anchor than
// maxReach pattern radii. Fills the report's figures; empty if kept, else why not.
std::string guarantee(const surface::Mesh& mesh, const param::Chart& chart, PreparedPlacement& result,
                      const Vec3& anchor3, bool circle, const PlaceOptions& options) {
  const param::PatternDistortion d = measurePattern(mesh, chart, result.patternInChart, anchor3);
  result.report.chartMethod = "lscm";
  setDistortionFigures(result.report, d);
  if (!circle) result.report.reach = 0;
  return guaranteeProblem(d, circle ? result.report.patternRadius : 0, options.chartLimits);
}

void finishVisited(std::vector<surface::FaceId>& v, const PlaceOptions& options) {
  std::sort(v.begin(), v.end());
  v.erase(std::unique(v.begin(), v.end()), v.end());
  if (options.visited) options.visited->insert(options.visited->end(), v.begin(), v.end());
}

// Every face a placement read reaches options.visited, whether it succeeds or throws: the
// engine's undo rules need what a failure depended on too (a failure caused by faces of a
// later placement must be retried without them, scene/engine.cpp).
struct VisitedSink {
  const PlaceOptions& options;
  std::vector<surface::FaceId> faces;
  bool done = false;
  ~VisitedSink() {
    if (!done) finishVisited(faces, options);
  }
  std::vector<surface::FaceId> finish() {
    done = true;
    finishVisited(faces, options);
    return faces;
  }
};

// A mirror partner (scene/mirror.h): its curve and region outline are already the reflected
// ones; the pattern is built along their mirror image (x -> -x) and mirrored back, so it
// follows the partner's curve with left and right exchanged, as a reflection does.
geom2::PolygonSet buildFor(const Placement& p, pattern::PatternInput input, std::vector<std::string>& warnings) {
  input.warnings = &warnings;
  if (!p.mirrored) return pattern::buildPattern(p.pattern, input);
  for (Vec2& q : input.points) q.x = -q.x;
  for (Vec2& q : input.region) q.x = -q.x;
  std::reverse(input.region.begin(), input.region.end());  // counter-clockwise again
  return geom2::mirroredX(pattern::buildPattern(p.pattern, input));
}

void layOut(PreparedPlacement& result, const Placement& p, const pattern::PatternInput& input) {
  result.report.warnings.clear();  // laid out again per try: the last try's
  const geom2::PolygonSet unit = buildFor(p, input, result.report.warnings);
  if (unit.empty()) throw Error(ErrorCode::InvalidArgument, "pattern '" + p.pattern + "' produced no shape");
  result.patternInChart = geom2::transformed(unit, p.scale, glm::radians(p.rotationDeg), Vec2(0));
  result.report.patternRadius = geom2::radiusAboutOrigin(result.patternInChart);
  result.report.patternLoops = geom2::loopCount(result.patternInChart);
  result.report.patternArea = geom2::area(result.patternInChart);
}

PreparedPlacement prepareStrip(const surface::Mesh& mesh, double diag, const ValidPlacement& v, const SurfaceAnchor& anchor,
                               const PlaceOptions& options, std::vector<surface::FaceId>& visited) {
  const Placement& p = v.placement();
  if (p.region.samples.size() < 2)
    throw Error(ErrorCode::InvalidArgument, "the strip's curve has not been resolved on the model");
  PreparedPlacement result;
  const double tol = 1e-6 * p.region.width;
  const surface::SurfaceCurve curve = timed(options, &StageTimes::region, [&] {
    return surface::locatePolyline(mesh, anchor.face, p.region.samples, false, tol, &visited);
  });
  const surface::SurfacePoint& mid = curve.samples[curve.sampleAt(0.5 * curve.length())];
  const surface::RegionDistance dist = v.distance();
  double width = p.region.width;
  std::string lastProblem;
  // The curve's distance field (GPU kernel) does not depend on the width: one per placement.
  const surface::FaceDistanceFn field = timed(options, &StageTimes::region, [&] {
    return options.curveDistance ? options.curveDistance(surface::curvePositions(curve)) : surface::FaceDistanceFn{};
  });
  GrowthCap cap(mesh, options);
  std::size_t lastFaces = 0;
  for (int step = 0; step <= options.maxGrowSteps; ++step, width *= 1.25) {
    if (const std::string past = cap.pastBudget(lastFaces, 1.25, "region.width = " + formatNumber(width)); !past.empty()) {
      lastProblem += "; " + past;
      break;
    }
    surface::Region region = timed(options, &StageTimes::region, [&] {
      surface::StripRegion strip = surface::growStripRegion(mesh, curve, width, dist, &visited, field);
      surface::fillRegionHoles(mesh, strip.region, std::max<std::size_t>(8, strip.region.faces.size() / 8), &visited);
      return std::move(strip.region);
    });
    lastFaces = region.faces.size();
    if (step > 0 && cap.exceeded(region)) {
      lastProblem += "; " + GrowthCap::why();
      break;
    }
    timed(options, &StageTimes::region, [&] { checkTopology(mesh, region, p, false); });
    PlaceReport rep;
    param::Chart chart = timed(options, &StageTimes::lscm, [&] { return flatten(mesh, region, mid, options, rep); });
    if (lastProblem = timed(options, &StageTimes::fit, [&] { return param::embeddingProblem(mesh, chart, diag); }); !lastProblem.empty())
      continue;
    // The central line: the curve's image in the chart.
    std::vector<Vec2> line;
    timed(options, &StageTimes::pattern, [&] {
      std::unordered_map<surface::FaceId, std::size_t> index;
      for (std::size_t i = 0; i < chart.faces.size(); ++i) index.emplace(chart.faces[i], i);
      for (const auto& s : curve.samples) line.push_back(chart.pointAt(index.at(s.face), s.bary));
      pattern::PatternInput input = patternInputFor(v);
      const double spacing = std::max(curve.length() / 48, 20 * input.tolerance * p.scale);  // model units
      for (const Vec2& c : decimate(line, spacing)) input.points.push_back(toPattern(c, p));
      result.report = rep;
      layOut(result, p, input);
    });
    result.clearance = 0.02 * width;
    if (lastProblem = timed(options, &StageTimes::fit,
                            [&] { return trim::patternFitProblem(chart, result.patternInChart, result.clearance); });
        !lastProblem.empty())
      continue;
    if (lastProblem = timed(options, &StageTimes::fit,
                            [&] { return guarantee(mesh, chart, result, mid.position, false, options); });
        !lastProblem.empty())
      continue;
    result.report.k = width / p.region.width;
    result.report.regionFaces = region.faces.size();
    if (step > 0) {
      result.report.note = "strip widened to " + formatNumber(width) + " so that the pattern fits";
      log::info("pattern '", p.pattern, "': ", result.report.note);
    }
    result.curveInChart = std::move(line);
    result.chart = std::move(chart);
    return result;
  }
  throw Error(ErrorCode::PatternDoesNotFit, "pattern '" + p.pattern + "' does not fit its strip even at width " +
                                                formatNumber(width / 1.25) + ": " + lastProblem);
}

PreparedPlacement prepareBoundary(const surface::Mesh& mesh, double diag, const ValidPlacement& v, const SurfaceAnchor& anchor,
                                  const PlaceOptions& options, std::vector<surface::FaceId>& visited) {
  const Placement& p = v.placement();
  if (p.region.samples.size() < 3)
    throw Error(ErrorCode::InvalidArgument, "the region's boundary has not been resolved on the model");
  PreparedPlacement result;
  double scaleLen = 0;
  for (std::size_t i = 1; i < p.region.samples.size(); ++i)
    scaleLen += glm::length(p.region.samples[i] - p.region.samples[i - 1]);
  const surface::SurfaceCurve curve = timed(options, &StageTimes::region, [&] {
    return surface::locatePolyline(mesh, anchor.face, p.region.samples, true, 1e-7 * scaleLen, &visited);
  });
  const surface::BoundaryRegion br = timed(options, &StageTimes::region, [&] {
    surface::BoundaryRegion b = surface::fillInsideBoundary(mesh, curve, anchor.face, &visited);
    checkTopology(mesh, b.region, p, true);
    return b;
  });
  PlaceReport rep;
  const surface::SurfacePoint seed{anchor.face, anchor.bary,
                                   mesh.pointAt(anchor.face, anchor.bary)};
  param::Chart chart = timed(options, &StageTimes::lscm, [&] { return flatten(mesh, br.region, seed, options, rep); });
  if (const std::string problem = timed(options, &StageTimes::fit, [&] { return param::embeddingProblem(mesh, chart, diag); });
      !problem.empty())
    throw Error(ErrorCode::PatternDoesNotFit, "the region inside the boundary cannot be flattened: " + problem +
                                                  "; draw a smaller or flatter region");
  timed(options, &StageTimes::pattern, [&] {
    const geom2::Loop outline = chartOutline(chart);
    geom2::Box2 box;
    for (const Vec2& q : outline) box.extend(q);
    result.clearance = 0.01 * glm::length(box.hi - box.lo);
    pattern::PatternInput input = patternInputFor(v);
    if (v.info().needsRegion) {
      for (const Vec2& q : outline) input.region.push_back(toPattern(q, p));
      input.regionMargin = 2 * result.clearance / p.scale;
    }
    result.report = rep;
    layOut(result, p, input);
  });
  if (const std::string problem = timed(options, &StageTimes::fit, [&] {
        return trim::patternFitProblem(chart, result.patternInChart, result.clearance);
      });
      !problem.empty())
    throw Error(ErrorCode::PatternDoesNotFit, "pattern '" + p.pattern + "' does not fit the drawn region: " + problem);
  if (const std::string problem =
          timed(options, &StageTimes::fit, [&] { return guarantee(mesh, chart, result, seed.position, false, options); });
      !problem.empty())
    throw Error(ErrorCode::PatternDoesNotFit, "pattern '" + p.pattern + "' in the drawn region: " + problem +
                                                  "; draw a smaller or flatter region");
  result.report.k = 0;
  result.report.regionFaces = br.region.faces.size();
  for (const auto& s : curve.samples) {
    const auto it = std::find(chart.faces.begin(), chart.faces.end(), s.face);
    if (it != chart.faces.end()) result.curveInChart.push_back(chart.pointAt(std::size_t(it - chart.faces.begin()), s.bary));
  }
  result.chart = std::move(chart);
  return result;
}

// The circle of §4.1 grown by geodesic distance (same growth steps and checks as the
// Euclidean one in place_pattern.cpp).
PreparedPlacement prepareGeodesicCircle(const surface::Mesh& mesh, double diag, const ValidPlacement& v,
                                        const SurfaceAnchor& anchor, const PlaceOptions& options,
                                        std::vector<surface::FaceId>& visited) {
  const Placement& p = v.placement();
  PreparedPlacement result;
  timed(options, &StageTimes::pattern, [&] { layOut(result, p, patternInputFor(v)); });
  const surface::SurfacePoint centre{anchor.face, anchor.bary,
                                     mesh.pointAt(anchor.face, anchor.bary)};
  const double clearance = 0.02 * result.report.patternRadius;
  double k = p.region.k;
  std::string lastProblem;
  std::size_t lastFaces = 0;
  GrowthCap cap(mesh, options);
  for (int step = 0; step <= options.maxGrowSteps; ++step, k *= 1.5) {
    if (const std::string past = cap.pastBudget(lastFaces, 1.5 * 1.5, "region.k = " + formatNumber(k)); !past.empty()) {
      lastProblem += "; " + past;
      break;
    }
    const double radius = k * result.report.patternRadius;
    surface::Region region = timed(options, &StageTimes::region, [&] {
      surface::Region r = surface::growRegionByDistance(mesh, centre, radius, surface::RegionDistance::Geodesic, &visited);
      surface::fillRegionHoles(mesh, r, std::max<std::size_t>(8, r.faces.size() / 8), &visited);
      return r;
    });
    // Growth only adds faces: a region as large as the last one is the same region, already
    // all the surface the anchor reaches, and would be charted and refused again (a pattern
    // far larger than the model ran all the growth steps; found by fuzz_place_cut).
    if (step > 0 && region.faces.size() == lastFaces)
      throw Error(ErrorCode::PatternDoesNotFit,
                  "pattern '" + p.pattern + "' (radius " + formatNumber(result.report.patternRadius) +
                      " after scale) does not fit the whole surface its geodesic region reaches (" +
                      std::to_string(lastFaces) + " faces): " + lastProblem);
    lastFaces = region.faces.size();
    if (step > 0 && cap.exceeded(region)) {
      lastProblem += "; " + GrowthCap::why();
      break;
    }
    timed(options, &StageTimes::region, [&] { checkTopology(mesh, region, p, false); });
    PlaceReport rep = result.report;
    param::Chart chart = timed(options, &StageTimes::lscm, [&] { return flatten(mesh, region, centre, options, rep); });
    if (lastProblem = timed(options, &StageTimes::fit, [&] { return param::embeddingProblem(mesh, chart, diag); }); !lastProblem.empty())
      continue;
    if (lastProblem = timed(options, &StageTimes::fit,
                            [&] { return trim::patternFitProblem(chart, result.patternInChart, clearance); });
        !lastProblem.empty())
      continue;
    const PlaceReport laidOut = result.report;
    result.report = rep;
    if (lastProblem = timed(options, &StageTimes::fit,
                            [&] { return guarantee(mesh, chart, result, centre.position, true, options); });
        !lastProblem.empty()) {
      result.report = laidOut;
      continue;
    }
    result.report.k = k;
    result.report.regionFaces = region.faces.size();
    if (step > 0) result.report.note = "region grown to k = " + formatNumber(k) + " so that the pattern fits";
    result.chart = std::move(chart);
    result.clearance = clearance;
    return result;
  }
  throw Error(ErrorCode::PatternDoesNotFit, "pattern '" + p.pattern + "' does not fit its geodesic region even at k = " +
                                                formatNumber(k / 1.5) + ": " + lastProblem);
}

}  // namespace

geom2::Loop chartOutline(const param::Chart& chart) {
  const auto border = chart.borderEdges();
  // Orient each border edge as its triangle does (the region is on the left).
  std::map<std::pair<int, int>, bool> isBorder;
  for (const auto& e : border) isBorder[e] = true;
  std::unordered_map<int, int> next;
  for (const auto& t : chart.triangles)
    for (int k = 0; k < 3; ++k) {
      const int a = t[k], b = t[(k + 1) % 3];
      if (isBorder.count({std::min(a, b), std::max(a, b)})) next[a] = b;
    }
  JZ_ASSERT(!next.empty(), "chart without border");
  geom2::Loop loop;
  const int start = next.begin()->first;
  int v = start;
  do {
    loop.push_back(chart.uv[std::size_t(v)]);
    v = next.at(v);
  } while (v != start && loop.size() <= next.size());
  return loop;
}

PreparedPlacement prepareCurvePlacement(const surface::Mesh& mesh, const ValidPlacement& v,
                                        const SurfaceAnchor& anchor, const PlaceOptions& options,
                                        double modelDiagonal) {
  VisitedSink sink{options, {}};
  PreparedPlacement result;
  switch (v.placement().region.mode) {
    case RegionMode::Strip: result = prepareStrip(mesh, modelDiagonal, v, anchor, options, sink.faces); break;
    case RegionMode::Boundary: result = prepareBoundary(mesh, modelDiagonal, v, anchor, options, sink.faces); break;
    case RegionMode::Circle: result = prepareGeodesicCircle(mesh, modelDiagonal, v, anchor, options, sink.faces); break;
  }
  result.visited = sink.finish();
  return result;
}

}  // namespace jz::scene

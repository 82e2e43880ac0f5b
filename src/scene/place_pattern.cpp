#include "scene/place_pattern.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <limits>
#include <optional>
#include <sstream>

#include "core/error.h"
#include "core/log.h"
#include "pattern/pattern_registry.h"
#include "pattern/svg_design.h"
#include "scene/curve_placement.h"
#include "scene/growth_cap.h"
#include "surface/region_defects.h"
#include "surface/triangle_geometry.h"

namespace jz::scene {
namespace {

std::string fmt(double v) {
  std::ostringstream os;
  os << v;
  return os.str();
}

using Clock = std::chrono::steady_clock;
double msSince(Clock::time_point t0) {
  return std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
}

// Everything the built polygons depend on, as text (exact: %a keeps every bit).
std::string patternKey(const Placement& p, const pattern::PatternInput& in) {
  std::string key = p.pattern;
  char buf[64];
  auto add = [&](double v) {
    std::snprintf(buf, sizeof buf, " %a", v);
    key += buf;
  };
  for (const auto& [name, value] : in.values) key += " " + name, add(value);
  key += " |";
  for (const Vec2& q : in.points) add(q.x), add(q.y);
  key += " |";
  for (const Vec2& q : in.region) add(q.x), add(q.y);
  key += " |";
  add(in.scale), add(in.tolerance), add(in.minFeature);
  // An SVG design by its content, and whether a mirror partner reflects the pattern.
  std::snprintf(buf, sizeof buf, " | svg %llx mirrored %d",
                in.svg ? static_cast<unsigned long long>(pattern::contentHash(*in.svg)) : 0ull, int(p.mirrored));
  key += buf;
  return key;
}

// Area of the region's faces that come within r of the centre: an upper bound of the surface
// a hole that reaches no farther than r can cover.
double surfaceWithin(const surface::Mesh& mesh, const surface::Region& region, const Vec3& centre, double r) {
  double a = 0;
  for (surface::FaceId f : region.faces) {
    const auto q = mesh.facePositions(f);
    if (surface::pointTriangleDistance(centre, q[0], q[1], q[2]) <= r) a += mesh.faceArea(f);
  }
  return a;
}

std::string tooLittleSurface(const Placement& p, const PlaceReport& rep, double within, const ChartLimits& limits) {
  std::ostringstream os;
  os.precision(3);
  // Lengths go with the scale and areas with its square; the surface within reach grows
  // about as the reach's square where the model is locally a sheet: s * sqrt(ratio) is
  // where the two meet, a first guess for the artist.
  const double ratio = within / (limits.minAreaRatio * rep.patternArea);
  os << "the surface within reach of the anchor (" << limits.maxReach << " pattern radii) has only "
     << within / rep.patternArea << " times the pattern's area, and a hole needs " << limits.minAreaRatio
     << ": the pattern is too large for the model here; try a scale of about " << p.scale * std::sqrt(ratio)
     << " or less";
  return os.str();
}

void setChartFigures(PlaceReport& rep, const ChartChoice& c) {
  rep.chartScale = c.chartScale;
  rep.chartMethod = c.method;
  setDistortionFigures(rep, c.distortion);
}

}  // namespace

void setDistortionFigures(PlaceReport& rep, const param::PatternDistortion& d) {
  rep.holeArea = d.holeArea;
  rep.areaRatio = d.areaRatio;
  rep.minScale = d.minScale;
  rep.maxScale = d.maxScale;
  rep.maxAnisotropy = d.maxAnisotropy;
  rep.reach = rep.patternRadius > 0 ? d.reach / rep.patternRadius : 0;
}

const geom2::PolygonSet& PatternCache::get(
    const std::string& key, const std::function<geom2::PolygonSet(std::vector<std::string>&)>& build,
    std::vector<std::string>& warnings) {
  auto it = entries_.find(key);
  if (it == entries_.end()) {
    if (entries_.size() > 256) entries_.clear();  // a long animation sweeps parameters: stay small
    Entry e;
    e.set = build(e.warnings);
    it = entries_.emplace(key, std::move(e)).first;
  }
  warnings.insert(warnings.end(), it->second.warnings.begin(), it->second.warnings.end());
  return it->second.set;
}

pattern::PatternInput patternInputFor(const Placement& p, const PlaceOptions& options) {
  pattern::PatternInput input;
  input.values = pattern::resolveParams(p.pattern, p.params);
  input.points = p.points;
  // Sampling tolerance and the paper's minimum feature are model units on the surface; by
  // default they follow the pattern's size (1/500 and 1/100 of a pattern unit).
  input.scale = p.scale;
  input.tolerance = options.tolerance > 0 ? options.tolerance : 0.002 * p.scale;
  input.minFeature = 0.01 * p.scale;
  input.svg = p.svgDesign;
  return input;
}

void checkRepresentable(const Placement& p, const pattern::PatternInput& input, double coordinateBound) {
  // New vertices are doubles near the anchor: each is off by up to ~coordinateBound * 2^-52.
  // Lengths of the pattern (its sampling tolerance, its length parameters times scale) at
  // kMinRepresentable of that error or less would make cut faces whose shape is rounding
  // noise (zero-area faces); such a pattern is refused instead.
  const double roundoff = coordinateBound * std::ldexp(1.0, -52);
  const double limit = kMinRepresentable * roundoff;
  auto refuse = [&](const std::string& what, double length) {
    throw Error(ErrorCode::PatternDoesNotFit,
                "pattern '" + p.pattern + "' at scale " + fmt(p.scale) + " is too small for this model: " + what +
                    " is " + fmt(length) + " model units, and coordinates of the model (up to " +
                    fmt(coordinateBound) + ") hold lengths only down to about " + fmt(limit) +
                    " in double precision; use a scale of at least " + fmt(p.scale * limit / length));
  };
  if (input.tolerance < limit) refuse("its curve sampling tolerance (0.002 x scale)", input.tolerance);
  const pattern::PatternInfo& info = pattern::patternInfo(p.pattern);
  for (const pattern::ParamSpec& spec : info.params) {
    if (spec.unit != "model units") continue;
    const auto it = input.values.find(spec.name);
    if (it == input.values.end() || !(it->second > 0)) continue;  // a zero gap is no feature
    const double length = it->second * p.scale;
    if (length < limit)
      refuse("parameter '" + spec.name + "' = " + fmt(it->second) + " times the scale", length);
  }
}

PreparedPlacement preparePlacement(const surface::Mesh& mesh, const Placement& p,
                                   const SurfaceAnchor& anchor, const PlaceOptions& options) {
  StageTimes localTimes;
  StageTimes& times = options.times ? *options.times : localTimes;
  auto t0 = Clock::now();
  // Checks every region mode shares, once.
  if (anchor.face < 0 || std::size_t(anchor.face) >= mesh.faceCount() || mesh.isDeleted(anchor.face))
    throw Error(ErrorCode::InvalidArgument,
                "anchor face " + std::to_string(anchor.face) + " is not a face of the mesh (" +
                    std::to_string(mesh.faceCount()) + " faces)");
  if (!(p.scale > 0) || !std::isfinite(p.scale))
    throw Error(ErrorCode::InvalidArgument, "scale must be > 0, got " + fmt(p.scale));
  // The range scene files are held to (io/scene_json.cpp), for scenes built in code too: a k
  // of 0 reached an assertion in the geodesic circle (found by fuzz_place_cut).
  if (p.region.mode == "circle" && !(p.region.k >= 1.0 && p.region.k <= 10.0))
    throw Error(ErrorCode::InvalidArgument, "region k must be in [1, 10], got " + fmt(p.region.k));
  const Vec3 centre = mesh.pointAt(anchor.face, anchor.bary);
  const double diag = options.modelDiagonal > 0 ? options.modelDiagonal : mesh.bounds().diagonal();
  // The pattern in its own units, then scaled and rotated about its anchor (chart origin).
  pattern::PatternInput input = patternInputFor(p, options);
  checkRepresentable(p, input, glm::length(centre) + diag);
  // Strips, drawn boundaries and geodesic circles have their own path
  // (scene/curve_placement.h); the paper's Euclidean circle below is unchanged.
  if (usesCurvePlacement(p)) return prepareCurvePlacement(mesh, p, anchor, options);
  // A mirror partner's pattern is reflected (x -> -x) before rotation (scene/mirror.h).
  auto build = [&](std::vector<std::string>& warnings) {
    pattern::PatternInput in = input;
    in.warnings = &warnings;
    geom2::PolygonSet s = pattern::buildPattern(p.pattern, in);
    return p.mirrored ? geom2::mirroredX(s) : s;
  };
  PreparedPlacement result;
  geom2::PolygonSet built;
  const geom2::PolygonSet& unitPattern =
      options.patterns ? options.patterns->get(patternKey(p, input), build, result.report.warnings)
                       : (built = build(result.report.warnings));
  if (unitPattern.empty())
    throw Error(ErrorCode::InvalidArgument, "pattern '" + p.pattern + "' produced no shape");
  const double rotation = glm::radians(p.rotationDeg);
  result.patternInChart = geom2::transformed(unitPattern, p.scale, rotation, Vec2(0));
  PlaceReport& rep = result.report;
  rep.patternRadius = geom2::radiusAboutOrigin(result.patternInChart);
  rep.patternLoops = geom2::loopCount(result.patternInChart);
  for (const auto& poly : result.patternInChart) {
    rep.patternVertices += poly.outer.size();
    for (const auto& h : poly.holes) rep.patternVertices += h.size();
  }
  rep.patternArea = geom2::area(result.patternInChart);

  const double clearance = 0.02 * rep.patternRadius;
  times.pattern += msSince(t0);

  ChartRequest chartRequest;  // scene/chart_policy.h: LSCM, else a smaller region, else Tutte
  chartRequest.anchorFace = anchor.face;
  chartRequest.anchorBary = anchor.bary;
  chartRequest.centre = centre;
  chartRequest.up = options.up;
  chartRequest.pattern = &result.patternInChart;
  chartRequest.patternRadius = rep.patternRadius;
  chartRequest.clearance = clearance;
  chartRequest.distance = options.distance;
  chartRequest.visited = options.visited;
  chartRequest.diagonal = diag;
  chartRequest.limits = options.chartLimits;
  chartRequest.lscmOnly = options.lscmOnlyCharts;
  ChartMemo memo;  // the smaller region's charts, once for every growth step
  chartRequest.memo = &memo;

  // The chosen chart, its k and step: the report's figures and the prepared chart.
  auto finish = [&](ChartChoice&& choice, double k, int step) {
    setChartFigures(rep, choice);
    rep.k = k;
    rep.regionFaces = choice.regionFaces;
    if (step > 0) rep.note = "region grown to k = " + fmt(k) + " so that the pattern fits";
    if (!choice.whyNotLscm.empty())
      rep.note += (rep.note.empty() ? "" : "; ") +
                  ("chart by " + choice.method + " (" + choice.whyNotLscm + ")");
    if (!rep.note.empty()) log::info("pattern '", p.pattern, "': ", rep.note);
    result.chart = std::move(choice.chart);
    result.clearance = clearance;
    return std::move(result);
  };
  double k = p.region.k;
  std::string lastProblem;
  // The best chart's distance from the guarantee at the last step (scene/chart_policy.h):
  // a larger region is tried only while it brings that down (or while the pattern did not
  // fit at all, which is what growing is for); a placement that cannot be cut then fails
  // after one or two regions, not after every chart of four.
  double lastExcess = std::numeric_limits<double>::infinity();
  double triedK = k;
  GrowthCap cap(mesh, options);
  int stalled = 0;  // growth steps in a row that did not come closer
  const double reachRadius = options.chartLimits.maxReach * rep.patternRadius;
  for (int step = 0; step <= options.maxGrowSteps; ++step, k *= 1.5) {
    const double radius = k * rep.patternRadius;
    if (rep.patternRadius > diag)
      throw Error(ErrorCode::PatternDoesNotFit,
                  "pattern '" + p.pattern + "' (radius " + fmt(rep.patternRadius) +
                      " after scale) is larger than the model (bounding box diagonal " + fmt(diag) +
                      "); a scale below " + fmt(p.scale * diag / rep.patternRadius) + " is needed at the least");
    if (radius > diag) {
      if (lastProblem.empty())
        throw Error(ErrorCode::PatternDoesNotFit,
                    "pattern '" + p.pattern + "' (radius " + fmt(rep.patternRadius) +
                        " after scale) needs a region (k = " + fmt(k) + " pattern radii) larger than the model " +
                        "(bounding box diagonal " + fmt(diag) + "); scale it down or lower the region's k");
      break;
    }
    t0 = Clock::now();
    surface::Region region = surface::growCircularRegion(mesh, anchor.face, centre, radius,
                                                         options.distance, options.visited);
    surface::fillRegionHoles(mesh, region, std::max<std::size_t>(8, region.faces.size() / 8),
                             options.visited);
    // Input defects (surface/mesh_defects.h) cannot be charted or stitched: refuse, naming one.
    const auto bad = surface::firstDefectVertex(mesh, region);
    if (bad)
      throw Error(ErrorCode::MeshDefect,
                  "the surface region of pattern '" + p.pattern + "' touches a defect of the input mesh at vertex " +
                      std::to_string(mesh.inputVertex(*bad) + 1) +
                      " (non-manifold edge or vertex, degenerate, duplicate or zero-area face; `jianzhi info MESH -v`"
                      " lists them): move the anchor away or " + surface::kRepairHint);
    if (step > 0 && cap.exceeded(region)) {  // stop, and say what the last region did
      lastProblem += "; " + GrowthCap::why();
      break;
    }
    triedK = k;
    // Canonical order: the chart, LSCM's factorization and the cut then depend on the
    // region's geometry only, not on face ids (engine.h).
    surface::sortCanonically(mesh, region.faces);
    const std::size_t anchorIndex = std::size_t(
        std::find(region.faces.begin(), region.faces.end(), anchor.face) - region.faces.begin());
    const surface::RegionTopology topo = surface::regionTopology(mesh, region);
    times.region += msSince(t0);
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
    // A cheap bound before any chart: the hole lies within reach of the anchor and in the
    // region, so it cannot be larger than the region's faces within reach. Too little surface
    // there: no chart of this region can keep the guarantee.
    t0 = Clock::now();
    const double within = surfaceWithin(mesh, region, centre, reachRadius);
    times.fit += msSince(t0);
    if (within < options.chartLimits.minAreaRatio * rep.patternArea) {
      lastProblem = tooLittleSurface(p, rep, within, options.chartLimits);
      continue;
    }
    ChartChoice choice = chooseChart(mesh, region, anchorIndex, chartRequest);
    times.lscm += choice.chartMs;
    times.fit += choice.checkMs;
    if (choice.ok) return finish(std::move(choice), k, step);
    lastProblem = choice.problem;
    if (choice.measured) {
      // The charts growth changes (the given region's, not the smaller one's) came no closer
      // to the guarantee than last time: a yet larger region will not either.
      if (choice.regionExcess < lastExcess) {
        lastExcess = choice.regionExcess;
        stalled = 0;
      } else if (++stalled == 2) {
        break;
      }
    }
  }
  throw Error(ErrorCode::PatternDoesNotFit,
              "pattern '" + p.pattern + "' does not fit its surface region even at k = " + fmt(triedK) + ": " +
                  lastProblem);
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
  cutOptions.fitChecked = true;
  trim::cutPatternInPlace(mesh, prep.chart, prep.patternInChart, cutOptions, faceSource);
  return prep.report;
}

}  // namespace jz::scene

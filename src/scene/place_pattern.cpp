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
#include "core/number_text.h"
#include "core/timing.h"
#include "pattern/pattern_registry.h"
#include "pattern/svg_design.h"
#include "scene/curve_placement.h"
#include "scene/validate.h"
#include "scene/growth_cap.h"
#include "surface/region_defects.h"
#include "surface/triangle_geometry.h"

namespace jz::scene {
namespace {

// Everything the built polygons depend on, as text (exact: %a keeps every bit).
std::string patternKey(const Placement& p, const pattern::PatternInput& in) {
  std::string key = p.pattern;
  char buf[64];
  auto add = [&](double v) {
    std::snprintf(buf, sizeof buf, " %a", v);
    key += buf;
  };
  for (const auto& [name, value] : in.params.values()) key += " " + name, add(value);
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
  return surface::areaWithin(mesh, region.faces, centre, r);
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

pattern::PatternInput patternInputFor(const ValidPlacement& v) {
  const Placement& p = v.placement();
  pattern::PatternInput input;
  input.params = v.params();
  input.points = p.points;
  input.tolerance = kPatternTolerance;
  input.minFeature = kPatternMinFeature;
  input.scale = p.scale;
  input.svg = p.svgDesign;
  return input;
}

void checkRepresentable(const ValidPlacement& v, const pattern::PatternInput& input, double coordinateBound) {
  // New vertices are doubles near the anchor: each is off by up to ~coordinateBound * 2^-52.
  // Lengths of the pattern (its sampling tolerance, its length parameters times scale) at
  // kMinRepresentable of that error or less would make cut faces whose shape is rounding
  // noise (zero-area faces); such a pattern is refused instead.
  const Placement& p = v.placement();
  const double roundoff = coordinateBound * std::ldexp(1.0, -52);
  const double limit = kMinRepresentable * roundoff;
  auto refuse = [&](const std::string& what, double length) {
    throw Error(ErrorCode::PatternDoesNotFit,
                "pattern '" + p.pattern + "' at scale " + formatNumber(p.scale) + " is too small for this model: " + what +
                    " is " + formatNumber(length) + " model units, and coordinates of the model (up to " +
                    formatNumber(coordinateBound) + ") hold lengths only down to about " + formatNumber(limit) +
                    " in double precision; use a scale of at least " + formatNumber(p.scale * limit / length));
  };
  const double tolerance = input.tolerance * p.scale;  // model units
  if (tolerance < limit) refuse("its curve sampling tolerance (0.002 x scale)", tolerance);
  for (const pattern::ParamSpec& spec : v.info().params) {
    if (spec.unit != "model units") continue;
    const double value = v.params()[spec.name];
    if (!(value > 0)) continue;  // a zero gap is no feature
    const double length = value * p.scale;
    if (length < limit) refuse("parameter '" + spec.name + "' = " + formatNumber(value) + " times the scale", length);
  }
}

namespace {

void checkAnchorFace(const surface::Mesh& mesh, const SurfaceAnchor& anchor) {
  if (anchor.face < 0 || std::size_t(anchor.face) >= mesh.faceCount() || mesh.isDeleted(anchor.face))
    throw Error(ErrorCode::InvalidArgument,
                "anchor face " + std::to_string(anchor.face) + " is not a face of the mesh (" +
                    std::to_string(mesh.faceCount()) + " faces)");
}

// The circle's pattern (§5.2): built, or taken from the cache; reflected (x -> -x) for a
// mirror partner (scene/mirror.h); scaled and rotated about its anchor, the chart's origin.
// Fills the report's pattern figures.
void layOutCirclePattern(const Placement& p, const pattern::PatternInput& input, const PlaceOptions& options,
                         PreparedPlacement& result) {
  auto build = [&](std::vector<std::string>& warnings) {
    pattern::PatternInput in = input;
    in.warnings = &warnings;
    geom2::PolygonSet s = pattern::buildPattern(p.pattern, in);
    return p.mirrored ? geom2::mirroredX(s) : s;
  };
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
}

// The paper's circle (§4.1) grown until a chart of it keeps the guarantee
// (scene/chart_policy.h): region k = p.region.k pattern radii, then 1.5 times larger per
// step while the pattern does not fit, the chart comes closer to the guarantee, the
// region stays under kMaxGrownShare of the model and the next one within the face budget.
class CircleGrowth {
 public:
  CircleGrowth(const surface::Mesh& mesh, const Placement& p, const SurfaceAnchor& anchor, const Vec3& centre,
               double diag, const PlaceOptions& options, StageTimes& times, PreparedPlacement&& laidOut)
      : mesh_(mesh), p_(p), anchor_(anchor), centre_(centre), diag_(diag), options_(options), times_(times),
        result_(std::move(laidOut)), cap_(mesh, options) {
    const PlaceReport& rep = result_.report;
    clearance_ = 0.02 * rep.patternRadius;
    reachRadius_ = options.chartLimits.maxReach * rep.patternRadius;
    request_.anchorFace = anchor.face;  // scene/chart_policy.h: LSCM, else a smaller region, else Tutte
    request_.anchorBary = anchor.bary;
    request_.centre = centre;
    request_.up = options.up;
    request_.pattern = &result_.patternInChart;
    request_.patternRadius = rep.patternRadius;
    request_.clearance = clearance_;
    request_.distance = options.distance;
    request_.visited = options.visited;
    request_.diagonal = diag;
    request_.limits = options.chartLimits;
    request_.lscmOnly = options.lscmOnlyCharts;
    request_.concurrent = options.concurrentCharts;
    request_.memo = &memo_;  // the smaller region's charts, once for every growth step
  }

  PreparedPlacement run() {
    double k = p_.region.k;
    triedK_ = k;
    for (int step = 0; step <= options_.maxGrowSteps; ++step, k *= 1.5) {
      if (!fitsInModel(k)) break;
      if (const std::string past = cap_.pastBudget(lastFaces_, 1.5 * 1.5, "region.k = " + formatNumber(k)); !past.empty()) {
        lastProblem_ += "; " + past;
        break;
      }
      std::optional<Grown> grown = grow(step, k);
      if (!grown) break;
      lastFaces_ = grown->region.faces.size();
      if (!enoughSurface(grown->region)) continue;
      // Growth only adds faces: a region equal to the one charted last is charted the same
      // way (deterministic) and refused the same way, so its choice is the last one again.
      if (grown->region.faces == lastCharted_) {
        if (stalled(lastMeasured_, lastRegionExcess_)) break;
        continue;
      }
      ChartChoice choice = chooseChart(mesh_, grown->region, grown->anchorIndex, request_);
      times_.lscm += choice.chartMs;
      times_.fit += choice.checkMs;
      if (choice.ok) return finish(std::move(choice), k, step);
      lastProblem_ = choice.problem;
      lastCharted_ = std::move(grown->region.faces);
      lastMeasured_ = choice.measured;
      lastRegionExcess_ = choice.regionExcess;
      if (stalled(choice.measured, choice.regionExcess)) break;
    }
    throw Error(ErrorCode::PatternDoesNotFit, "pattern '" + p_.pattern +
                                                  "' does not fit its surface region even at k = " + formatNumber(triedK_) +
                                                  ": " + lastProblem_);
  }

 private:
  struct Grown {
    surface::Region region;
    std::size_t anchorIndex = 0;  // of the anchor's face in region.faces
  };

  // False when a region of k pattern radii would be larger than the model and an earlier
  // region was tried (the last problem is then the answer); throws when none was.
  bool fitsInModel(double k) const {
    const double r = result_.report.patternRadius;
    if (r > diag_)
      throw Error(ErrorCode::PatternDoesNotFit,
                  "pattern '" + p_.pattern + "' (radius " + formatNumber(r) + " after scale) is larger than the model " +
                      "(bounding box diagonal " + formatNumber(diag_) + "); a scale below " + formatNumber(p_.scale * diag_ / r) +
                      " is needed at the least");
    if (k * r <= diag_) return true;
    if (lastProblem_.empty())
      throw Error(ErrorCode::PatternDoesNotFit,
                  "pattern '" + p_.pattern + "' (radius " + formatNumber(r) + " after scale) needs a region (k = " + formatNumber(k) +
                      " pattern radii) larger than the model " + "(bounding box diagonal " + formatNumber(diag_) +
                      "); scale it down or lower the region's k");
    return false;
  }

  // The region of step `step` (k pattern radii): grown, its small holes filled, in canonical
  // order (the chart, LSCM's factorization and the cut then depend on the region's geometry
  // only, not on face ids: engine.h). Throws for a region that touches an input defect, covers
  // a closed part or is not a disk; nullopt for one grown past kMaxGrownShare of the model.
  std::optional<Grown> grow(int step, double k) {
    const auto t0 = Clock::now();
    Grown g;
    surface::Region& region = g.region;
    const double radius = k * result_.report.patternRadius;
    // Past the growth cap while growing: stop there (holes only add area), unless the mesh has
    // an input defect that the whole region could touch (that refusal comes first).
    if (step > 0 && defectFree()) {
      std::optional<surface::Region> upTo = surface::growCircularRegionUpTo(
          mesh_, anchor_.face, centre_, radius, cap_.maxArea(), options_.distance, options_.visited);
      if (!upTo) {
        times_.region += msSince(t0);
        lastProblem_ += "; " + GrowthCap::why();
        return std::nullopt;
      }
      region = std::move(*upTo);
    } else {
      region = surface::growCircularRegion(mesh_, anchor_.face, centre_, radius, options_.distance, options_.visited);
    }
    surface::fillRegionHoles(mesh_, region, std::max<std::size_t>(8, region.faces.size() / 8), options_.visited);
    // Input defects (surface/mesh_defects.h) cannot be charted or stitched: refuse, naming one.
    if (const auto bad = surface::firstDefectVertex(mesh_, region))
      throw Error(ErrorCode::MeshDefect,
                  "the surface region of pattern '" + p_.pattern + "' touches a defect of the input mesh at vertex " +
                      std::to_string(mesh_.inputVertex(*bad) + 1) +
                      " (non-manifold edge or vertex, degenerate, duplicate or zero-area face; `jianzhi info MESH -v`"
                      " lists them): move the anchor away or " + surface::kRepairHint);
    if (step > 0 && cap_.exceeded(region)) {  // stop, and say what the last region did
      times_.region += msSince(t0);
      lastProblem_ += "; " + GrowthCap::why();
      return std::nullopt;
    }
    triedK_ = k;
    surface::sortCanonically(mesh_, region.faces);
    g.anchorIndex = std::size_t(std::find(region.faces.begin(), region.faces.end(), anchor_.face) - region.faces.begin());
    const surface::RegionTopology topo = surface::regionTopology(mesh_, region);
    times_.region += msSince(t0);
    if (topo.boundaryLoops == 0)
      throw Error(ErrorCode::PatternDoesNotFit,
                  "pattern '" + p_.pattern + "' covers a whole closed part of the model (region of " +
                      std::to_string(region.faces.size()) + " faces has no border); scale it down");
    if (!topo.isPlanar()) {
      std::ostringstream os;
      os << "the surface region of pattern '" << p_.pattern << "' (" << region.faces.size() << " faces, "
         << topo.boundaryLoops << " border loops, Euler characteristic " << topo.eulerCharacteristic
         << ") is not a disk: it wraps a handle or is not manifold;" << " move the anchor or scale the pattern down";
      throw Error(ErrorCode::NotADisk, os.str());
    }
    return g;
  }

  bool defectFree() {
    if (!defectFree_) defectFree_ = !surface::hasDefectVertex(mesh_);
    return *defectFree_;
  }

  // A cheap bound before any chart: the hole lies within reach of the anchor and in the
  // region, so it cannot be larger than the region's faces within reach. Too little surface
  // there: no chart of this region can keep the guarantee (lastProblem_ says so).
  bool enoughSurface(const surface::Region& region) {
    const auto t0 = Clock::now();
    const double within = surfaceWithin(mesh_, region, centre_, reachRadius_);
    times_.fit += msSince(t0);
    if (!(within < options_.chartLimits.minAreaRatio * result_.report.patternArea)) return true;
    lastProblem_ = tooLittleSurface(p_, result_.report, within, options_.chartLimits);
    return false;
  }

  // The best chart's distance from the guarantee at the last step (scene/chart_policy.h):
  // a larger region is tried only while it brings that down (or while the pattern did not
  // fit at all, which is what growing is for); a placement that cannot be cut then fails
  // after one or two regions, not after every chart of four. True: stop growing.
  bool stalled(bool measured, double regionExcess) {
    if (!measured) return false;
    // The charts growth changes (the given region's, not the smaller one's) came no closer
    // to the guarantee than last time: a yet larger region will not either.
    if (regionExcess < lastExcess_) {
      lastExcess_ = regionExcess;
      stalledSteps_ = 0;
      return false;
    }
    return ++stalledSteps_ == 2;
  }

  // The chosen chart, its k and step: the report's figures and the prepared chart.
  PreparedPlacement finish(ChartChoice&& choice, double k, int step) {
    PlaceReport& rep = result_.report;
    setChartFigures(rep, choice);
    rep.k = k;
    rep.regionFaces = choice.regionFaces;
    if (step > 0) rep.note = "region grown to k = " + formatNumber(k) + " so that the pattern fits";
    if (!choice.whyNotLscm.empty())
      rep.note += (rep.note.empty() ? "" : "; ") + ("chart by " + choice.method + " (" + choice.whyNotLscm + ")");
    if (!rep.note.empty()) log::info("pattern '", p_.pattern, "': ", rep.note);
    result_.chart = std::move(choice.chart);
    result_.clearance = clearance_;
    return std::move(result_);
  }

  const surface::Mesh& mesh_;
  const Placement& p_;
  const SurfaceAnchor& anchor_;
  const Vec3 centre_;
  const double diag_;
  const PlaceOptions& options_;
  StageTimes& times_;
  PreparedPlacement result_;
  GrowthCap cap_;
  double clearance_ = 0;
  double reachRadius_ = 0;
  ChartRequest request_;
  ChartMemo memo_;
  std::string lastProblem_;
  std::vector<surface::FaceId> lastCharted_;  // the last region charted (canonical order)
  bool lastMeasured_ = false;                 // and what its choice found
  double lastRegionExcess_ = std::numeric_limits<double>::infinity();
  double lastExcess_ = std::numeric_limits<double>::infinity();
  double triedK_ = 0;
  std::size_t lastFaces_ = 0;  // of the last region grown
  int stalledSteps_ = 0;  // growth steps in a row that did not come closer
  std::optional<bool> defectFree_;  // no input defect anywhere in the mesh
};

}  // namespace

PreparedPlacement preparePlacement(const surface::Mesh& mesh, const ValidPlacement& v,
                                   const SurfaceAnchor& anchor, const PlaceOptions& options) {
  StageTimes localTimes;
  StageTimes& times = options.times ? *options.times : localTimes;
  const auto t0 = Clock::now();
  checkAnchorFace(mesh, anchor);
  const Vec3 centre = mesh.pointAt(anchor.face, anchor.bary);
  const double diag = options.modelDiagonal > 0 ? options.modelDiagonal : mesh.bounds().diagonal();
  // The pattern in its own units, then scaled and rotated about its anchor (chart origin).
  const pattern::PatternInput input = patternInputFor(v);
  checkRepresentable(v, input, glm::length(centre) + diag);
  // Strips, drawn boundaries and geodesic circles have their own path
  // (scene/curve_placement.h); the paper's Euclidean circle below is unchanged.
  if (v.drawnOrGeodesic()) return prepareCurvePlacement(mesh, v, anchor, options, diag);
  PreparedPlacement laidOut;
  layOutCirclePattern(v.placement(), input, options, laidOut);
  times.pattern += msSince(t0);
  return CircleGrowth(mesh, v.placement(), anchor, centre, diag, options, times, std::move(laidOut)).run();
}

PreparedPlacement preparePlacement(const surface::Mesh& mesh, const Placement& p, const SurfaceAnchor& anchor,
                                   const PlaceOptions& options) {
  return preparePlacement(mesh, validate(p), anchor, options);
}

PlaceResult placePattern(const surface::Mesh& mesh, const ValidPlacement& p,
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

PlaceResult placePattern(const surface::Mesh& mesh, const Placement& p, const SurfaceAnchor& anchor,
                         const PlaceOptions& options) {
  return placePattern(mesh, validate(p), anchor, options);
}

PlaceReport placePatternInPlace(surface::Mesh& mesh, const ValidPlacement& p,
                                const SurfaceAnchor& anchor, const PlaceOptions& options,
                                std::vector<surface::FaceId>* faceSource) {
  const PreparedPlacement prep = preparePlacement(mesh, p, anchor, options);
  trim::CutOptions cutOptions;
  cutOptions.clearance = prep.clearance;
  cutOptions.fitChecked = true;
  trim::cutPatternInPlace(mesh, prep.chart, prep.patternInChart, cutOptions, faceSource);
  return prep.report;
}

PlaceReport placePatternInPlace(surface::Mesh& mesh, const Placement& p, const SurfaceAnchor& anchor,
                                const PlaceOptions& options, std::vector<surface::FaceId>* faceSource) {
  return placePatternInPlace(mesh, validate(p), anchor, options, faceSource);
}

}  // namespace jz::scene

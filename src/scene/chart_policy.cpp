#include "scene/chart_policy.h"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <deque>
#include <cmath>
#include <future>
#include <limits>
#include <map>
#include <mutex>
#include <optional>
#include <sstream>
#include <system_error>

#include "core/error.h"
#include "core/number_text.h"
#include "core/timing.h"
#include "param/arap.h"
#include "param/chart_frame.h"
#include "param/embedding_problem.h"
#include "param/lscm.h"
#include "param/tutte.h"
#include "param/vertex_order.h"
#include "trim/cut_pattern.h"

namespace jz::scene {
namespace {

std::string fmt(double v) { return formatNumber(v, 3); }

// The pattern's loops, indexed once for every chart measured under them.
std::vector<geom2::LoopIndex> loopsOf(const geom2::PolygonSet& set) {
  std::vector<geom2::LoopIndex> loops;
  for (const geom2::Polygon& p : set) {
    loops.emplace_back(p.outer);
    for (const geom2::Loop& h : p.holes) loops.emplace_back(h);
  }
  return loops;
}

struct Candidate {
  param::Chart chart;
  double scale = 0;
  std::string method;
  std::size_t regionFaces = 0;
  param::PatternDistortion distortion;
  std::string problem;  // not an embedding, or the pattern does not fit
  bool embedded = false;  // the chart passed param::embeddingProblem
  bool measured = false;
  int memoSlot = -1;      // a chart of the smaller region: its slot in ChartMemo (derived charts)
};

// Score of an allowed chart: how far the hole's area is from the pattern's (log scale).
double score(const Candidate& c) { return std::abs(std::log(c.distortion.areaRatio)); }

class Chooser {
 public:
  Chooser(const surface::Mesh& mesh, const ChartRequest& r)
      : mesh_(mesh), r_(r), loops_(loopsOf(*r.pattern)), diag_(r.diagonal > 0 ? r.diagonal : mesh.bounds().diagonal()) {}

  // embedded: chart is a similar copy (moved, turned, scaled) of a chart that passed the
  // embedding check, which a similarity keeps; only the fit and the figures are measured.
  Candidate evaluate(param::Chart chart, std::string method, std::size_t regionFaces,
                     bool keepScale = false, double scaleRadius = 0, bool embedded = false) const {
    auto t0 = Clock::now();
    const std::size_t anchorIndex = std::size_t(
        std::find(chart.faces.begin(), chart.faces.end(), r_.anchorFace) - chart.faces.begin());
    Candidate c;
    c.method = std::move(method);
    c.regionFaces = regionFaces;
    param::ChartFrameOptions frame;
    frame.up = r_.up;
    frame.keepScale = keepScale;
    frame.scaleRadius = scaleRadius;
    c.scale = param::normalizeChart(mesh_, chart, param::ChartAnchor{anchorIndex, r_.anchorBary}, frame).scale;
    chartMs += msSince(t0);
    t0 = Clock::now();
    const std::vector<std::pair<int, int>>& border = borderOf(chart);
    if (!embedded) c.problem = param::embeddingProblem(mesh_, chart, diag_, &border);
    c.embedded = c.problem.empty();
    if (c.problem.empty()) c.problem = trim::ChartFit(chart, border).problem(*r_.pattern, r_.clearance);
    if (c.problem.empty()) {
      c.distortion = param::patternDistortion(mesh_, chart, loops_, r_.centre);
      c.measured = true;
    }
    c.chart = std::move(chart);
    checkMs += msSince(t0);
    return c;
  }

  param::Chart lscm(const std::vector<surface::FaceId>& faces) const {
    const auto t0 = Clock::now();
    param::LscmOptions options;
    options.vertexOrder = &orderOf(faces);
    param::Chart chart = param::computeLscm(mesh_, faces, options);
    chartMs += msSince(t0);
    return chart;
  }

  // One elimination order per region, shared by its LSCM and its fold-free chart (charts of
  // the same faces number their vertices alike): computed the first time a solver of the
  // region asks. The fold-free chart may ask on another thread.
  const std::vector<int>& orderOf(const std::vector<surface::FaceId>& faces) const {
    const std::lock_guard<std::mutex> lock(ordersMutex_);
    for (const KnownOrder& k : orders_)
      if (k.faces == faces) return k.order;
    orders_.push_back({faces, param::chartVertexOrder(param::Chart::fromFaces(mesh_, faces))});
    return orders_.back().order;
  }

  // The same chart scaled by f about the anchor (the chart origin): still an embedding, so
  // only the fit (fit: c's chart's, asked at scale f) and the figures over the pattern are
  // measured again, the figures on scratch (c's chart but its local map, uv times f). The
  // candidate has no chart: keptAt gives it c's chart scaled when it is kept.
  Candidate rescaled(const Candidate& c, const trim::ChartFit& fit, double f, const std::string& method,
                     param::Chart& scratch) const {
    const auto t0 = Clock::now();
    Candidate out;
    out.method = method;
    out.regionFaces = c.regionFaces;
    out.scale = c.scale * f;
    out.problem = fit.problem(*r_.pattern, r_.clearance, f);
    if (out.problem.empty()) {
      for (std::size_t i = 0; i < scratch.uv.size(); ++i) scratch.uv[i] = c.chart.uv[i] * f;
      out.distortion = param::patternDistortion(mesh_, scratch, loops_, r_.centre);
      out.measured = true;
    }
    checkMs += msSince(t0);
    return out;
  }
  static void keptAt(Candidate& t, const Candidate& c, double f) {
    t.chart = c.chart;
    for (Vec2& p : t.chart.uv) p *= f;
  }

  // The chart's scale calibrated so that the hole has the pattern's area: where
  // every chart stretches or squeezes the surface under the pattern unevenly, the scale taken
  // at the anchor (or over the pattern's radius) makes the hole too small or too large; the
  // hole's area is a smooth, decreasing function of the chart's scale f (about f^-2), so a
  // few secant steps on log(area ratio) against log f find f with a ratio of 1. Where that
  // reaches too far (a squeezed chart then covers more surface), bisection between the last
  // allowed f and the first not allowed gives the largest hole within the guarantee.
  // Returns the best allowed chart found (closest to the pattern's area), or nothing.
  std::optional<Candidate> calibrated(const Candidate& c) const {
    if (!c.measured || !(c.distortion.areaRatio > 0) || c.distortion.foldedCovered > 0) return std::nullopt;
    const std::string method = c.method + ", calibrated to the pattern's area";
    const auto t0 = Clock::now();
    const trim::ChartFit fit(c.chart, borderOf(c.chart));
    checkMs += msSince(t0);
    param::Chart scratch;  // rescaled's, copied once
    scratch.faces = c.chart.faces;
    scratch.vertices = c.chart.vertices;
    scratch.triangles = c.chart.triangles;
    scratch.uv = c.chart.uv;
    scratch.positions = c.chart.positions;
    std::optional<Candidate> best;
    auto consider = [&](Candidate&& t, double f) {
      if (allowed(t) && (!best || score(t) < score(*best))) {
        keptAt(t, c, f);
        best = std::move(t);
      }
    };
    double lf0 = 0, lr0 = std::log(c.distortion.areaRatio);
    double lf1 = 0.5 * lr0;  // the f^-2 law
    // Bounds of the bracket on log f: allowed below (ratio < 1) / not allowed or ratio > 1.
    double allowedLf = lr0 < 0 && allowed(c) ? 0.0 : std::nan(""), blockedLf = std::nan("");
    for (int step = 0; step < 6; ++step) {
      Candidate t = rescaled(c, fit, std::exp(lf1), method, scratch);
      if (!t.measured) {  // the pattern no longer fits the (smaller) chart: go back halfway
        blockedLf = lf1;
        break;
      }
      const double lr1 = std::log(t.distortion.areaRatio);
      const bool ok = allowed(t);
      if (!ok && lr1 < 0) {  // squeezed this far, the hole reaches past the guarantee
        blockedLf = lf1;
        break;
      }
      if (ok && lr1 < 0) allowedLf = lf1;
      consider(std::move(t), std::exp(lf1));
      if (std::abs(lr1) < std::log(1.02)) break;
      double slope = (lr1 - lr0) / (lf1 - lf0);
      if (!(slope < -0.2) || !std::isfinite(slope)) slope = -2;  // not decreasing: the law
      lf0 = lf1, lr0 = lr1;
      lf1 -= lr1 / slope;
    }
    if (std::isfinite(blockedLf) && std::isfinite(allowedLf)) {
      for (int step = 0; step < 5; ++step) {
        const double mid = 0.5 * (allowedLf + blockedLf);
        Candidate t = rescaled(c, fit, std::exp(mid), method, scratch);
        if (t.measured && allowed(t)) {
          allowedLf = mid;
          consider(std::move(t), std::exp(mid));
        } else {
          blockedLf = mid;
        }
      }
    }
    return best;
  }

  mutable double chartMs = 0, checkMs = 0;

  // The border edges of a chart's triangles: the LSCM and the fold-free chart of one region
  // have the same triangles, and every check of each asks for them (main thread only).
  const std::vector<std::pair<int, int>>& borderOf(const param::Chart& chart) const {
    for (const KnownBorder& k : borders_)
      if (k.triangles == chart.triangles) return k.border;
    borders_.push_back({chart.triangles, chart.borderEdges()});
    return borders_.back().border;
  }

  [[nodiscard]] bool good(const Candidate& c) const {
    const ChartLimits& l = r_.limits;
    return c.measured && c.distortion.areaRatio >= l.goodAreaLow &&
           c.distortion.areaRatio <= l.goodAreaHigh &&
           c.distortion.reach <= l.goodReach * r_.patternRadius;
  }
  [[nodiscard]] bool allowed(const Candidate& c) const {
    return c.measured && guaranteeProblem(c.distortion, r_.patternRadius, r_.limits).empty();
  }

  // A region's fold-free chart (Tutte + ARAP), computed but not evaluated: it reads only the
  // mesh and the faces, so it can be computed on another thread beside the other charts.
  struct FoldFree {
    std::optional<param::Chart> chart;
    std::string error;  // a solver failure
    double ms = 0;
  };
  FoldFree foldFree(const std::vector<surface::FaceId>& faces, const std::atomic<bool>* cancel = nullptr) const {
    FoldFree out;
    const auto t0 = Clock::now();
    try {
      param::TutteOptions tutte;
      tutte.vertexOrder = &orderOf(faces);
      param::Chart chart = param::computeTutte(mesh_, faces, tutte);
      param::ArapOptions options;
      options.cancel = cancel;
      options.vertexOrder = tutte.vertexOrder;
      param::refineArap(mesh_, chart, options);
      out.chart = std::move(chart);
    } catch (const Error& e) {
      out.error = e.what();
    }
    out.ms = msSince(t0);
    return out;
  }

  // The fold-free chart normalized at the anchor; and, since ARAP's chart is in model units on
  // its own (it fits rotations, not similarities), the same chart with ARAP's scale kept, which
  // holds the pattern's area better where the anchor's neighbourhood is squeezed or stretched.
  void tutteArap(FoldFree&& computed, std::size_t faces, const std::string& what, std::vector<Candidate>& out) const {
    chartMs += computed.ms;
    if (!computed.chart) {  // a solver failure: this candidate is out, the others stay
      Candidate failed;
      failed.method = "tutte+arap" + what;
      failed.problem = computed.error;
      out.push_back(std::move(failed));
      return;
    }
    param::Chart chart = std::move(*computed.chart);
    out.push_back(evaluate(chart, "tutte+arap" + what, faces));
    if (good(out.back())) return;
    const bool embedded = out.back().embedded;
    out.push_back(evaluate(std::move(chart), "tutte+arap" + what + ", its own scale", faces, true, 0, embedded));
  }

 private:
  const surface::Mesh& mesh_;
  const ChartRequest& r_;
  std::vector<geom2::LoopIndex> loops_;
  double diag_;
  struct KnownBorder {
    std::vector<std::array<int, 3>> triangles;
    std::vector<std::pair<int, int>> border;
  };
  mutable std::deque<KnownBorder> borders_;  // a deque: references to earlier entries stay valid
  struct KnownOrder {
    std::vector<surface::FaceId> faces;
    std::vector<int> order;
  };
  mutable std::deque<KnownOrder> orders_;
  mutable std::mutex ordersMutex_;
};

}  // namespace

struct ChartMemo::Impl {
  bool grown = false;
  surface::Region small;
  int planar = -1;  // -1: not asked yet
  bool charted = false;
  std::vector<Candidate> candidates;  // the smaller region's, none of them good
  // What the policy derives from those (the same at every growth step): by memoSlot, the
  // chart scaled over the pattern (slots candidates.size() + i) and each one calibrated.
  std::map<int, Candidate> scaled;
  std::map<int, std::optional<Candidate>> calibrated;
  bool isPlanar(const surface::Mesh& mesh) {
    if (planar < 0) planar = surface::regionTopology(mesh, small).isPlanar() ? 1 : 0;
    return planar == 1;
  }
};
ChartMemo::ChartMemo() : impl(std::make_unique<Impl>()) {}
ChartMemo::~ChartMemo() = default;

namespace {

ChartChoice accept(Candidate&& c) {
  ChartChoice out;
  out.ok = true;
  out.chart = std::move(c.chart);
  out.chartScale = c.scale;
  out.method = std::move(c.method);
  out.regionFaces = c.regionFaces;
  out.distortion = c.distortion;
  return out;
}

}  // namespace

double guaranteeExcess(const param::PatternDistortion& d, double patternRadius, const ChartLimits& limits) {
  double e = 0;
  if (!(d.areaRatio > 0)) return std::numeric_limits<double>::infinity();
  if (d.areaRatio < limits.minAreaRatio) e += std::log(limits.minAreaRatio / d.areaRatio);
  if (d.areaRatio > limits.maxAreaRatio) e += std::log(d.areaRatio / limits.maxAreaRatio);
  const double reach = patternRadius > 0 ? d.reach / patternRadius : 0;
  if (reach > limits.maxReach) e += std::log(reach / limits.maxReach);
  if (d.foldedCovered > 0) e += 1;
  return e;
}

param::PatternDistortion measurePattern(const surface::Mesh& mesh, const param::Chart& chart,
                                        const geom2::PolygonSet& pattern, const Vec3& anchor3) {
  return param::patternDistortion(mesh, chart, loopsOf(pattern), anchor3);
}

std::string guaranteeProblem(const param::PatternDistortion& d, double patternRadius,
                             const ChartLimits& limits) {
  const double reach = patternRadius > 0 ? d.reach / patternRadius : 0;
  if (d.areaRatio >= limits.minAreaRatio && d.areaRatio <= limits.maxAreaRatio && reach <= limits.maxReach &&
      d.foldedCovered == 0)
    return {};
  std::ostringstream os;
  os << "the cut would remove " << fmt(d.areaRatio) << " times the pattern's area (allowed "
     << fmt(limits.minAreaRatio) << " to " << fmt(limits.maxAreaRatio) << ") reaching " << fmt(reach)
     << " pattern radii from the anchor (limit " << fmt(limits.maxReach) << ")";
  if (d.foldedCovered > 0) os << " over " << d.foldedCovered << " folded faces";
  return os.str();
}

namespace {

// Each measured chart of tried again with its scale taken over the faces within the pattern's
// radius instead of at the anchor, appended to tried; the smaller region's (memo slots) from
// the memo after the first growth step.
void addScaledOverPattern(const ChartRequest& request, const Chooser& chooser, ChartMemo::Impl& m,
                          std::vector<Candidate>& tried) {
  const int smallSlots = int(m.candidates.size());
  for (std::size_t i = 0, n = tried.size(); i < n; ++i) {
    if (!tried[i].measured) continue;
    const int slot = tried[i].memoSlot;
    if (slot >= 0) {
      if (const auto it = m.scaled.find(slot); it != m.scaled.end()) {
        tried.push_back(it->second);
        continue;
      }
    }
    param::Chart copy = tried[i].chart;
    const std::string method = tried[i].method + ", scaled over the pattern";
    const std::size_t faces = tried[i].regionFaces;
    tried.push_back(chooser.evaluate(std::move(copy), method, faces, false, request.patternRadius, true));
    if (slot >= 0) {
      tried.back().memoSlot = smallSlots + slot;
      m.scaled.emplace(slot, tried.back());
    }
  }
}

// Each chart of tried with its scale calibrated to the pattern's area, appended to tried (the
// memo's slots computed once); returns the index of the calibrated one to prefer: of those in
// the good band the one that distorts the pattern's shape least (smallest spread of the local
// scale), else the one closest to the pattern's area; tried.size() when none is allowed.
std::size_t addCalibrated(const Chooser& chooser, ChartMemo::Impl& m, std::vector<Candidate>& tried) {
  const std::size_t uncalibrated = tried.size();
  for (std::size_t i = 0; i < uncalibrated; ++i) {
    const int slot = tried[i].memoSlot;
    auto it = slot >= 0 ? m.calibrated.find(slot) : m.calibrated.end();
    if (slot >= 0 && it == m.calibrated.end()) it = m.calibrated.emplace(slot, chooser.calibrated(tried[i])).first;
    if (slot >= 0) {
      if (it->second) tried.push_back(*it->second);
    } else if (std::optional<Candidate> c = chooser.calibrated(tried[i])) {
      tried.push_back(std::move(*c));
    }
  }
  auto spread = [](const Candidate& c) { return c.distortion.maxScale / c.distortion.minScale; };
  std::size_t cal = tried.size();
  for (std::size_t i = uncalibrated; i < tried.size(); ++i) {
    const Candidate& c = tried[i];  // allowed, by calibrated()
    if (cal == tried.size()) { cal = i; continue; }
    const bool g = chooser.good(c), gb = chooser.good(tried[cal]);
    if (g != gb ? g : g ? spread(c) < spread(tried[cal]) : score(c) < score(tried[cal])) cal = i;
  }
  return cal;
}

// No chart of tried is allowed: the refusal names the guarantee broken by the best measured
// chart (and how far the given region's own charts are from it, which tells growth whether a
// larger region helps), or the charts' problems when none could be measured.
ChartChoice refusal(const surface::Region& region, const ChartRequest& request, const std::vector<Candidate>& tried) {
  ChartChoice out;
  const Candidate* measured = nullptr;
  for (const Candidate& c : tried)
    if (c.measured && (!measured || score(c) < score(*measured))) measured = &c;
  if (measured) {
    out.problem = guaranteeProblem(measured->distortion, request.patternRadius, request.limits) +
                  " with its best chart (" + measured->method + ")";
    out.distortion = measured->distortion;
    out.measured = true;
    for (const Candidate& c : tried)
      if (c.measured && c.regionFaces == region.faces.size() && c.method.find("smaller region") == std::string::npos)
        out.regionExcess = std::min(out.regionExcess, guaranteeExcess(c.distortion, request.patternRadius, request.limits));
  } else {
    out.problem = tried.front().problem + "; the fold-free chart: " + tried.back().problem;
  }
  return out;
}

ChartChoice chooseAmong(const surface::Mesh& mesh, const surface::Region& region,
                        const ChartRequest& request, const Chooser& chooser) {
  std::vector<Candidate> tried;
  tried.push_back(chooser.evaluate(chooser.lscm(region.faces), "lscm", region.faces.size()));
  if (request.lscmOnly) {
    Candidate& c = tried.front();
    if (!c.problem.empty()) {
      ChartChoice out;
      out.problem = c.problem;
      return out;
    }
    return accept(std::move(c));
  }
  if (chooser.good(tried.back())) return accept(std::move(tried.back()));
  const std::string& first = tried.front().problem;
  const std::string whyNotLscm =
      first.empty() ? "LSCM's chart makes the hole " + fmt(tried.front().distortion.areaRatio) +
                          " times the pattern's area, reaching " +
                          fmt(tried.front().distortion.reach / request.patternRadius) + " pattern radii"
      : first.rfind("its ", 0) == 0 ? "LSCM's " + first.substr(4)
                                    : "with LSCM " + first;
  auto acceptOther = [&](Candidate&& c) {
    ChartChoice out = accept(std::move(c));
    if (out.method != "lscm") out.whyNotLscm = whyNotLscm;
    return out;
  };

  // A smaller region: the pattern's reach plus a margin for the clearance and the chart's
  // stretch, grown like the caller's (same distance), if it is smaller than the given one.
  // It does not depend on the given region: with a memo it is grown and charted once per
  // placement (its charts, not good, are the same at every growth step).
  ChartMemo::Impl local;
  ChartMemo::Impl& m = request.memo ? *request.memo->impl : local;
  if (!m.grown) {
    const double smallRadius = 1.25 * request.patternRadius + 2 * request.clearance;
    m.small = surface::growCircularRegion(mesh, request.anchorFace, request.centre, smallRadius,
                                          request.distance, request.visited);
    surface::fillRegionHoles(mesh, m.small, std::max<std::size_t>(8, m.small.faces.size() / 8),
                             request.visited);
    surface::sortCanonically(mesh, m.small.faces);
    m.grown = true;
  }
  const surface::Region& small = m.small;
  const bool smaller = small.faces.size() < region.faces.size() && m.isPlanar(mesh);
  // The region's own fold-free chart does not depend on the smaller region's charts: while
  // they are computed it is computed beside them (on another thread, another core), and it is
  // taken in the same order as before, so the choice is the same bits; it is dropped when a
  // chart of the smaller region is taken first.
  std::atomic<bool> cancel{false};
  std::future<Chooser::FoldFree> full;
  if (smaller && !m.charted && request.concurrent) {
    try {
      full = std::async(std::launch::async, [&] { return chooser.foldFree(region.faces, &cancel); });
    } catch (const std::system_error&) {  // no thread to be had: computed in turn below
    }
  }
  struct Drop {
    std::atomic<bool>& cancel;
    std::future<Chooser::FoldFree>& full;
    ~Drop() {
      if (!full.valid()) return;
      cancel = true;
      full.wait();
    }
  } drop{cancel, full};
  if (smaller) {
    if (m.charted) {
      tried.insert(tried.end(), m.candidates.begin(), m.candidates.end());
    } else {
      const std::size_t first = tried.size();
      try {
        tried.push_back(chooser.evaluate(chooser.lscm(small.faces),
                                         "lscm, smaller region", small.faces.size()));
        if (chooser.good(tried.back())) return acceptOther(std::move(tried.back()));
      } catch (const Error&) {  // LSCM of the smaller region failed: go on to the fold-free charts
      }
      chooser.tutteArap(chooser.foldFree(small.faces), small.faces.size(), ", smaller region", tried);
      if (chooser.good(tried.back())) return acceptOther(std::move(tried.back()));
      for (std::size_t i = first; i < tried.size(); ++i) tried[i].memoSlot = int(i - first);
      m.candidates.assign(tried.begin() + std::ptrdiff_t(first), tried.end());
      m.charted = true;
    }
  }
  chooser.tutteArap(full.valid() ? full.get() : chooser.foldFree(region.faces), region.faces.size(), "", tried);
  if (chooser.good(tried.back())) return acceptOther(std::move(tried.back()));

  // None in the good band. Each chart again with its scale taken over the faces within the
  // pattern's radius instead of at the anchor (a chart that squeezes or stretches the
  // anchor's neighbourhood otherwise scales the whole pattern by that), then the allowed one
  // closest to the pattern's area (first on ties).
  // The smaller region's derived charts come from the memo after the first growth step.
  addScaledOverPattern(request, chooser, m, tried);
  // The allowed one closest to the pattern's area (first on ties).
  auto closest = [&](std::size_t from, std::size_t to) {
    std::size_t best = tried.size();
    for (std::size_t i = from; i < to; ++i)
      if (chooser.allowed(tried[i]) && (best == tried.size() || score(tried[i]) < score(tried[best]))) best = i;
    return best;
  };
  std::size_t best = closest(0, tried.size());
  if (best < tried.size() && chooser.good(tried[best])) return acceptOther(std::move(tried[best]));
  // Still none in the good band: each chart with its scale calibrated to the pattern's area;
  // of those in the good band the one that distorts the pattern's shape least (smallest
  // spread of the local scale), else the one closest to the pattern's area.
  const std::size_t uncalibrated = tried.size();
  const std::size_t cal = addCalibrated(chooser, m, tried);
  if (cal < tried.size() && (best == uncalibrated || score(tried[cal]) < score(tried[best]))) best = cal;
  if (best < tried.size()) return acceptOther(std::move(tried[best]));
  return refusal(region, request, tried);
}

}  // namespace

ChartChoice chooseChart(const surface::Mesh& mesh, const surface::Region& region,
                        std::size_t anchorIndex, const ChartRequest& request) {
  JZ_ASSERT(anchorIndex < region.faces.size() && region.faces[anchorIndex] == request.anchorFace,
            "chooseChart: anchorIndex does not name the anchor face");
  const Chooser chooser(mesh, request);
  ChartChoice out = chooseAmong(mesh, region, request, chooser);
  out.chartMs = chooser.chartMs;
  out.checkMs = chooser.checkMs;
  return out;
}

}  // namespace jz::scene

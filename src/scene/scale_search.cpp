#include "scene/scale_search.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "core/error.h"
#include "core/number_text.h"
#include "trim/cut_pattern.h"

namespace jz::scene {
namespace {

bool fitsAt(const surface::Mesh& mesh, Placement p, double scale, const SurfaceAnchor& anchor,
            const PlaceOptions& options) {
  p.scale = scale;
  try {
    const PreparedPlacement prep = preparePlacement(mesh, p, anchor, options);
    trim::CutOptions co;
    co.clearance = prep.clearance;
    co.fitChecked = true;
    trim::planCut(mesh, prep.chart, prep.patternInChart, co);
    return true;
  } catch (const Error& e) {
    if (e.code() == ErrorCode::Internal) throw;
    return false;
  }
}

// Rounded down to three significant digits: the printed scale is one that was found to fit
// or lies just below it.
std::string roundedDown(double v) {
  const double e = std::pow(10.0, std::floor(std::log10(v)) - 2);
  return formatNumber(std::floor(v / e) * e, 3);
}

std::string plain(double v) { return formatNumber(v, 3); }

}  // namespace

ScaleSearch largestFittingScale(const surface::Mesh& mesh, const Placement& p, const SurfaceAnchor& anchor,
                                const PlaceOptions& options, int maxHalvings, int refineSteps) {
  PlaceOptions po = options;
  po.visited = nullptr;  // the trials are not what the placement read
  po.times = nullptr;
  ScaleSearch s;
  double failed = p.scale, fit = 0;
  for (int i = 0; i < maxHalvings; ++i) {
    const double scale = failed * 0.5;
    s.smallestTried = scale;
    ++s.trials;
    if (fitsAt(mesh, p, scale, anchor, po)) {
      fit = scale;
      break;
    }
    failed = scale;
  }
  if (!(fit > 0)) return s;
  for (int i = 0; i < refineSteps; ++i) {
    const double mid = 0.5 * (fit + failed);
    ++s.trials;
    (fitsAt(mesh, p, mid, anchor, po) ? fit : failed) = mid;
  }
  s.fits = fit;
  return s;
}

std::string scaleAdvice(const ScaleSearch& s, double scale) {
  if (s.fits)
    return "the largest scale that fits at this anchor is about " + roundedDown(*s.fits) + " (now " + plain(scale) +
           ")";
  return "no scale down to " + plain(s.smallestTried) + " fits at this anchor (now " + plain(scale) +
         "): move the anchor";
}

std::string withScaleAdvice(const std::string& message, const std::string& advice) {
  const std::size_t at = std::min(message.find(": "), message.find("; "));
  if (at == std::string::npos) return message + "; " + advice;
  return message.substr(0, at + 2) + advice + "; " + message.substr(at + 2);
}

}  // namespace jz::scene

#include "scene/validate.h"

#include <cmath>

#include "core/error.h"
#include "pattern/pattern_registry.h"
#include "pattern/svg_pattern.h"

namespace jz::scene {
namespace {

[[noreturn]] void fail(const std::string& key, const std::string& what) {
  ErrorContext where;
  where.key = key;
  throw Error(ErrorCode::InvalidArgument, what, std::move(where));
}

std::string got(double v) { return ", got " + pattern::formatNumber(v); }

bool finite(const Vec3& v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); }
bool finite(const Vec2& v) { return std::isfinite(v.x) && std::isfinite(v.y); }

void checkMirror(const MirrorSpec& m) {
  switch (m.plane) {
    case MirrorPlaneKind::Auto: return;
    case MirrorPlaneKind::Principal:
      if (m.axis != 0 && m.axis != 1 && m.axis != 2)
        fail("mirror.axis", "must be 0, 1 or 2 (0 = the axis of largest spread)");
      return;
    case MirrorPlaneKind::Given:
      if (!finite(m.point)) fail("mirror.point", "must be finite");
      if (!finite(m.normal)) fail("mirror.normal", "must be finite");
      if (!(glm::length(m.normal) > 0)) fail("mirror.normal", "must not be zero");
      return;
  }
  fail("mirror.plane", "must be \"auto\", \"principal\" or \"given\"");
}

// A drawn curve: at least minPoints, each a valid anchor, all pixels or all surface points.
void checkCurve(const std::vector<Anchor>& curve, const std::string& key, std::size_t minPoints) {
  if (curve.size() < minPoints)
    fail(key, "must be an array of at least " + std::to_string(minPoints) +
                  " points ([x, y] pixels or {\"face\", \"barycentric\"} surface points)");
  for (std::size_t i = 0; i < curve.size(); ++i) {
    const std::string ip = key + "[" + std::to_string(i) + "]";
    try {
      validate(curve[i]);
    } catch (Error& e) {
      e.under(ip);
      throw;
    }
    if (!curve[i].pixel && !curve[i].surface) fail(ip, "is neither a pixel nor a surface point");
    if (curve[i].pixel.has_value() != curve.front().pixel.has_value())
      fail(ip, "mixes pixels and surface points: give every point of a curve the same way");
  }
}

// A drawn region given by its samples alone, already on the model: a mirror partner's, whose
// reflected samples carry the curve while its pixel points, having no partner on screen, are
// dropped (scene/mirror.h). A file never holds samples, so it must give the points.
bool resolvedOnly(const RegionSpec& r, std::size_t minPoints) {
  const auto& points = r.mode == RegionMode::Strip ? r.curve : r.boundary;
  return points.empty() && r.samples.size() >= minPoints;
}

void checkRegion(const Placement& p, const pattern::PatternInfo& info) {
  const RegionSpec& r = p.region;
  if (r.camera) {
    if (r.mode == RegionMode::Circle)
      fail("region.camera", "only goes with \"mode\": \"strip\" or \"boundary\" (the camera of their pixels)");
    try {
      validate(*r.camera);
    } catch (Error& e) {
      e.under("region");
      throw;
    }
  }
  switch (r.mode) {
    case RegionMode::Circle:
      if (!(r.k >= 1.0 && r.k <= 10.0)) fail("region.k", "must be in [1, 10]" + got(r.k));
      break;
    case RegionMode::Strip:
      if (!info.followsCurve())
        fail("region.mode", "pattern '" + p.pattern +
                                "' does not follow a curve (region mode strip is for " +
                                pattern::patternList([](const pattern::PatternInfo& i) { return i.followsCurve(); }) +
                                "); use mode circle, or boundary to place it inside a drawn region");
      if (!(r.width > 0) || !std::isfinite(r.width)) fail("region.width", "must be > 0" + got(r.width));
      if (!resolvedOnly(r, 2)) checkCurve(r.curve, "region.curve", 2);
      if (!p.points.empty()) fail("points", "does not go with region mode strip: the curve is the central line");
      break;
    case RegionMode::Boundary:
      if (r.distance != RegionDistance::ModeDefault)
        fail("region.distance", "does not go with mode boundary (the boundary decides the region)");
      if (!resolvedOnly(r, 3)) checkCurve(r.boundary, "region.boundary", 3);
      if (!p.points.empty()) fail("points", "does not go with region mode boundary: the boundary is the region");
      break;
  }
}

void checkInView(const std::optional<PixelAnchor>& px, const Camera& c, const std::string& key) {
  if (px && (px->x < 0 || px->y < 0 || px->x >= c.width || px->y >= c.height))
    fail(key, "lies outside the camera's " + std::to_string(c.width) + "x" + std::to_string(c.height) + " viewport");
}

void checkPixels(const Placement& p, const Camera& scene) {
  const RegionSpec& r = p.region;
  // A drawn region's pixels, its seed's included, are its own camera's (RegionSpec::camera).
  const Camera& c = r.camera ? *r.camera : scene;
  // A strip's anchor defaults to its curve's first point, which is checked as that.
  const bool anchorFromCurve = r.mode == RegionMode::Strip && !r.curve.empty() && p.anchor == r.curve.front();
  if (!anchorFromCurve) checkInView(p.anchor.pixel, c, "anchor.pixel");
  if (r.mode == RegionMode::Strip)
    for (std::size_t k = 0; k < r.curve.size(); ++k)
      checkInView(r.curve[k].pixel, c, "region.curve[" + std::to_string(k) + "]");
  if (r.mode == RegionMode::Boundary)
    for (std::size_t k = 0; k < r.boundary.size(); ++k)
      checkInView(r.boundary[k].pixel, c, "region.boundary[" + std::to_string(k) + "]");
}

}  // namespace

void validate(const Anchor& a) {
  if (a.pixel && a.surface) fail("", "needs either \"pixel\": [x, y] or \"face\" with \"barycentric\"");
  if (a.pixel && !(std::isfinite(a.pixel->x) && std::isfinite(a.pixel->y))) fail("pixel", "must be finite");
  if (a.surface) {
    if (a.surface->face < 0) fail("face", "must be a face index >= 0");
    const Vec3 b = a.surface->bary;
    if (!(b.x >= 0 && b.y >= 0 && b.z >= 0) || !(std::abs(b.x + b.y + b.z - 1) <= 1e-6))
      fail("barycentric", "must be three weights >= 0 that sum to 1");
  }
}

void validateScale(double scale) {
  if (!(scale > 0)) throw Error(ErrorCode::InvalidArgument, "must be > 0" + got(scale));
  if (!std::isfinite(scale)) throw Error(ErrorCode::InvalidArgument, "must be finite");
}

void validateParam(const pattern::PatternInfo& info, const std::string& name, double value) {
  // A count given as 7.5 is a mistake, not a request for 8.
  const pattern::ParamSpec* spec = pattern::findParam(info, name);
  if (spec && spec->integer && std::isfinite(value) && value != std::floor(value))
    throw Error(ErrorCode::InvalidArgument, "must be a whole number (parameter '" + name + "' is a count), got " +
                                                pattern::formatNumber(value));
  pattern::checkParam(info, name, value);
}

ValidPlacement validate(const Placement& p, const Camera* camera) {
  ValidPlacement v;
  try {
    v.info_ = &pattern::patternInfo(p.pattern);
  } catch (Error& e) {
    e.atKey("pattern");
    throw;
  }
  for (const auto& [name, value] : p.params) {
    try {
      validateParam(*v.info_, name, value);
    } catch (Error& e) {
      e.atKey("params." + name);
      throw;
    }
  }
  v.params_ = pattern::resolveParams(*v.info_, p.params);  // checked above: does not throw
  const bool svg = p.pattern == pattern::kSvgPatternId;
  if (!svg && (!p.svg.empty() || p.svgDesign)) fail("svg", "only goes with \"pattern\": \"svg\"");
  if (svg && p.svg.empty() && !p.svgDesign) fail("svg", "is required for \"pattern\": \"svg\": the design file");
  if (p.mirror) checkMirror(*p.mirror);
  for (std::size_t i = 0; i < p.points.size(); ++i)
    if (!finite(p.points[i])) fail("points[" + std::to_string(i) + "]", "must be finite");
  try {
    validate(p.anchor);
  } catch (Error& e) {
    e.under("anchor");
    throw;
  }
  try {
    validateScale(p.scale);
  } catch (Error& e) {
    e.atKey("scale");
    throw;
  }
  if (!std::isfinite(p.rotationDeg)) fail("rotation_deg", "must be finite");
  checkRegion(p, *v.info_);
  if (camera) checkPixels(p, *camera);
  v.placement_ = p;
  const RegionDistance d = p.region.distance;
  v.distance_ = d == RegionDistance::Geodesic || (d == RegionDistance::ModeDefault && p.region.mode == RegionMode::Strip)
                    ? surface::RegionDistance::Geodesic
                    : surface::RegionDistance::Euclidean;
  return v;
}

void validate(const Camera& c) {
  for (const auto& [k, v] : {std::pair{"camera.width", c.width}, std::pair{"camera.height", c.height}})
    if (v < 16 || v > 16384) fail(k, "must be a whole number of pixels in [16, 16384]");
  if (!finite(c.eye)) fail("camera.eye", "must be finite");
  if (!finite(c.target)) fail("camera.target", "must be finite");
  if (!finite(c.up)) fail("camera.up", "must be finite");
  if (!(c.fovYDeg > 1 && c.fovYDeg < 170)) fail("camera.fov_deg", "must be in (1, 170)");
  if (!(c.nearPlane > 0 && c.farPlane > c.nearPlane) || !std::isfinite(c.farPlane))
    fail("camera.near", "must be > 0 and less than camera.far");
  if (glm::length(c.eye - c.target) <= 0) fail("camera.eye", "must differ from camera.target");
  if (glm::length(glm::cross(c.target - c.eye, c.up)) <= 1e-12 * glm::length(c.target - c.eye))
    fail("camera.up", "must not be parallel to the view direction");
}

void validate(const Scene& s) {
  validate(s.camera);
  for (std::size_t i = 0; i < s.placements.size(); ++i) {
    try {
      (void)validate(s.placements[i], &s.camera);
    } catch (Error& e) {
      e.atPlacement({i, false, {}});
      throw;
    }
  }
}

}  // namespace jz::scene

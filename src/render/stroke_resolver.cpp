#include "render/stroke_resolver.h"

#include <cmath>
#include <optional>
#include <sstream>

#include "core/error.h"
#include "pattern/spline.h"
#include "render/reverse_projection.h"
#include "scene/curve_resolution.h"
#include "surface/triangle_geometry.h"

namespace jz::render {
namespace {

std::string px(const Vec2& p) {
  std::ostringstream os;
  os << "(" << p.x << ", " << p.y << ")";
  return os.str();
}

bool segmentsCross(const Vec2& a, const Vec2& b, const Vec2& c, const Vec2& d) {
  const double d1 = cross2(b - a, c - a), d2 = cross2(b - a, d - a);
  const double d3 = cross2(d - c, a - c), d4 = cross2(d - c, b - c);
  return ((d1 > 0) != (d2 > 0)) && ((d3 > 0) != (d4 > 0)) && d1 != 0 && d2 != 0 && d3 != 0 && d4 != 0;
}

std::vector<Vec3> resolveOne(const Frame& frame, const Camera& cam, const surface::Mesh& base,
                             const std::vector<scene::Anchor>& pts, bool closed) {
  const std::size_t n = pts.size();
  std::vector<Vec2> ctrl;
  for (const auto& a : pts) ctrl.push_back({a.pixel->x, a.pixel->y});
  for (std::size_t i = 0; i < n; ++i) {
    const std::size_t j = (i + 1) % n;
    if (j == 0 && !closed) break;
    if (glm::length(ctrl[i] - ctrl[j]) < 0.5)
      throw Error(ErrorCode::InvalidArgument, "points " + std::to_string(i) + " and " +
                                                  std::to_string(j) + " coincide");
  }
  // The spline through the pixels (closed: padded periodically, then its middle part used).
  std::vector<Vec2> y = ctrl;
  std::size_t first = 0;
  if (closed) {
    const std::size_t pad = std::min<std::size_t>(3, n);
    y.clear();
    for (std::size_t i = 0; i < pad; ++i) y.push_back(ctrl[(n - pad + i) % n]);
    first = pad;
    for (std::size_t i = 0; i <= n + pad; ++i) y.push_back(ctrl[i % n]);
  }
  const pattern::NaturalSpline2 spline(y);
  std::vector<double> knot(y.size(), 0);
  for (std::size_t i = 1; i < y.size(); ++i) knot[i] = knot[i - 1] + glm::length(y[i] - y[i - 1]);
  struct Sample {
    Vec2 pixel;
    Vec3 world;
    std::size_t segment;
  };
  std::vector<Sample> samples;
  const std::size_t segments = closed ? n : n - 1;
  const double tanHalf = std::tan(glm::radians(cam.fovYDeg) / 2);
  for (std::size_t s = 0; s < segments; ++s) {
    const double u0 = knot[first + s], u1 = knot[first + s + 1];
    const int k = std::max(1, int(std::ceil((u1 - u0) / 0.5)));
    const bool last = !closed && s + 1 == segments;
    for (int j = 0; j < k + (last ? 1 : 0); ++j) {
      const Vec2 p = spline.at(u0 + (u1 - u0) * j / k);
      const int col = int(std::floor(p.x)), row = int(std::floor(p.y));
      const auto pick = pickPixel(frame, cam, col, row);
      if (!pick)
        throw Error(ErrorCode::PixelOnBackground,
                    "the stroke leaves the model between points " + std::to_string(s) + " and " +
                        std::to_string((s + 1) % n) + " (pixel " + px(p) + " is on the background)");
      // The sample's own ray meets the triangle under it (sub-pixel position).
      const auto tri = base.facePositions(surface::FaceId(pick->triangle));
      const Ray ray = cam.rayThroughPixel(p.x - 0.5, p.y - 0.5);
      const Vec3 nrm = glm::cross(tri[1] - tri[0], tri[2] - tri[0]);
      Vec3 w = pick->world;
      const double den = glm::dot(nrm, ray.direction);
      if (std::abs(den) > 1e-12 * glm::length(nrm)) {
        const double t = glm::dot(nrm, tri[0] - ray.origin) / den;
        if (t > 0) w = surface::closestPointOnTriangle(ray.origin + t * ray.direction, tri[0], tri[1], tri[2]);
      }
      if (!samples.empty()) {
        // Silhouette: neighbouring samples half a pixel apart on screen may be far apart in
        // 3D only where the surface is steep (at 89 degrees from the view, 64 footprints);
        // a jump beyond that is another part of the model.
        const double dist = glm::dot(w - cam.eye, cam.forward());
        const double footprint = 2 * dist * tanHalf / cam.height * glm::length(p - samples.back().pixel);
        const double jump = glm::length(w - samples.back().world);
        if (jump > 64 * footprint + 1e-9)
          throw Error(ErrorCode::InvalidArgument,
                      "the stroke jumps across a silhouette between points " + std::to_string(s) +
                          " and " + std::to_string((s + 1) % n) + " (at pixel " + px(p) +
                          " the surface point moves by " + std::to_string(jump) + " in depth)");
      }
      samples.push_back({p, w, s});
    }
  }
  if (closed) {
    // A boundary that crosses itself on screen crosses itself on the surface.
    const std::size_t m = samples.size();
    for (std::size_t a = 0; a < m; ++a)
      for (std::size_t b = a + 2; b < m; ++b) {
        if (a == 0 && b == m - 1) continue;
        if (segmentsCross(samples[a].pixel, samples[(a + 1) % m].pixel, samples[b].pixel, samples[(b + 1) % m].pixel))
          throw Error(ErrorCode::InvalidArgument,
                      "the boundary crosses itself near pixel " + px(samples[b].pixel) +
                          " (between points " + std::to_string(samples[a].segment) + " and " +
                          std::to_string((samples[a].segment + 1) % n) + ", and points " +
                          std::to_string(samples[b].segment) + " and " +
                          std::to_string((samples[b].segment + 1) % n) + ")");
      }
  }
  std::vector<Vec3> out;
  out.reserve(samples.size());
  for (const auto& s : samples) out.push_back(s.world);
  return out;
}

}  // namespace

void resolveStrokes(MeshRenderer* renderer, const surface::Mesh& base, scene::Scene& s,
                    std::vector<std::string>* errors) {
  scene::resolveSurfaceCurves(base, s, errors);
  if (!scene::hasPixelCurves(s)) return;
  JZ_ASSERT(renderer != nullptr, "pixel strokes need the renderer");
  RenderOptions opt;
  opt.parts.color = false;
  std::optional<Frame> sceneFrame;  // at the scene camera, once, if a stroke uses it
  scene::resolveCurves(s, true, errors, [&](const scene::RegionSpec& r, const std::vector<scene::Anchor>& pts,
                                            bool closed) {
    // A stroke drawn at its own camera (RegionSpec::camera) is read back at that camera.
    std::optional<Frame> ownFrame;
    if (r.camera) ownFrame = renderer->render(*r.camera, opt);
    else if (!sceneFrame) sceneFrame = renderer->render(s.camera, opt);
    const Frame& frame = r.camera ? *ownFrame : *sceneFrame;
    const Camera& cam = r.camera ? *r.camera : s.camera;
    return resolveOne(frame, cam, base, pts, closed);
  });
}

}  // namespace jz::render

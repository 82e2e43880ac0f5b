#include "scene/curve_resolution.h"

#include "core/error.h"
#include "surface/surface_curve.h"

namespace jz::scene {

bool hasPixelCurves(const Scene& s) {
  for (const auto& p : s.placements) {
    if (!p.region.curve.empty() && p.region.curve.front().pixel) return true;
    if (!p.region.boundary.empty() && p.region.boundary.front().pixel) return true;
  }
  return false;
}

void resolveCurves(Scene& s, bool pixels, std::vector<std::string>* errors,
                   const std::function<std::vector<Vec3>(const RegionSpec& region,
                                                         const std::vector<Anchor>& points, bool closed)>& resolve) {
  if (errors) errors->resize(s.placements.size());
  for (std::size_t i = 0; i < s.placements.size(); ++i) {
    RegionSpec& r = s.placements[i].region;
    const bool strip = r.mode == RegionMode::Strip;
    const std::vector<Anchor>& pts = strip ? r.curve : r.boundary;
    if (r.mode == RegionMode::Circle || pts.empty() || pts.front().pixel.has_value() != pixels) continue;
    const std::string key = strip ? "region.curve" : "region.boundary";
    try {
      r.samples = resolve(r, pts, !strip);
    } catch (Error& e) {
      if (!errors || !e.isUserError()) {
        e.atPlacement({i, false, {}});
        e.atKey(key);
        throw;
      }
      if ((*errors)[i].empty()) (*errors)[i] = key + ": " + e.what();
    }
  }
}

void resolveSurfaceCurves(const surface::Mesh& base, Scene& s, std::vector<std::string>* errors) {
  resolveCurves(s, false, errors, [&](const RegionSpec&, const std::vector<Anchor>& pts, bool closed) {
    std::vector<surface::SurfacePoint> controls;
    for (const auto& a : pts) {
      JZ_ASSERT(a.surface.has_value(), "curve point without a surface point");
      controls.push_back({a.surface->face, a.surface->bary, Vec3(0)});
    }
    return surface::curvePositions(surface::sampleSurfaceCurve(base, controls, closed));
  });
}

}  // namespace jz::scene

#include "cli/stroke_overlay.h"

#include <cmath>
#include <optional>

namespace jz::cli {
namespace {

void plot(render::Frame& f, int col, int row, const std::uint8_t rgb[3]) {
  if (!f.contains(col, row)) return;
  std::uint8_t* p = &f.rgba[4 * f.index(col, row)];
  p[0] = rgb[0], p[1] = rgb[1], p[2] = rgb[2], p[3] = 255;
}

// Screen position (pixel centres at integers) of a world point in front of the eye.
std::optional<Vec2> onScreen(const Camera& c, const Vec3& w) {
  if (glm::dot(w - c.eye, c.forward()) <= 0) return std::nullopt;
  const Vec3 s = c.project(w);
  if (!std::isfinite(s.x) || !std::isfinite(s.y)) return std::nullopt;
  return Vec2(s.x, s.y);
}

void line(render::Frame& f, Vec2 a, Vec2 b, const std::uint8_t rgb[3]) {
  const double len = glm::length(b - a);
  if (!(len < 1e5)) return;  // far off screen: not worth the steps
  const int n = std::max(1, int(std::ceil(2 * len)));
  for (int i = 0; i <= n; ++i) {
    const Vec2 p = a + (b - a) * (double(i) / n);
    const int c = int(std::lround(p.x)), r = int(std::lround(p.y));
    for (int dy = 0; dy < 2; ++dy)
      for (int dx = 0; dx < 2; ++dx) plot(f, c + dx, r + dy, rgb);
  }
}

void polyline(render::Frame& f, const Camera& cam, const std::vector<Vec3>& pts, bool closed) {
  const std::size_t n = pts.size();
  for (std::size_t i = 0; i + 1 < n + (closed ? 1 : 0); ++i) {
    const auto a = onScreen(cam, pts[i]), b = onScreen(cam, pts[(i + 1) % n]);
    if (a && b) line(f, *a, *b, kStrokeColour);
  }
}

}  // namespace

StrokeMarks strokeMarks(const scene::ExpandedScene& x, const surface::Mesh& base) {
  StrokeMarks m;
  for (std::size_t i = 0; i < x.scene.placements.size(); ++i) {
    const scene::RegionSpec& r = x.scene.placements[i].region;
    if (r.mode == scene::RegionMode::Strip && r.samples.size() >= 2) m.curves.push_back(r.samples);
    if (r.mode == scene::RegionMode::Boundary && r.samples.size() >= 3) m.loops.push_back(r.samples);
    if (i < x.anchors.size()) {
      const scene::SurfaceAnchor& a = x.anchors[i];
      if (a.face >= 0 && std::size_t(a.face) < base.faceCount()) m.anchors.push_back(base.pointAt(a.face, a.bary));
    }
  }
  return m;
}

void drawStrokeMarks(render::Frame& frame, const Camera& camera, const StrokeMarks& marks) {
  for (const auto& c : marks.curves) polyline(frame, camera, c, false);
  for (const auto& l : marks.loops) polyline(frame, camera, l, true);
  for (const Vec3& a : marks.anchors) {
    const auto s = onScreen(camera, a);
    if (!s) continue;
    for (int k = 0; k < 48; ++k) {  // a ring, 2 pixels thick
      const double t = 2 * 3.14159265358979323846 * k / 48;
      for (double radius : {4.5, 5.5}) {
        const int c = int(std::lround(s->x + radius * std::cos(t))), r = int(std::lround(s->y + radius * std::sin(t)));
        plot(frame, c, r, kAnchorColour);
      }
    }
  }
}

}  // namespace jz::cli

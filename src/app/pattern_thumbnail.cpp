#include "app/pattern_thumbnail.h"

#include <algorithm>

#include "core/error.h"
#include "geom2/cdt.h"
#include "pattern/pattern_registry.h"

namespace jz::app {

std::vector<PatternThumbnail> makePatternThumbnails() {
  std::vector<PatternThumbnail> out;
  for (const auto& info : pattern::allPatterns()) {
    PatternThumbnail t;
    t.id = info.id;
    t.title = info.title;
    try {
      const geom2::PolygonSet set = pattern::buildPattern(info.id, {});
      t.unitRadius = std::max(geom2::radiusAboutOrigin(set), 1e-9);
      const geom2::Box2 box = geom2::bounds(set);
      const Vec2 size = box.hi - box.lo;
      const double s = 0.9 / std::max(size.x, size.y);
      const Vec2 mid = 0.5 * (box.lo + box.hi);
      auto map = [&](const Vec2& p) { return Vec2(0.5 + (p.x - mid.x) * s, 0.5 - (p.y - mid.y) * s); };
      geom2::CdtInput in;
      auto add = [&](const geom2::Loop& loop) {
        const int first = int(in.points.size());
        std::vector<Vec2> outline;
        for (const Vec2& p : loop) {
          in.points.push_back(p);
          outline.push_back(map(p));
        }
        t.outlines.push_back(std::move(outline));
        for (int i = 0; i < int(loop.size()); ++i) {
          in.constraints.push_back({first + i, first + (i + 1) % int(loop.size())});
          in.tags.push_back(1u);
        }
      };
      for (const auto& poly : set) {
        add(poly.outer);
        for (const auto& h : poly.holes) add(h);
      }
      const geom2::CdtResult cdt = geom2::constrainedDelaunay(in);
      for (std::size_t i = 0; i < cdt.triangles.size(); ++i)
        if (cdt.parity[i] & 1u)
          for (int k = 0; k < 3; ++k) t.triangles.push_back(map(cdt.vertices[cdt.triangles[i][k]]));
    } catch (const Error& e) {
      t.error = e.what();
    }
    out.push_back(std::move(t));
  }
  return out;
}

}  // namespace jz::app

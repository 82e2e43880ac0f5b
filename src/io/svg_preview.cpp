#include "io/svg_preview.h"

#include <algorithm>
#include <cmath>

#include "io/svg.h"

namespace jz::io {

std::string svgPatternPreview(const pattern::SvgPatternResult& r, const std::string& title) {
  geom2::Box2 b = geom2::bounds(r.polygons);
  b.extend(Vec2(0));  // the anchor stays in view
  const double extent = std::max({b.hi.x - b.lo.x, b.hi.y - b.lo.y, 1e-9});
  const double ppu = 480.0 / extent;  // the larger side 480 px, as the gallery's cells
  const double margin = 40, top = 36, bottom = 56;
  const double w = (b.hi.x - b.lo.x) * ppu + 2 * margin;
  const double h = (b.hi.y - b.lo.y) * ppu + 2 * margin + top + bottom;
  SvgDocument doc(w, h);
  doc.addRect(0, 0, w, h, "#ffffff");
  doc.addRect(margin / 2, top + margin / 2, w - margin, h - top - bottom - margin, doc.style().paper);
  SvgDocument::Frame f;
  f.scale = ppu;
  f.origin = {margin - b.lo.x * ppu, top + margin + b.hi.y * ppu};
  doc.addPolygonSet(r.polygons, f);
  // The anchor: a small cross at the origin.
  const double c = 6 / ppu;
  doc.addGuides({{Vec2(-c, 0), Vec2(c, 0)}, {Vec2(0, -c), Vec2(0, c)}}, f, "#1a4fd6");
  if (r.check.narrowestBridge) {
    // Back from SVG units (where the report's points are) to pattern units.
    const Vec2 m = 0.5 * (r.check.narrowestBridge->p + r.check.narrowestBridge->q);
    const Vec2 q{(m.x - r.svgCentre.x) * r.unitsPerSvgUnit, (r.svgCentre.y - m.y) * r.unitsPerSvgUnit};
    geom2::Loop ring;
    const double rad = 10 / ppu;
    for (int i = 0; i <= 32; ++i) ring.push_back(q + rad * Vec2(std::cos(2 * kPi * i / 32), std::sin(2 * kPi * i / 32)));
    doc.addGuides({ring}, f, "#1a4fd6");
  }
  doc.addText(w / 2, 24, title, 15, "middle", true);
  doc.addText(w / 2, h - 32, std::to_string(geom2::loopCount(r.polygons)) + " loops, area " +
                                 pattern::formatNumber(geom2::area(r.polygons)) + " (pattern units)", 12);
  doc.addText(w / 2, h - 14, r.check.summary(), 12);
  return doc.str();
}

}  // namespace jz::io

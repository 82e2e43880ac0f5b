// The SVG path-data, transform and number-list grammars (pattern/svg_design.h) from arbitrary
// bytes: the first byte picks the grammar. Each either parses or throws a user-class
// jz::Error; a parsed path keeps its pen continuous (every segment starts where the previous
// one ended) and its arcs have non-negative radii; whatever parsed is then sampled into the
// design region at a tolerance relative to its size (the sampling must not blow up either).
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <string_view>

#include "core/error.h"
#include "pattern/svg_design.h"
#include "pattern/svg_pattern.h"

using namespace jz;

namespace {

bool same(const Vec2& a, const Vec2& b) {
  // NaN never equals itself: a non-finite point fails here unless both are the same bits.
  return (a.x == b.x || (std::isnan(a.x) && std::isnan(b.x))) && (a.y == b.y || (std::isnan(a.y) && std::isnan(b.y)));
}

void checkPath(const std::vector<pattern::Subpath>& subpaths) {
  for (const auto& sp : subpaths) {
    Vec2 pen = sp.start;
    for (const auto& s : sp.segments) {
      if (!same(s.p0, pen)) std::abort();
      if (s.kind == pattern::PathSegment::Kind::Arc && (s.radii.x < 0 || s.radii.y < 0)) std::abort();
      pen = s.p3;
    }
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size == 0) return 0;
  const std::string_view text(reinterpret_cast<const char*>(data) + 1, size - 1);
  try {
    pattern::SvgDesign design;
    design.source = "fuzz.svg";
    pattern::SvgShape shape;
    shape.element = "path";
    shape.line = 1;
    shape.fillRule = (data[0] & 0x80) ? pattern::FillRule::EvenOdd : pattern::FillRule::NonZero;
    switch (data[0] % 3) {
      case 0: {
        shape.subpaths = pattern::parsePathData(text, "fuzz.svg:1");
        checkPath(shape.subpaths);
        for (auto& sp : shape.subpaths) sp.closed = true;
        break;
      }
      case 1: {
        shape.transform = pattern::parseTransform(text, "fuzz.svg:1");
        // A unit square through the transform.
        shape.subpaths = pattern::parsePathData("M0 0H1V1H0Z", "square");
        break;
      }
      case 2: {
        const std::vector<double> v = pattern::parseNumberList(text, "fuzz.svg:1");
        (void)v;
        return 0;
      }
    }
    design.shapes.push_back(shape);
    std::vector<std::string> notes;
    // 1e-3 of the extent, like the pattern's coarse pass.
    double extent = 0;
    for (const auto& sp : shape.subpaths) {
      extent = std::max({extent, std::abs(sp.start.x), std::abs(sp.start.y)});
      for (const auto& s : sp.segments)
        for (const Vec2& p : {s.p1, s.p2, s.p3}) extent = std::max({extent, std::abs(p.x), std::abs(p.y)});
    }
    if (!(extent > 0) || !std::isfinite(extent)) return 0;
    const geom2::PolygonSet region = pattern::designRegion(design, 1e-3 * extent, &notes);
    (void)region;
  } catch (const Error& e) {
    if (!e.isUserError()) std::abort();
  }
  return 0;
}

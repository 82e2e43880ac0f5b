#include "pattern/svg_pattern.h"

#include <algorithm>
#include <cmath>

#include "core/error.h"
#include "core/log.h"
#include "geom2/boolean.h"
#include "geom2/predicates.h"
#include "pattern/common_params.h"

namespace jz::pattern {
namespace {

// Points of one segment after its start, within tol (the segment's own units) of the curve.
// Chord error of n uniform steps is at most max|B''| / (8 n^2) for a Bézier and
// r dθ² / 8 for an arc of largest radius r.
// A step count from an estimate in doubles, clamped to [lo, 100000] before it becomes an int:
// a huge or infinite estimate (an arc of radius 5e30, found by fuzz_svg_path) must not overflow
// the conversion, and NaN gives lo (a NaN lo gives 1: std::max(NaN, 1.0) is NaN, which reached
// the conversion from an arc whose angles were NaN, fuzz_svg_path).
int stepCount(double estimate, double lo = 1) {
  const double l = lo >= 1 ? std::min(lo, 100000.0) : 1.0;
  const double n = std::ceil(estimate);
  return int(n >= l ? std::min(n, 100000.0) : l);
}

void sampleSegment(const PathSegment& s, double tol, std::vector<Vec2>& out) {
  using K = PathSegment::Kind;
  auto steps = [&](double secondDerivativeBound) {
    return stepCount(std::sqrt(secondDerivativeBound / (8 * tol)));
  };
  switch (s.kind) {
    case K::Line:
      out.push_back(s.p3);
      return;
    case K::Quad: {
      const int n = steps(2 * glm::length(s.p0 - 2.0 * s.p1 + s.p3));
      for (int i = 1; i <= n; ++i) {
        const double t = double(i) / n, u = 1 - t;
        out.push_back(i == n ? s.p3 : u * u * s.p0 + 2 * u * t * s.p1 + t * t * s.p3);
      }
      return;
    }
    case K::Cubic: {
      const double m = std::max(glm::length(s.p0 - 2.0 * s.p1 + s.p2), glm::length(s.p1 - 2.0 * s.p2 + s.p3));
      const int n = steps(6 * m);
      for (int i = 1; i <= n; ++i) {
        const double t = double(i) / n, u = 1 - t;
        out.push_back(i == n ? s.p3
                             : u * u * u * s.p0 + 3 * u * u * t * s.p1 + 3 * u * t * t * s.p2 +
                                   t * t * t * s.p3);
      }
      return;
    }
    case K::Arc: {
      const double r = std::max(s.radii.x, s.radii.y);
      // At least one step per quarter turn.
      const int n = stepCount(std::abs(s.dtheta) / std::sqrt(8 * tol / r), std::ceil(std::abs(s.dtheta) / (kPi / 2)));
      const double c = std::cos(s.phi), sn = std::sin(s.phi);
      for (int i = 1; i <= n; ++i) {
        if (i == n) {
          out.push_back(s.p3);
          break;
        }
        const double th = s.theta0 + s.dtheta * i / n;
        const Vec2 e{s.radii.x * std::cos(th), s.radii.y * std::sin(th)};
        out.push_back(s.centre + Vec2(c * e.x - sn * e.y, sn * e.x + c * e.y));
      }
      return;
    }
  }
}

bool loopsIntersect(const geom2::Loop& a, const geom2::Loop& b) {
  const geom2::Box2 ba = geom2::bounds(a), bb = geom2::bounds(b);
  if (ba.hi.x < bb.lo.x || bb.hi.x < ba.lo.x || ba.hi.y < bb.lo.y || bb.hi.y < ba.lo.y) return false;
  for (std::size_t i = 0; i < a.size(); ++i) {
    const Vec2& p = a[i];
    const Vec2& q = a[(i + 1) % a.size()];
    const double lx = std::min(p.x, q.x), hx = std::max(p.x, q.x), ly = std::min(p.y, q.y), hy = std::max(p.y, q.y);
    if (hx < bb.lo.x || lx > bb.hi.x || hy < bb.lo.y || ly > bb.hi.y) continue;
    for (std::size_t j = 0; j < b.size(); ++j) {
      const Vec2& r = b[j];
      const Vec2& s = b[(j + 1) % b.size()];
      if (std::max(r.x, s.x) < lx || std::min(r.x, s.x) > hx || std::max(r.y, s.y) < ly || std::min(r.y, s.y) > hy)
        continue;
      if (geom2::segmentsIntersect(p, q, r, s)) return true;
    }
  }
  return false;
}

geom2::Loop reversed(geom2::Loop l) {
  std::reverse(l.begin(), l.end());
  return l;
}

geom2::Loop ccw(const geom2::Loop& l) { return geom2::signedArea(l) >= 0 ? l : reversed(l); }
geom2::Loop cw(const geom2::Loop& l) { return geom2::signedArea(l) <= 0 ? l : reversed(l); }

// The sampled loops of one shape, in document coordinates.
std::vector<geom2::Loop> shapeLoops(const SvgShape& shape, double tol, double eps,
                                    std::vector<std::string>* notes) {
  const double stretch = shape.transform.maxStretch();
  std::vector<geom2::Loop> loops;
  if (!(stretch > 0) || std::abs(shape.transform.det()) < 1e-300) {
    if (notes) notes->push_back(shape.name() + ": its transform collapses it to a line; skipped");
    return loops;
  }
  const double localTol = tol / stretch;
  for (std::size_t k = 0; k < shape.subpaths.size(); ++k) {
    const Subpath& sp = shape.subpaths[k];
    std::vector<Vec2> pts{sp.start};
    for (const PathSegment& s : sp.segments) sampleSegment(s, localTol, pts);
    for (Vec2& p : pts) p = shape.transform.apply(p);
    // Drop repeated points (a Z after a line back to the start repeats it).
    geom2::Loop loop;
    for (const Vec2& p : pts)
      if (loop.empty() || glm::length(p - loop.back()) > eps) loop.push_back(p);
    const bool endsAtStart = loop.size() > 1 && glm::length(loop.back() - loop.front()) <= eps;
    if (endsAtStart) loop.pop_back();
    const std::string which = shape.subpaths.size() > 1 ? " subpath " + std::to_string(k + 1) : std::string();
    if (!sp.closed && !endsAtStart) {
      if (notes) notes->push_back(shape.name() + which + " is open (no Z and its ends differ); skipped: only closed shapes are cut");
      continue;
    }
    // Flat (all points on one line): nothing to cut, not an error.
    double spread = 0, perimeter = 0;
    for (std::size_t i = 1; i + 1 < loop.size(); ++i)
      spread += std::abs(cross2(loop[i] - loop[0], loop[i + 1] - loop[0]));
    for (std::size_t i = 0; i < loop.size(); ++i) perimeter += glm::length(loop[(i + 1) % loop.size()] - loop[i]);
    if (loop.size() < 3 || spread <= eps * perimeter) {
      if (notes) notes->push_back(shape.name() + which + " encloses no area; skipped");
      continue;
    }
    if (!geom2::isSimple(loop))
      throw Error(ErrorCode::InvalidArgument,
                  shape.name() + which + " crosses itself: a cut outline must be a simple closed "
                  "curve (split it into separate subpaths, or run Path > Union in your editor)");
    loops.push_back(std::move(loop));
  }
  return loops;
}

// The region one shape fills under its fill rule.
geom2::PolygonSet shapeRegion(const SvgShape& shape, const std::vector<geom2::Loop>& loops) {
  const std::size_t n = loops.size();
  if (n == 0) return {};
  bool anyCross = false;
  for (std::size_t i = 0; i < n && !anyCross; ++i)
    for (std::size_t j = i + 1; j < n && !anyCross; ++j) anyCross = loopsIntersect(loops[i], loops[j]);
  if (!anyCross) {
    // Disjoint or nested loops: the winding number just inside loop i is its own direction
    // plus its parent's winding, the parent being the smallest loop that contains it.
    std::vector<double> absArea(n);
    std::vector<int> sign(n);
    for (std::size_t i = 0; i < n; ++i) {
      const double a = geom2::signedArea(loops[i]);
      absArea[i] = std::abs(a);
      sign[i] = a > 0 ? 1 : -1;
    }
    std::vector<std::size_t> order(n);
    for (std::size_t i = 0; i < n; ++i) order[i] = i;
    std::sort(order.begin(), order.end(), [&](std::size_t x, std::size_t y) { return absArea[x] > absArea[y]; });
    std::vector<long> parent(n, -1);
    std::vector<int> winding(n, 0);
    for (std::size_t oi = 0; oi < n; ++oi) {
      const std::size_t i = order[oi];
      for (std::size_t oj = oi; oj-- > 0;) {  // smaller-index in order = larger loops
        const std::size_t j = order[oj];
        if (geom2::contains(loops[j], loops[i][0])) {
          parent[i] = long(j);
          break;
        }
      }
      winding[i] = sign[i] + (parent[i] >= 0 ? winding[std::size_t(parent[i])] : 0);
    }
    auto filled = [&](int w) { return shape.fillRule == FillRule::EvenOdd ? (w % 2 != 0) : (w != 0); };
    geom2::PolygonSet faces;
    for (std::size_t i = 0; i < n; ++i) {
      if (!filled(winding[i])) continue;
      geom2::Polygon p{ccw(loops[i]), {}};
      for (std::size_t c = 0; c < n; ++c)
        if (parent[c] == long(i)) p.holes.push_back(cw(loops[c]));
      faces.push_back(std::move(p));
    }
    // A filled face inside a filled face shares its border with the other's hole: merge.
    bool nestedFilled = false;
    for (std::size_t i = 0; i < n; ++i)
      nestedFilled |= parent[i] >= 0 && filled(winding[i]) && filled(winding[std::size_t(parent[i])]);
    return nestedFilled ? geom2::unionOfPolygons(faces) : faces;
  }
  if (shape.fillRule == FillRule::EvenOdd) {
    // Even-odd is the symmetric difference of the subpaths' regions.
    return geom2::evenOddRegion(loops);
  }
  for (std::size_t i = 1; i < n; ++i)
    if ((geom2::signedArea(loops[i]) > 0) != (geom2::signedArea(loops[0]) > 0))
      throw Error(ErrorCode::InvalidArgument,
                  shape.name() + ": its subpaths cross each other and run in opposite directions; "
                  "under fill-rule nonzero that is not supported: use fill-rule=\"evenodd\", or "
                  "combine them with Path > Union / Difference in your editor");
  return geom2::unionOfLoops(loops);
}

// Bounds of the design's control points: a cheap upper bound of its size.
double controlExtent(const SvgDesign& d) {
  geom2::Box2 b;
  for (const SvgShape& s : d.shapes)
    for (const Subpath& sp : s.subpaths) {
      b.extend(s.transform.apply(sp.start));
      for (const PathSegment& seg : sp.segments) {
        if (seg.kind == PathSegment::Kind::Arc) {
          const double r = std::max(seg.radii.x, seg.radii.y);
          b.extend(s.transform.apply(seg.centre - Vec2(r)));
          b.extend(s.transform.apply(seg.centre + Vec2(r)));
        }
        for (const Vec2& p : {seg.p1, seg.p2, seg.p3}) b.extend(s.transform.apply(p));
      }
    }
  return b.empty() ? 0.0 : glm::length(b.hi - b.lo);
}

}  // namespace

const PatternInfo& svgPatternInfo() {
  static const PatternInfo info{
      kSvgPatternId,
      "SVG design",
      "Any paper-cut design drawn as SVG: filled paths (lines, Béziers, arcs), rect, circle, "
      "ellipse, polygon, groups with transforms, fill-rule nonzero and evenodd. Overlapping "
      "shapes are united. Scaled so its bounding box's larger side is `size` (or its width "
      "`width`), centred on the anchor (or the SVG point cx, cy with centre = 1). Checked "
      "before cutting: the paper must stay one piece and bridges and holes be min_width wide.",
      {
          {"size", "larger side of the design's bounding box", "model units", 1.0, 1e-4, 1e4},
          {"width", "width of the bounding box instead (0 = use size)", "model units", 0.0, 0.0, 1e4},
          {"centre", "0 = centre of the bounding box on the anchor, 1 = the point (cx, cy)", "count", 0, 0, 1, true},
          {"cx", "x of the point put on the anchor (centre = 1)", "SVG units", 0.0, -1e9, 1e9},
          {"cy", "y of the point put on the anchor (centre = 1)", "SVG units", 0.0, -1e9, 1e9},
          {"min_width", "narrowest paper bridge and hole allowed (0 = 1% of the size)", "model units", 0.0, 0.0, 1e4},
          common::check(),
      },
      PointsUse::None,
      false};
  return info;
}

geom2::PolygonSet designRegion(const SvgDesign& design, double tolerance, std::vector<std::string>* notes) {
  const double eps = 1e-9 * std::max(controlExtent(design), 1e-300);
  geom2::PolygonSet all;
  for (const SvgShape& shape : design.shapes) {
    try {
      const std::vector<geom2::Loop> loops = shapeLoops(shape, tolerance, eps, notes);
      geom2::PolygonSet r = shapeRegion(shape, loops);
      all.insert(all.end(), r.begin(), r.end());
    } catch (const Error& e) {
      throw Error(e.code(), design.source + ": " + e.what());
    }
  }
  if (all.empty())
    throw Error(ErrorCode::InvalidArgument,
                design.source + ": no closed shapes to cut (a design needs filled, closed paths, "
                "rects, circles, ellipses or polygons" +
                    (notes && !notes->empty() ? "; " + notes->front() : std::string()) + ")");
  // Shapes painted over each other cut as one: their union (this repairs overlaps).
  return design.shapes.size() > 1 ? geom2::unionOfPolygons(all) : all;
}

SvgPatternResult buildSvgPatternDetailed(const PatternInput& input) {
  const PatternInfo& info = svgPatternInfo();
  if (!input.svg)
    throw Error(ErrorCode::InvalidArgument,
                "pattern 'svg' needs a design: give the placement \"svg\": \"file.svg\"");
  const SvgDesign& design = *input.svg;
  const std::string who = "pattern 'svg' (" + design.source + ")";
  if (!(input.tolerance > 0)) throw Error(ErrorCode::InvalidArgument, who + ": the tolerance must be positive");
  JZ_ASSERT(input.scale > 0 && std::isfinite(input.scale), "pattern 'svg': a placement's scale is > 0 (scene/validate.h)");
  JZ_ASSERT(input.params.empty() || input.params.pattern() == info.id, "parameters of another pattern");
  const Params params = input.params.empty() ? resolveParams(info) : input.params;
  const ParamValues& v = params.values();
  SvgPatternResult r;
  // The scale depends on the bounds, the tolerance on the scale: a coarse pass finds the
  // bounds (to 0.1% of the extent), the fine pass samples at the tolerance asked for.
  const double extent = controlExtent(design);
  if (!(extent > 0)) throw Error(ErrorCode::InvalidArgument, design.source + ": no closed shapes to cut (the design is empty)");
  const geom2::Box2 coarse = geom2::bounds(designRegion(design, 1e-3 * extent));
  auto unitsPerSvg = [&](const geom2::Box2& b) {
    const Vec2 size = b.hi - b.lo;
    if (v.at("width") > 0) return v.at("width") / size.x;
    return v.at("size") / std::max(size.x, size.y);
  };
  const double s0 = unitsPerSvg(coarse);
  const double tolPattern = input.tolerance;
  const geom2::PolygonSet region = designRegion(design, tolPattern / s0, &r.notes);
  r.svgBounds = geom2::bounds(region);
  r.unitsPerSvgUnit = unitsPerSvg(r.svgBounds);
  if (!(r.unitsPerSvgUnit > 0) || !std::isfinite(r.unitsPerSvgUnit))
    throw Error(ErrorCode::InvalidArgument, who + ": the design has no width to scale");
  r.svgCentre = v.at("centre") > 0.5 ? Vec2(v.at("cx"), v.at("cy")) : 0.5 * (r.svgBounds.lo + r.svgBounds.hi);
  // y down -> y up reverses every loop's direction; reverse them back.
  auto map = [&](const geom2::Loop& l) {
    geom2::Loop out;
    out.reserve(l.size());
    for (auto it = l.rbegin(); it != l.rend(); ++it)
      out.push_back(r.unitsPerSvgUnit * Vec2(it->x - r.svgCentre.x, r.svgCentre.y - it->y));
    return out;
  };
  for (const geom2::Polygon& p : region) {
    geom2::Polygon q{map(p.outer), {}};
    for (const auto& h : p.holes) q.holes.push_back(map(h));
    r.polygons.push_back(std::move(q));
  }
  for (const std::string& n : r.notes) log::info(design.source, ": ", n);

  const int check = int(v.at("check"));
  if (check > 0) {
    const geom2::Box2 b = geom2::bounds(r.polygons);
    const double sizeModel = std::max(b.hi.x - b.lo.x, b.hi.y - b.lo.y) * input.scale;
    const double minWidth = v.at("min_width") > 0 ? v.at("min_width") : 0.01 * sizeModel;
    // Measured in model units; points reported in the SVG's own coordinates for the artist.
    r.check = checkManufacturability(geom2::transformed(r.polygons, input.scale, 0, Vec2(0)), minWidth);
    auto toSvg = [&](Vec2& p) { p = r.toSvg(p / input.scale); };
    for (Island& i : r.check.islands) toSvg(i.at);
    if (r.check.narrowestBridge) toSvg(r.check.narrowestBridge->p), toSvg(r.check.narrowestBridge->q);
    if (r.check.thin) toSvg(r.check.thin->p), toSvg(r.check.thin->q);
    if (!r.check.ok()) {
      const std::string msg = who + ": " + r.check.problems() +
                              " (lengths in model units, points in the SVG's coordinates)";
      if (check == 2)
        throw Error(ErrorCode::InvalidArgument,
                    msg + "; set params.check to 1 to cut anyway with a warning, or lower params.min_width");
      if (input.warnings) input.warnings->push_back(msg);
      else log::warn(msg);
    }
  }
  return r;
}

geom2::PolygonSet buildSvgPattern(const PatternInput& input) { return buildSvgPatternDetailed(input).polygons; }

}  // namespace jz::pattern

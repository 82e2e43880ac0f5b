#pragma once
// An SVG design as curves: what io/svg_reader.h reads from a document, before sampling.
// Curves are kept exact (Bézier control points, arcs in centre form) with each shape's
// accumulated transform, so the pattern can sample them to a tolerance in model units once
// its size is known (pattern/svg_pattern.h). Coordinates are SVG user units, y down.
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "core/math.h"

namespace jz::pattern {

/// SVG's matrix(a b c d e f): x' = a x + c y + e, y' = b x + d y + f.
struct Affine2 {
  double a = 1, b = 0, c = 0, d = 1, e = 0, f = 0;
  [[nodiscard]] Vec2 apply(const Vec2& p) const { return {a * p.x + c * p.y + e, b * p.x + d * p.y + f}; }
  /// (*this) after r: apply(r.apply(p)).
  [[nodiscard]] Affine2 operator*(const Affine2& r) const {
    return {a * r.a + c * r.b, b * r.a + d * r.b, a * r.c + c * r.d,
            b * r.c + d * r.d, a * r.e + c * r.f + e, b * r.e + d * r.f + f};
  }
  /// Largest singular value: how much the transform can stretch a length.
  [[nodiscard]] double maxStretch() const;
  [[nodiscard]] double det() const { return a * d - b * c; }
};

/// One segment of a subpath, in the shape's own (untransformed) user units.
struct PathSegment {
  enum class Kind { Line, Quad, Cubic, Arc } kind = Kind::Line;
  // Line: p0 -> p3. Quad: p0, p1 (control), p3. Cubic: p0, p1, p2, p3.
  Vec2 p0{0}, p1{0}, p2{0}, p3{0};
  // Arc in centre form (SVG 1.1 F.6.5): centre, radii, x-axis rotation phi (radians), start
  // angle theta0 and sweep dtheta (radians, signed). p0 and p3 are still its end points.
  Vec2 centre{0}, radii{0};
  double phi = 0, theta0 = 0, dtheta = 0;
};

struct Subpath {
  Vec2 start{0};
  std::vector<PathSegment> segments;
  bool closed = false;  // ended by Z (or, for shapes, closed by definition)
};

enum class FillRule { NonZero, EvenOdd };

/// One filled element: a path, rect, circle, ellipse, polygon or polyline.
struct SvgShape {
  std::string element;  // "path", "rect", ...
  std::string id;       // its id attribute, or "" (messages then name element and line)
  int line = 0;         // line in the SVG file
  FillRule fillRule = FillRule::NonZero;
  Affine2 transform;    // user units of the shape -> user units of the document
  std::vector<Subpath> subpaths;
  /// "path 'petal' (line 12)" or "rect (line 7)": how messages name the shape.
  [[nodiscard]] std::string name() const;
};

struct SvgDesign {
  std::string source;               // file name, for messages
  std::vector<SvgShape> shapes;     // in document order
  std::vector<std::string> notes;   // what was skipped and why (unfilled shapes, ...)
};

/// A 64-bit hash (FNV-1a) of everything the built pattern depends on: every shape's fill
/// rule, transform and segments. Caches key designs by it (two reads of one file hash equal).
std::uint64_t contentHash(const SvgDesign& design);

/// Parses SVG path data (the d attribute): M L H V C S Q T A Z in absolute and relative
/// forms, implicit repeats (numbers after a command repeat it; after M they are L), the
/// compact number syntax ("1.5.5", "1e-3", "-1-2", flags without separators in arcs).
/// Arcs are converted to centre form with out-of-range radii scaled up (F.6.6); an arc with
/// a zero radius is a line. what names the source in errors: jz::Error(ParseError,
/// "<what>: path data: <problem> at character <n>").
std::vector<Subpath> parsePathData(std::string_view d, const std::string& what);

/// Parses a transform attribute: a list of matrix, translate, scale, rotate (with optional
/// centre), skewX and skewY, applied right to left as SVG says. Errors like parsePathData.
Affine2 parseTransform(std::string_view s, const std::string& what);

/// Parses a list of numbers (polygon/polyline points, viewBox), commas or spaces between.
std::vector<double> parseNumberList(std::string_view s, const std::string& what);

}  // namespace jz::pattern

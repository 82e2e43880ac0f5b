#pragma once
// SVG of flat patterns: one closed <path> per loop (outer loops class="cut", holes
// class="island"), y flipped so +y is up as in pattern space. A paper-cut is drawn as what it
// is: a sheet of red paper, the cut-outs showing the white background, paper islands (holes of
// a cut) red again.
#include <filesystem>
#include <string>
#include <vector>

#include "core/math.h"
#include "geom2/polygon.h"

namespace jz::io {

struct SvgStyle {
  std::string paper = "#c8102e";  // the sheet and paper islands
  std::string cut = "#ffffff";    // what shows through a cut
  std::string guide = "#9a9a9a";  // template lines
  std::string text = "#222222";
  double guideWidthPx = 1.2;
};

/// An SVG document assembled from pieces, in pixel coordinates (x right, y down). Map pattern
/// coordinates with a Frame.
class SvgDocument {
 public:
  /// Maps pattern point p to pixels: (origin.x + scale p.x, origin.y − scale p.y).
  struct Frame {
    Vec2 origin{0};
    double scale = 100.0;  // pixels per pattern unit
    [[nodiscard]] Vec2 map(const Vec2& p) const { return {origin.x + scale * p.x, origin.y - scale * p.y}; }
  };

  SvgDocument(double widthPx, double heightPx, SvgStyle style = {});
  void addRect(double x, double y, double w, double h, const std::string& fill,
               const std::string& stroke = "none");
  /// Every loop of set as its own closed path: outer loops filled `cut`, holes filled `paper`.
  void addPolygonSet(const geom2::PolygonSet& set, const Frame& f);
  /// A filled closed loop (e.g. a region), one path.
  void addLoop(const geom2::Loop& loop, const Frame& f, const std::string& fill,
               const std::string& stroke = "none");
  /// Open polylines drawn as thin guide strokes.
  void addGuides(const std::vector<std::vector<Vec2>>& lines, const Frame& f,
                 const std::string& colour = "", bool dashed = false);
  /// A line of text, anchor "start" | "middle" | "end"; escaped for XML.
  void addText(double x, double y, const std::string& text, double sizePx = 12,
               const std::string& anchor = "middle", bool bold = false);
  [[nodiscard]] std::string str() const;
  [[nodiscard]] const SvgStyle& style() const { return style_; }

 private:
  double width_, height_;
  SvgStyle style_;
  std::string body_;
};

/// The path data of one loop: "M x y L x y ... Z" in the frame's pixels.
std::string svgPathData(const geom2::Loop& loop, const SvgDocument::Frame& f);

/// A standalone SVG of a pattern: red sheet with a margin around the pattern's bounds, cut-outs
/// white; `pixelsPerUnit` sets the size.
std::string patternToSvg(const geom2::PolygonSet& set, double pixelsPerUnit = 400.0,
                         const SvgStyle& style = {});

/// Writes patternToSvg atomically.
void writePatternSvg(const std::filesystem::path& path, const geom2::PolygonSet& set,
                     double pixelsPerUnit = 400.0);

/// Escapes &, <, >, " and ' for XML text and attributes.
std::string xmlEscape(const std::string& s);

}  // namespace jz::io

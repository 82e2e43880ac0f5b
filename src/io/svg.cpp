#include "io/svg.h"

#include <algorithm>
#include <cstdio>

#include "io/atomic_file.h"

namespace jz::io {

namespace {

std::string num(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.3f", v);
  // Trim trailing zeros for compactness.
  std::string s = buf;
  while (!s.empty() && s.back() == '0') s.pop_back();
  if (!s.empty() && s.back() == '.') s.pop_back();
  if (s == "-0") s = "0";
  return s;
}

}  // namespace

std::string xmlEscape(const std::string& s) {
  std::string out;
  out.reserve(s.size());
  for (char c : s) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      case '\'': out += "&apos;"; break;
      default: out += c;
    }
  }
  return out;
}

std::string svgPathData(const geom2::Loop& loop, const SvgDocument::Frame& f) {
  std::string d;
  d.reserve(loop.size() * 16);
  for (std::size_t i = 0; i < loop.size(); ++i) {
    const Vec2 p = f.map(loop[i]);
    d += (i == 0 ? "M" : " L");
    d += num(p.x) + " " + num(p.y);
  }
  d += " Z";
  return d;
}

SvgDocument::SvgDocument(double widthPx, double heightPx, SvgStyle style)
    : width_(widthPx), height_(heightPx), style_(std::move(style)) {}

void SvgDocument::addRect(double x, double y, double w, double h, const std::string& fill,
                          const std::string& stroke) {
  body_ += "  <rect x=\"" + num(x) + "\" y=\"" + num(y) + "\" width=\"" + num(w) +
           "\" height=\"" + num(h) + "\" fill=\"" + fill + "\" stroke=\"" + stroke + "\"/>\n";
}

void SvgDocument::addPolygonSet(const geom2::PolygonSet& set, const Frame& f) {
  for (const geom2::Polygon& p : set)
    body_ += "  <path class=\"cut\" fill=\"" + style_.cut + "\" d=\"" + svgPathData(p.outer, f) +
             "\"/>\n";
  for (const geom2::Polygon& p : set)
    for (const geom2::Loop& h : p.holes)
      body_ += "  <path class=\"island\" fill=\"" + style_.paper + "\" d=\"" +
               svgPathData(h, f) + "\"/>\n";
}

void SvgDocument::addLoop(const geom2::Loop& loop, const Frame& f, const std::string& fill,
                          const std::string& stroke) {
  body_ += "  <path class=\"region\" fill=\"" + fill + "\" stroke=\"" + stroke + "\" d=\"" +
           svgPathData(loop, f) + "\"/>\n";
}

void SvgDocument::addGuides(const std::vector<std::vector<Vec2>>& lines, const Frame& f,
                            const std::string& colour, bool dashed) {
  for (const auto& line : lines) {
    if (line.size() < 2) continue;
    std::string pts;
    for (const Vec2& v : line) {
      const Vec2 p = f.map(v);
      pts += num(p.x) + "," + num(p.y) + " ";
    }
    body_ += "  <polyline class=\"guide\" fill=\"none\" stroke=\"" +
             (colour.empty() ? style_.guide : colour) + "\" stroke-width=\"" +
             num(style_.guideWidthPx) + "\"" +
             (dashed ? std::string(" stroke-dasharray=\"6 4\"") : std::string()) + " points=\"" +
             pts + "\"/>\n";
  }
}

void SvgDocument::addText(double x, double y, const std::string& text, double sizePx,
                          const std::string& anchor, bool bold) {
  body_ += "  <text x=\"" + num(x) + "\" y=\"" + num(y) + "\" font-family=\"DejaVu Sans, sans-serif\" font-size=\"" +
           num(sizePx) + "\" text-anchor=\"" + anchor + "\" fill=\"" + style_.text + "\"" +
           (bold ? " font-weight=\"bold\"" : "") + ">" + xmlEscape(text) + "</text>\n";
}

std::string SvgDocument::str() const {
  return "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
         "<svg xmlns=\"http://www.w3.org/2000/svg\" version=\"1.1\" width=\"" +
         num(width_) + "\" height=\"" + num(height_) + "\" viewBox=\"0 0 " + num(width_) + " " +
         num(height_) + "\">\n" + body_ + "</svg>\n";
}

std::string patternToSvg(const geom2::PolygonSet& set, double pixelsPerUnit,
                         const SvgStyle& style) {
  geom2::Box2 b = geom2::bounds(set);
  if (b.empty()) b = {Vec2(-0.5), Vec2(0.5)};
  const double margin = 0.1 * std::max({b.hi.x - b.lo.x, b.hi.y - b.lo.y, 1e-9});
  const double w = (b.hi.x - b.lo.x + 2 * margin) * pixelsPerUnit;
  const double h = (b.hi.y - b.lo.y + 2 * margin) * pixelsPerUnit;
  SvgDocument doc(w, h, style);
  doc.addRect(0, 0, w, h, style.paper);
  SvgDocument::Frame f;
  f.scale = pixelsPerUnit;
  f.origin = {(margin - b.lo.x) * pixelsPerUnit, (b.hi.y + margin) * pixelsPerUnit};
  doc.addPolygonSet(set, f);
  return doc.str();
}

void writePatternSvg(const std::filesystem::path& path, const geom2::PolygonSet& set,
                     double pixelsPerUnit) {
  writeTextAtomically(path, patternToSvg(set, pixelsPerUnit));
}

}  // namespace jz::io

#include "io/svg_reader.h"

#include <tinyxml2.h>

#include <algorithm>
#include <cctype>
#include <optional>
#include <cstdio>
#include <fstream>
#include <set>
#include <sstream>

#include "core/error.h"

namespace jz::io {
namespace {

using pattern::Affine2;
using pattern::FillRule;
using pattern::SvgShape;

// What a child inherits from its ancestors.
struct Inherited {
  Affine2 ctm;
  FillRule fillRule = FillRule::NonZero;
  bool fillNone = false;
};

std::string localName(const char* name) {
  std::string n(name ? name : "");
  const auto colon = n.find(':');
  return colon == std::string::npos ? n : n.substr(colon + 1);
}

std::string trim(std::string s) {
  while (!s.empty() && std::isspace(static_cast<unsigned char>(s.back()))) s.pop_back();
  std::size_t i = 0;
  while (i < s.size() && std::isspace(static_cast<unsigned char>(s[i]))) ++i;
  return s.substr(i);
}

class Reader {
 public:
  explicit Reader(std::string origin) { design_.source = std::move(origin); }

  pattern::SvgDesign read(const std::string& text) {
    tinyxml2::XMLDocument doc;
    if (doc.Parse(text.c_str(), text.size()) != tinyxml2::XML_SUCCESS)
      throw Error(ErrorCode::ParseError, design_.source + ":" + std::to_string(doc.ErrorLineNum()) +
                                             ": not well-formed XML (" + doc.ErrorStr() + ")");
    const tinyxml2::XMLElement* root = doc.RootElement();
    if (!root || localName(root->Name()) != "svg")
      throw Error(ErrorCode::ParseError,
                  design_.source + ": not an SVG document (the root element is <" +
                      (root ? std::string(root->Name()) : std::string("none")) + ">, not <svg>)");
    Inherited top;
    apply(*root, top);
    walkChildren(*root, top);
    return std::move(design_);
  }

 private:
  pattern::SvgDesign design_;

  std::string where(const tinyxml2::XMLElement& e) const {
    return design_.source + ":" + std::to_string(e.GetLineNum());
  }
  [[noreturn]] void refuse(const tinyxml2::XMLElement& e, const std::string& msg) const {
    throw Error(ErrorCode::InvalidArgument, where(e) + ": " + msg);
  }

  // A presentation property: from style="..." first (it wins in CSS), then the attribute.
  std::optional<std::string> property(const tinyxml2::XMLElement& e, const std::string& name) const {
    if (const char* style = e.Attribute("style")) {
      std::stringstream ss(style);
      std::string decl;
      while (std::getline(ss, decl, ';')) {
        const auto colon = decl.find(':');
        if (colon == std::string::npos) continue;
        if (trim(decl.substr(0, colon)) == name) return trim(decl.substr(colon + 1));
      }
    }
    if (const char* a = e.Attribute(name.c_str())) return trim(a);
    return std::nullopt;
  }

  // Updates the inherited state with e's own transform and fill properties.
  void apply(const tinyxml2::XMLElement& e, Inherited& s) const {
    if (const char* t = e.Attribute("transform")) s.ctm = s.ctm * pattern::parseTransform(t, where(e));
    if (const auto r = property(e, "fill-rule")) {
      if (*r == "evenodd")
        s.fillRule = FillRule::EvenOdd;
      else if (*r == "nonzero")
        s.fillRule = FillRule::NonZero;
      else if (*r != "inherit")
        refuse(e, "fill-rule \"" + *r + "\" is neither nonzero nor evenodd");
    }
    if (const auto f = property(e, "fill")) {
      if (*f == "none" || *f == "transparent")
        s.fillNone = true;
      else if (*f != "inherit")
        s.fillNone = false;
    }
  }

  bool hidden(const tinyxml2::XMLElement& e) const {
    const auto d = property(e, "display");
    const auto v = property(e, "visibility");
    return (d && *d == "none") || (v && (*v == "hidden" || *v == "collapse"));
  }

  double length(const tinyxml2::XMLElement& e, const char* attr, double fallback) const {
    const char* a = e.Attribute(attr);
    if (!a) return fallback;
    std::string s = trim(a);
    if (s.size() > 2 && s.substr(s.size() - 2) == "px") s.resize(s.size() - 2);
    const std::vector<double> v = pattern::parseNumberList(s.empty() ? "x" : s, where(e) + ": attribute " + attr);
    if (v.size() != 1)
      refuse(e, std::string("attribute ") + attr + "=\"" + a +
                    "\": expected one length in user units (units other than px are not supported)");
    return v[0];
  }

  void walkChildren(const tinyxml2::XMLElement& parent, const Inherited& s) {
    for (const tinyxml2::XMLElement* c = parent.FirstChildElement(); c; c = c->NextSiblingElement()) walk(*c, s);
  }

  void walk(const tinyxml2::XMLElement& e, const Inherited& parentState) {
    static const std::set<std::string> notDrawn{
        "defs", "symbol", "clipPath", "mask", "marker", "pattern", "linearGradient",
        "radialGradient", "filter", "metadata", "title", "desc", "style", "script",
        "namedview", "foreignObject", "animate", "animateTransform", "set"};
    const std::string name = localName(e.Name());
    // Editor-private elements (sodipodi:, inkscape:) draw nothing.
    const std::string full(e.Name());
    if (full.find(':') != std::string::npos && full.rfind("svg:", 0) != 0) return;
    if (notDrawn.count(name)) return;
    if (name == "text" || name == "tspan" || name == "textPath" || name == "flowRoot")
      refuse(e, "<" + name + "> elements cannot be cut: convert the text to paths first "
                "(Inkscape: Path > Object to Path)");
    if (name == "image")
      refuse(e, "<image> elements cannot be cut: trace the bitmap to paths first "
                "(Inkscape: Path > Trace Bitmap)");
    if (name == "use")
      refuse(e, "<use> clones are not supported: unlink the clone first (Inkscape: Edit > "
                "Clone > Unlink Clone)");
    if (hidden(e)) return;
    Inherited s = parentState;
    if (name == "svg") {  // a nested viewport: its x, y move it
      s.ctm = s.ctm * Affine2{1, 0, 0, 1, length(e, "x", 0), length(e, "y", 0)};
    }
    apply(e, s);
    if (name == "g" || name == "svg" || name == "a" || name == "switch") {
      walkChildren(e, s);
      return;
    }
    std::string d;
    char buf[2048];
    if (name == "path") {
      const char* a = e.Attribute("d");
      d = a ? a : "";
    } else if (name == "rect") {
      const double x = length(e, "x", 0), y = length(e, "y", 0);
      const double w = length(e, "width", 0), h = length(e, "height", 0);
      if (w < 0 || h < 0) refuse(e, "<rect> with a negative width or height");
      double rx = length(e, "rx", -1), ry = length(e, "ry", -1);
      if (rx < 0) rx = ry;
      if (ry < 0) ry = rx;
      rx = std::clamp(rx, 0.0, w / 2);
      ry = std::clamp(ry, 0.0, h / 2);
      if (rx > 0 && ry > 0)
        std::snprintf(buf, sizeof buf,
                      "M%.17g %.17g H%.17g A%.17g %.17g 0 0 1 %.17g %.17g V%.17g A%.17g %.17g 0 0 1 %.17g %.17g "
                      "H%.17g A%.17g %.17g 0 0 1 %.17g %.17g V%.17g A%.17g %.17g 0 0 1 %.17g %.17g Z",
                      x + rx, y, x + w - rx, rx, ry, x + w, y + ry, y + h - ry, rx, ry, x + w - rx, y + h,
                      x + rx, rx, ry, x, y + h - ry, y + ry, rx, ry, x + rx, y);
      else
        std::snprintf(buf, sizeof buf, "M%.17g %.17g H%.17g V%.17g H%.17g Z", x, y, x + w, y + h, x);
      if (w > 0 && h > 0) d = buf;
    } else if (name == "circle" || name == "ellipse") {
      const double cx = length(e, "cx", 0), cy = length(e, "cy", 0);
      const double rx = name == "circle" ? length(e, "r", 0) : length(e, "rx", 0);
      const double ry = name == "circle" ? rx : length(e, "ry", 0);
      if (rx < 0 || ry < 0) refuse(e, "<" + name + "> with a negative radius");
      // Two half arcs in the positive-angle direction, starting at (cx + rx, cy) as SVG says.
      std::snprintf(buf, sizeof buf, "M%.17g %.17g A%.17g %.17g 0 0 1 %.17g %.17g A%.17g %.17g 0 0 1 %.17g %.17g Z",
                    cx + rx, cy, rx, ry, cx - rx, cy, rx, ry, cx + rx, cy);
      if (rx > 0 && ry > 0) d = buf;
    } else if (name == "polygon" || name == "polyline" || name == "line") {
      std::vector<double> v;
      if (name == "line") {
        v = {length(e, "x1", 0), length(e, "y1", 0), length(e, "x2", 0), length(e, "y2", 0)};
      } else if (const char* pts = e.Attribute("points")) {
        v = pattern::parseNumberList(pts, where(e) + ": points");
      }
      if (v.size() % 2 != 0) refuse(e, "points must come in x y pairs (got " + std::to_string(v.size()) + " numbers)");
      std::ostringstream os;
      os.precision(17);
      for (std::size_t i = 0; i + 1 < v.size(); i += 2) os << (i == 0 ? "M" : " L") << v[i] << " " << v[i + 1];
      if (name == "polygon" && !v.empty()) os << " Z";
      d = os.str();
    } else {
      design_.notes.push_back(where(e) + ": <" + name + "> is not a shape; skipped");
      return;
    }
    SvgShape shape;
    shape.element = name;
    if (const char* id = e.Attribute("id")) shape.id = id;
    shape.line = e.GetLineNum();
    shape.fillRule = s.fillRule;
    shape.transform = s.ctm;
    if (s.fillNone) {
      design_.notes.push_back(shape.name() + " has fill none (an outline only); skipped: only filled shapes are cut");
      return;
    }
    shape.subpaths = pattern::parsePathData(d, where(e) + ": " + name + (shape.id.empty() ? "" : " '" + shape.id + "'"));
    if (shape.subpaths.empty()) {
      design_.notes.push_back(shape.name() + " is empty; skipped");
      return;
    }
    design_.shapes.push_back(std::move(shape));
  }
};

}  // namespace

pattern::SvgDesign svgDesignFromText(const std::string& text, const std::string& origin) {
  return Reader(origin).read(text);
}

pattern::SvgDesign readSvgDesign(const std::filesystem::path& path) {
  std::ifstream f(path, std::ios::binary);
  if (!f) throw Error(ErrorCode::IoError, path.string() + ": cannot open SVG design");
  std::string text((std::istreambuf_iterator<char>(f)), std::istreambuf_iterator<char>());
  return svgDesignFromText(text, path.string());
}

}  // namespace jz::io

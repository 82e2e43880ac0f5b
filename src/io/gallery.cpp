#include "io/gallery.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>

#include "core/error.h"
#include "geom2/boolean.h"
#include "io/output_set.h"
#include "io/svg.h"

namespace jz::io {

namespace {

using pattern::PatternInput;
using pattern::ParamValues;

std::string shellQuote(const std::string& s) {
  std::string out = "'";
  for (char c : s) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}

GalleryCell cell(std::string id, ParamValues values, std::string title,
                 std::vector<std::string> caption = {}) {
  GalleryCell c;
  c.patternId = std::move(id);
  c.input.params = pattern::resolveParams(c.patternId, values);
  c.title = std::move(title);
  c.captionParams = std::move(caption);
  return c;
}

struct Drawn {
  geom2::PolygonSet set;
  std::vector<std::vector<Vec2>> guides;
  geom2::Loop region;
  geom2::Box2 box;
};

Drawn drawCell(const GalleryCell& c) {
  Drawn d;
  pattern::PatternBuild parts = pattern::buildPatternParts(c.patternId, c.input);
  if (c.partsMask == -1) {
    d.set = pattern::composePattern(c.patternId, parts, c.input);
  } else {
    std::vector<geom2::Loop> keep;
    for (std::size_t i = 0; i < parts.loops.size(); ++i)
      if (c.partsMask & (1 << i)) keep.push_back(parts.loops[i]);
    d.set = geom2::unionOfLoops(keep);
  }
  if (c.showGuides) d.guides = parts.guides;
  if (c.showRegion && !parts.guides.empty()) d.region = parts.guides.back();  // region border
  d.box = geom2::bounds(d.set);
  for (const auto& g : d.guides)
    for (const Vec2& v : g) d.box.extend(v);
  for (const Vec2& v : d.region) d.box.extend(v);
  if (d.box.empty()) d.box = {Vec2(-0.5), Vec2(0.5)};
  return d;
}

std::vector<std::string> captionLines(const GalleryCell& c, std::size_t width) {
  const pattern::PatternInfo& info = pattern::patternInfo(c.patternId);
  const ParamValues& v = c.input.params.values();
  std::vector<std::string> items;
  for (const pattern::ParamSpec& s : info.params) {
    if (!c.captionParams.empty() &&
        std::find(c.captionParams.begin(), c.captionParams.end(), s.name) ==
            c.captionParams.end())
      continue;
    items.push_back(s.name + "=" + pattern::formatNumber(v.at(s.name)));
  }
  std::vector<std::string> lines;
  std::string line;
  for (const std::string& it : items) {
    if (!line.empty() && line.size() + 2 + it.size() > width) {
      lines.push_back(line);
      line.clear();
    }
    line += (line.empty() ? "" : "  ") + it;
  }
  if (!line.empty()) lines.push_back(line);
  return lines;
}

}  // namespace

std::vector<GallerySheet> gallerySheets() {
  std::vector<GallerySheet> sheets;

  {  // Fig. 2: face feature patterns, two eyes, two noses, two mouths.
    GallerySheet s{"fig2", "Fig. 2  Face feature patterns: eyes, noses, mouths", 6, {}};
    s.cells.push_back(cell("eye1", {}, "eye1"));
    s.cells.push_back(cell("eye2", {}, "eye2"));
    s.cells.push_back(cell("nose", {}, "nose (our design)"));
    s.cells.push_back(cell("nose", {{"w_n", 0.3}, {"l_cs", 0.22}, {"camber", 0.45}, {"h_b", 0.45},
                                    {"w_b", 0.07}},
                           "nose, variant"));
    s.cells.push_back(cell("mouth", {}, "mouth (our design)"));
    s.cells.push_back(cell("mouth", {{"c_l", 0.12}, {"c_u", 0.3}, {"l_w", 0.05}, {"r_d", 0.045}},
                           "mouth, variant"));
    sheets.push_back(s);
  }
  {  // Fig. 4a: grouped crescents on parallel bars (regular region).
    GallerySheet s{"fig4a", "Fig. 4a  Grouped crescents on n parallel bars (template grey)", 2, {}};
    auto c = [&](ParamValues v, std::string t) {
      GalleryCell g = cell("crescent-bars", std::move(v), std::move(t));
      g.showGuides = true;
      return g;
    };
    s.cells.push_back(c({}, "defaults"));
    s.cells.push_back(c({{"count", 11}, {"d_s", 0.08}, {"l_w", 0.035}}, "denser, thinner"));
    s.cells.push_back(c({{"camber", 0.35}, {"l_w", 0.07}, {"d_s", 0.16}, {"count", 6}},
                        "more camber, wider"));
    GalleryCell curved = c({{"count", 9}, {"d_s", 0.13}, {"l_s", 0.42}, {"theta_s", 75}},
                           "on a spline central line, theta_s=75");
    curved.input.points = {{-0.6, -0.15}, {-0.2, 0.1}, {0.2, 0.05}, {0.6, 0.25}};
    s.cells.push_back(curved);
    sheets.push_back(s);
  }
  {  // Fig. 4b: grouped crescents in an irregular region (black), different densities.
    GallerySheet s{"fig4b", "Fig. 4b  Grouped crescents filling an irregular region", 3, {}};
    auto c = [&](ParamValues v, std::string t) {
      GalleryCell g = cell("crescent-region", std::move(v), std::move(t));
      g.showRegion = true;
      return g;
    };
    s.cells.push_back(c({}, "defaults"));
    s.cells.push_back(c({{"d_s", 0.07}, {"l_cs", 0.11}, {"l_w", 0.02}, {"camber", 0.35},
                         {"gap", 0.02}},
                        "denser, thinner, more camber"));
    s.cells.push_back(c({{"d_s", 0.16}, {"l_cs", 0.26}, {"l_w", 0.06}, {"camber", 0.22},
                         {"theta_s", 20}},
                        "sparser, wider, less camber"));
    sheets.push_back(s);
  }
  {  // Fig. 5: circular patterns for several n and cambers.
    GallerySheet s{"fig5", "Fig. 5  Circular patterns: crescents on an n-fold star (axes grey)",
                   4, {}};
    for (auto [n, camber] : std::vector<std::pair<int, double>>{
             {4, 0.15}, {6, 0.25}, {8, 0.2}, {12, 0.35}, {5, 0.4}, {8, 0.05}, {10, 0.2}, {16, 0.3}}) {
      ParamValues v{{"n", n}, {"camber", camber}};
      if (n >= 12) {
        v["l_w"] = 0.035;
        v["d_c"] = 0.12;
      }
      GalleryCell g = cell("circular", v, "n=" + std::to_string(n));
      g.showGuides = true;
      s.cells.push_back(g);
    }
    sheets.push_back(s);
  }
  {  // Fig. 6: eye construction, template grey.
    GallerySheet s{"fig6", "Fig. 6  Eye construction on the cross template (grey)", 4, {}};
    GalleryCell t = cell("eye1", {}, "1. cross l_e x w_e", {"l_e", "w_e"});
    t.partsMask = 0;
    t.showGuides = true;
    GalleryCell circ = cell("eye1", {}, "2. circle r_e at the centre", {"l_e", "w_e", "r_e"});
    circ.partsMask = 4;
    circ.showGuides = true;
    GalleryCell full = cell("eye1", {}, "3. crescents above and below = eye1");
    full.showGuides = true;
    GalleryCell second = cell("eye2", {}, "4. rotated 90, no circle = eye2");
    second.showGuides = true;
    s.cells = {t, circ, full, second};
    sheets.push_back(s);
  }
  {  // Fig. 7: saw-tooth variants (camber and density).
    GallerySheet s{"fig7", "Fig. 7  Saw-toothed patterns: camber and tooth density", 3, {}};
    for (auto [camber, n] : std::vector<std::pair<double, int>>{
             {0.25, 9}, {0.1, 9}, {0.4, 9}, {0.25, 5}, {0.25, 15}, {0.4, 21}}) {
      ParamValues v{{"camber", camber}, {"n_t", n}};
      if (n > 15) {
        v["w_t"] = 0.05;
        v["h_t"] = 0.09;
      }
      s.cells.push_back(cell("sawtooth", v, "camber=" + pattern::formatNumber(camber) +
                                                ", n_t=" + std::to_string(n)));
    }
    sheets.push_back(s);
  }
  {  // Fig. 13a: a flower blooming in 6 steps (petal length and width grow).
    GallerySheet s{"fig13a", "Fig. 13a  Flower blooming (petal length and width over time)", 6,
                   {}};
    for (int k = 0; k < 6; ++k) {
      const double t = k / 5.0;
      ParamValues v{{"l_p", 0.08 + 0.34 * t}, {"w_p", 0.04 + 0.14 * t}, {"r_c", 0.07 + 0.03 * t}};
      s.cells.push_back(
          cell("flower", v, "step " + std::to_string(k + 1), {"n", "l_p", "w_p", "r_c"}));
    }
    sheets.push_back(s);
  }
  return sheets;
}

std::string sheetSvg(const GallerySheet& sheet) {
  const double cellW = 300, cellH = 250, pad = 14, captionLine = 15, titleH = 40;
  std::vector<Drawn> drawn;
  std::size_t maxLines = 0;
  std::vector<std::vector<std::string>> captions;
  for (const GalleryCell& c : sheet.cells) {
    drawn.push_back(drawCell(c));
    captions.push_back(captionLines(c, 44));
    maxLines = std::max(maxLines, captions.back().size());
  }
  // One scale for the whole sheet, so sizes compare across cells (the blooming grows).
  double scale = 1e300;
  for (const Drawn& d : drawn) {
    const double w = std::max(1e-9, d.box.hi.x - d.box.lo.x), h = std::max(1e-9, d.box.hi.y - d.box.lo.y);
    scale = std::min(scale, std::min((cellW - 2 * pad) / w, (cellH - 2 * pad) / h));
  }
  const double cellTotalH = cellH + (maxLines + 1) * captionLine + 10;
  const int cols = std::max(1, std::min<int>(sheet.columns, int(sheet.cells.size())));
  const int rows = int((sheet.cells.size() + std::size_t(cols) - 1) / std::size_t(cols));
  const double W = cols * (cellW + pad) + pad, H = titleH + rows * (cellTotalH + pad) + pad;
  SvgDocument doc(W, H);
  doc.addRect(0, 0, W, H, "#ffffff");
  doc.addText(pad, 26, sheet.title, 17, "start", true);
  for (std::size_t i = 0; i < sheet.cells.size(); ++i) {
    const double x0 = pad + double(int(i) % cols) * (cellW + pad);
    const double y0 = titleH + double(int(i) / cols) * (cellTotalH + pad);
    const Drawn& d = drawn[i];
    doc.addRect(x0, y0, cellW, cellH, doc.style().paper);
    SvgDocument::Frame f;
    f.scale = scale;
    const Vec2 c = 0.5 * (d.box.lo + d.box.hi);
    f.origin = {x0 + 0.5 * cellW - scale * c.x, y0 + 0.5 * cellH + scale * c.y};
    if (!d.region.empty()) doc.addLoop(d.region, f, "#1e1e1e");
    doc.addPolygonSet(d.set, f);
    if (!d.guides.empty()) doc.addGuides(d.guides, f);
    double ty = y0 + cellH + captionLine;
    doc.addText(x0 + 0.5 * cellW, ty, sheet.cells[i].title, 12, "middle", true);
    for (const std::string& line : captions[i]) {
      ty += captionLine;
      doc.addText(x0 + 0.5 * cellW, ty, line, 11);
    }
  }
  return doc.str();
}

bool haveRsvgConvert() { return std::system("command -v rsvg-convert > /dev/null 2>&1") == 0; }

void renderSvgToPng(const std::filesystem::path& svg, const std::filesystem::path& png,
                    const std::filesystem::path& namedPng, const std::filesystem::path& namedSvg) {
  const std::string cmd = "rsvg-convert -b white -o " + shellQuote(png.string()) + " " +
                          shellQuote(svg.string()) + " 2>&1";
  FILE* pipe = popen(cmd.c_str(), "r");
  if (!pipe) throw Error(ErrorCode::Environment, namedPng.string() + ": cannot run rsvg-convert");
  std::string said;
  char buf[512];
  while (std::fgets(buf, sizeof buf, pipe) && said.size() < 2000) said += buf;
  if (pclose(pipe) == 0) return;
  // What rsvg-convert said, with the temporaries it was given named as the user's files.
  auto replaceAll = [&](const std::string& from, const std::string& to) {
    for (std::size_t at = said.find(from); at != std::string::npos; at = said.find(from, at + to.size()))
      said.replace(at, from.size(), to);
  };
  replaceAll(png.string(), namedPng.string());
  replaceAll(svg.string(), namedSvg.string());
  while (!said.empty() && (said.back() == '\n' || said.back() == '\r')) said.pop_back();
  throw Error(ErrorCode::IoError, namedPng.string() + ": rsvg-convert failed on " + namedSvg.string() +
                                      (said.empty() ? "" : " (" + said + ")"));
}

void writeGallery(const std::filesystem::path& dir) {
  if (!haveRsvgConvert())
    throw Error(ErrorCode::Environment,
                "gallery: rsvg-convert not found on PATH (install librsvg2-bin); it renders the "
                "PNGs from the SVGs");
  OutputSet outs;
  const std::size_t folder = outs.addFolder(dir, "gallery -o");
  auto emit = [&](const std::string& stem, const std::string& svg) {
    const std::size_t s = outs.addInFolder(folder, stem + ".svg", {".svg"}, "gallery -o");
    const std::size_t p = outs.addInFolder(folder, stem + ".png", {".png"}, "gallery -o");
    outs.writeText(s, svg);
    renderSvgToPng(outs.temporary(s), outs.temporary(p), outs.target(p), outs.target(s));
  };
  for (const pattern::PatternInfo& info : pattern::allPatterns()) {
    const geom2::PolygonSet set = pattern::buildPattern(info.id, {});
    // About 500 px across whatever the pattern's size.
    const geom2::Box2 b = geom2::bounds(set);
    const double extent = std::max(b.hi.x - b.lo.x, b.hi.y - b.lo.y);
    emit(info.id, patternToSvg(set, 500.0 / std::max(extent, 1e-6)));
  }
  for (const GallerySheet& s : gallerySheets()) emit(s.name, sheetSvg(s));
  outs.commit();
}

}  // namespace jz::io

// jianzhi patterns [--json] and jianzhi gallery -o DIR: the pattern schema and the figure
// sheets (pattern/pattern_registry.h is the single source of both).
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <optional>

#include "cli/commands.h"
#include "cli/pipeline.h"
#include "core/error.h"
#include "io/gallery.h"
#include "io/output_set.h"
#include "io/pattern_json.h"
#include "io/svg_preview.h"
#include "io/svg_reader.h"
#include "pattern/pattern_registry.h"
#include "pattern/svg_pattern.h"

namespace jz::cli {

namespace {

// `patterns --svg design.svg`: what was read, the pattern it makes, the check, a preview.
void previewSvg(const std::string& file, std::string preview, const std::vector<std::string>& params) {
  // The preview and its PNG are checked before any work and appear together or not at all.
  if (preview.empty()) preview = std::filesystem::path(file).stem().string() + ".preview.svg";
  io::OutputSet outs({file});
  const std::size_t svgOut = outs.add(preview, {".svg"}, "--preview");
  std::optional<std::size_t> pngOut;
  const std::filesystem::path png = std::filesystem::path(preview).replace_extension(".png");
  if (io::haveRsvgConvert()) pngOut = outs.add(png, {".png"}, "--preview (its PNG)");
  const pattern::SvgDesign design = io::readSvgDesign(file);
  pattern::ParamValues given;
  for (const std::string& kv : params) {
    const auto eq = kv.find('=');
    char* end = nullptr;
    const double v = eq == std::string::npos ? 0 : std::strtod(kv.c_str() + eq + 1, &end);
    if (eq == std::string::npos || eq == 0 || end == kv.c_str() + eq + 1 || *end != '\0')
      throw Error(ErrorCode::InvalidArgument, "--param: expected NAME=NUMBER, got '" + kv + "'");
    given[kv.substr(0, eq)] = v;
  }
  // The preview shows a failed check instead of refusing (unless --param check=2 asks to).
  if (!given.count("check")) given["check"] = 1;
  pattern::PatternInput in;
  in.params = pattern::resolveParams(pattern::kSvgPatternId, given);
  const pattern::ParamValues& v = in.params.values();
  in.tolerance = 0.002 * v.at("size");  // what a placement of scale 1 gets (1/500 of a unit)
  if (v.at("width") > 0) in.tolerance = 0.002 * v.at("width");
  in.svg = std::make_shared<const pattern::SvgDesign>(design);
  const pattern::SvgPatternResult r = pattern::buildSvgPatternDetailed(in);
  std::cout << file << ": " << design.shapes.size() << " filled shape" << (design.shapes.size() == 1 ? "" : "s") << "\n";
  for (const pattern::SvgShape& s : design.shapes)
    std::cout << "  " << s.name() << ": " << s.subpaths.size() << " subpath" << (s.subpaths.size() == 1 ? "" : "s")
              << ", fill-rule " << (s.fillRule == pattern::FillRule::EvenOdd ? "evenodd" : "nonzero") << "\n";
  for (const std::string& n : design.notes) std::cout << "  note: " << n << "\n";
  for (const std::string& n : r.notes) std::cout << "  note: " << n << "\n";
  std::cout << "bounds (SVG units): " << pattern::formatNumber(r.svgBounds.lo.x) << " " << pattern::formatNumber(r.svgBounds.lo.y)
            << " to " << pattern::formatNumber(r.svgBounds.hi.x) << " " << pattern::formatNumber(r.svgBounds.hi.y)
            << "; " << pattern::formatNumber(r.unitsPerSvgUnit) << " pattern units per SVG unit; anchor at SVG point "
            << pattern::formatNumber(r.svgCentre.x) << " " << pattern::formatNumber(r.svgCentre.y) << "\n";
  std::size_t holes = 0;
  for (const auto& p : r.polygons) holes += p.holes.size();
  std::cout << "pattern: " << r.polygons.size() << " pieces to cut, " << holes << " paper islands, "
            << geom2::loopCount(r.polygons) << " loops, area " << pattern::formatNumber(geom2::area(r.polygons))
            << " (pattern units)\n";
  std::cout << "check: " << r.check.summary() << (r.check.ok() ? "" : "; " + r.check.problems()) << "\n";
  outs.writeText(svgOut, io::svgPatternPreview(r, std::filesystem::path(file).filename().string()));
  if (pngOut) io::renderSvgToPng(outs.temporary(svgOut), outs.temporary(*pngOut), png, preview);
  outs.commit();
  std::cout << "wrote " << preview << "\n";
  if (pngOut) std::cout << "wrote " << png.string() << "\n";
}

}  // namespace

void addPatternsCommand(CLI::App& app) {
  auto json = std::make_shared<bool>(false);
  struct SvgOpts {
    std::string svg, preview;
    std::vector<std::string> params;
  };
  auto so = std::make_shared<SvgOpts>();
  CLI::App* cmd = app.add_subcommand("patterns", "List every pattern and its parameters, or preview an SVG design");
  cmd->add_flag("--json", *json, "Print the schema as JSON");
  cmd->add_option("--svg", so->svg, "Read this SVG design as pattern \"svg\": print what was read and the check, write a preview");
  cmd->add_option("--preview", so->preview, "Where --svg writes its preview SVG (and PNG beside it); default DESIGN.preview.svg here");
  cmd->add_option("--param", so->params, "A parameter of pattern svg for --svg, NAME=VALUE (repeatable), e.g. --param min_width=0.02");
  cmd->callback([json, so] {
    if (!so->svg.empty()) {
      previewSvg(so->svg, so->preview, so->params);
      return;
    }
    if (*json)
      std::cout << io::patternsJson().dump(2) << "\n";
    else
      std::cout << pattern::patternsText();
  });
}

void addGalleryCommand(CLI::App& app) {
  auto dir = std::make_shared<std::string>();
  CLI::App* cmd = app.add_subcommand("gallery", "Write every pattern and the paper's figure sheets as SVG and PNG");
  cmd->add_option("-o,--out", *dir, "Output folder: an existing one, or a new one (in an existing folder) that appears with its files")->required();
  cmd->callback([dir] {
    io::writeGallery(*dir);  // all files or none; checks for rsvg-convert first
    std::cout << "wrote the gallery to " << *dir << "\n";
  });
}

}  // namespace jz::cli

#pragma once
// The pattern gallery (`jianzhi gallery -o DIR`): every pattern at its defaults, and sheets that
// put the paper's figures side by side with their parameter values under each cell. SVGs are
// written by io/svg; PNGs are rendered from them by rsvg-convert (librsvg2-bin).
#include <filesystem>
#include <string>
#include <vector>

#include "pattern/pattern_registry.h"

namespace jz::io {

/// One cell of a sheet.
struct GalleryCell {
  std::string patternId;
  pattern::PatternInput input;
  std::string title;           // first caption line (bold); parameter values follow
  bool showGuides = false;     // draw the template in grey
  bool showRegion = false;     // fill the crescent-region's region dark under the cut
  int partsMask = -1;          // bit i keeps motif loop i (-1: all); for construction steps
  std::vector<std::string> captionParams;  // which values to print (empty: all)
};

struct GallerySheet {
  std::string name;   // file stem, e.g. "fig5"
  std::string title;  // printed on top
  int columns = 3;
  std::vector<GalleryCell> cells;
};

/// The sheets: fig2, fig4a, fig4b, fig5, fig6, fig7, fig13a.
std::vector<GallerySheet> gallerySheets();

/// SVG text of one sheet.
std::string sheetSvg(const GallerySheet& sheet);

/// Writes DIR/<id>.svg and DIR/<id>.png for every pattern at its defaults and
/// DIR/<sheet>.svg/.png for every sheet, all or none (io/output_set.h): DIR is an existing
/// folder, or a new one whose parent exists and which appears with its files. Throws
/// jz::Error(Environment) if rsvg-convert is not installed (before anything is made),
/// IoError if DIR cannot be used or rsvg-convert fails (leaving no new file).
void writeGallery(const std::filesystem::path& dir);

/// True if rsvg-convert is on PATH.
bool haveRsvgConvert();

/// Renders an SVG file to PNG with rsvg-convert (white background). svg and png are temporaries
/// of an io::OutputSet (which makes the result atomic), namedSvg and namedPng their targets, the
/// names messages use. Throws jz::Error(IoError) with what rsvg-convert said.
void renderSvgToPng(const std::filesystem::path& svg, const std::filesystem::path& png,
                    const std::filesystem::path& namedPng, const std::filesystem::path& namedSvg);

}  // namespace jz::io

// Whole SVG documents through the reader (io/svg_reader.h: tinyxml2, elements, attributes,
// styles, nested transforms) and the "svg" pattern (sampling, fill rules, union, scaling, the
// manufacturability check): a polygon set or a user-class jz::Error.
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <memory>
#include <string>

#include "core/error.h"
#include "core/log.h"
#include "io/svg_reader.h"
#include "pattern/pattern_registry.h"
#include "pattern/svg_pattern.h"

using namespace jz;

// Warnings (bridges below the minimum width, ...) are expected here; printing them is slow.
extern "C" int LLVMFuzzerInitialize(int*, char***) {
  jz::log::setLevel(jz::log::Level::Off);
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    auto design = std::make_shared<pattern::SvgDesign>(io::svgDesignFromText(text, "fuzz.svg"));
    pattern::PatternInput in;
    in.svg = design;
    in.params = jz::pattern::resolveParams(jz::pattern::kSvgPatternId, {{"size", 1.0}, {"check", 1}});  // check 1: warn, the polygons come back
    in.scale = 1.0;
    in.tolerance = 1e-3;
    const pattern::SvgPatternResult r = pattern::buildSvgPatternDetailed(in);
    for (const auto& p : r.polygons)
      for (const Vec2& q : p.outer)
        if (!std::isfinite(q.x) || !std::isfinite(q.y)) std::abort();
  } catch (const Error& e) {
    if (!e.isUserError()) std::abort();
  }
  return 0;
}

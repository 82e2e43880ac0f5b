#pragma once
// What a pattern is built from, and what a pattern builder returns before composition.
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "core/math.h"
#include "geom2/polygon.h"
#include "pattern/param_schema.h"

namespace jz::pattern {

struct SvgDesign;

struct PatternInput {
  ParamValues values;          // missing keys take defaults
  std::vector<Vec2> points;    // free-line control points / central line, pattern units
  geom2::Loop region;          // crescent-region: the irregular region, pattern units (a drawn
                               // region's chart outline; else `points` as a flat outline)
  double regionMargin = 0;     // crescent-region: crescents keep this from the outline, pattern units
  double tolerance = 1e-3;     // max chord deviation of curve sampling, model units
  double minFeature = 0.01;    // sliver / paper-bridge threshold, model units
  double scale = 1.0;          // placement scale, model units per pattern unit (> 0): the
                               // pattern is built with tolerance/scale and checked against
                               // minFeature/scale, so both stay model units on the surface
  std::shared_ptr<const SvgDesign> svg;  // the design of pattern "svg" (pattern/svg_design.h)
  /// Receives the findings of the manufacturability check when params.check = 1 (cut anyway,
  /// with a warning); without it they go to log::warn.
  std::vector<std::string>* warnings = nullptr;
};

/// A pattern before composition: its motif loops (may overlap; each simple) and the grey
/// template lines (for drawing only, never cut).
struct PatternBuild {
  std::vector<geom2::Loop> loops;
  std::vector<std::vector<Vec2>> guides;  // open polylines
  /// Per loop, the hole it belongs to: loops of one hole are meant to overlap and are united
  /// (the saw-tooth's teeth on its back); loops of different holes must stay apart, with paper
  /// between them. Empty: every loop is a hole of its own.
  std::vector<int> hole;
  /// Per loop, what it is, for messages ("crescent 3", "the pupil"); empty: "motif i".
  std::vector<std::string> names;
  /// Adds a loop with its name (keeps names in step with loops).
  void add(geom2::Loop loop, std::string name) {
    names.resize(loops.size());
    loops.push_back(std::move(loop));
    names.push_back(std::move(name));
  }
  [[nodiscard]] std::string nameOf(std::size_t i) const {
    return i < names.size() && !names[i].empty() ? names[i] : "motif " + std::to_string(i + 1);
  }
};

/// Everything a builder gets: resolved parameters and the input in pattern units.
struct BuildContext {
  std::string id;
  ParamValues values;       // resolved: every parameter present and in range
  const PatternInput* input = nullptr;
  double tol = 1e-3;        // tolerance in pattern units
  double minFeature = 0.01; // in pattern units
  [[nodiscard]] double operator[](const std::string& name) const;
  /// Fails unless width >= minFeature: what = e.g. "crescent width l_w".
  void requireWidth(double width, const std::string& what) const;
  /// Throws jz::Error(InvalidArgument, "pattern '<id>': <message>").
  [[noreturn]] void fail(const std::string& message) const;
};

using PatternBuilder = std::function<PatternBuild(const BuildContext&)>;

}  // namespace jz::pattern

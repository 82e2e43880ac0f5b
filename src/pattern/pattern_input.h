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

/// What a pattern is built from. Lengths are pattern units (model units at placement scale 1;
/// a placement multiplies the built pattern by its scale).
struct PatternInput {
  Params params;               // resolved (resolveParams); none: the schema's defaults
  std::vector<Vec2> points;    // free-line control points / central line
  geom2::Loop region;          // crescent-region: the irregular region (a drawn region's chart
                               // outline; else `points` as a flat outline)
  double regionMargin = 0;     // crescent-region: crescents keep this from the outline
  double tolerance = 1e-3;     // max chord deviation of curve sampling (> 0)
  double minFeature = 0.01;    // sliver / paper-bridge threshold (>= 0) unless params.min_width is given
  /// The placement's scale (model units per pattern unit): what the SVG design's check
  /// measures on the model, and what messages quote; the built pattern does not depend on it.
  double scale = 1.0;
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
  Params params;            // every parameter present and in range
  const PatternInput* input = nullptr;
  double tol = 1e-3;        // sampling tolerance
  double minFeature = 0.01; // min_width if given, else the input's minimum feature
  [[nodiscard]] double operator[](const std::string& name) const { return params[name]; }
  /// Fails unless width >= minFeature: what = e.g. "crescent width l_w".
  void requireWidth(double width, const std::string& what) const;
  /// Throws jz::Error(InvalidArgument, "pattern '<id>': <message>").
  [[noreturn]] void fail(const std::string& message) const;
};

using PatternBuilder = std::function<PatternBuild(const BuildContext&)>;

}  // namespace jz::pattern

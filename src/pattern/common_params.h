#pragma once
// Parameters that several patterns share: each is declared here once, with its
// name, unit and range, and every pattern that has it takes it from here, choosing only its
// default (and, where the pattern's own words say more, its one-line meaning). So `l_w` means
// the same and accepts the same values in every pattern, in scene files, `jianzhi patterns`,
// the viewer's sliders and animation keys, which all read the pattern's ParamSpec table.
#include <string>

#include "pattern/param_schema.h"

namespace jz::pattern::common {

/// l_w: a crescent's width across its apex, model units in [0.002, 1].
ParamSpec crescentWidth(double defaultValue, std::string meaning = "crescent width across its apex");
/// camber: a crescent's camber h_cs / base length, ratio in [0, 1].
ParamSpec camber(double defaultValue, std::string meaning = "crescent camber h_cs / l_cs");
/// gap: the paper left between two pieces, model units in [0, 0.5].
ParamSpec gap(double defaultValue, std::string meaning = "paper between the pieces");
/// l_cs: a crescent's base length, model units in [0.02, 3].
ParamSpec crescentLength(double defaultValue, std::string meaning = "crescent base length");
/// d_s: the spacing of parallel bars, model units in [0.01, 2].
ParamSpec barSpacing(double defaultValue, std::string meaning = "bar spacing");
/// theta: the direction of a radial pattern's first piece, degrees in [-360, 360].
ParamSpec direction(double defaultValue, std::string meaning = "direction of the first piece (0 = +x, 90 = up)");

/// w_t: a triangle's (tooth's) base width, model units in [0.005, 0.5].
ParamSpec toothWidth(double defaultValue, std::string meaning = "triangle base width");
/// h_t: a triangle's (tooth's) height, model units in [0.005, 1].
ParamSpec toothHeight(double defaultValue, std::string meaning = "triangle height");

/// check: the manufacturability check (pattern/piece_check.h, feature_check.h): 0 off, 1 warn
/// and cut anyway, 2 refuse (the default). Every pattern takes it.
ParamSpec check();
/// min_width: the narrowest paper bridge and hole allowed, model units (times the placement's
/// scale, like every length) in [0, 0.2]; 0 turns the width checks off. Every built-in pattern
/// takes it.
ParamSpec minWidth();

}  // namespace jz::pattern::common

#pragma once
// Numbers as they appear in messages: the shortest form with a given count of significant
// digits, as printf's %g writes it ("0.1", "12.5", "1e-07"; std::ostream's default is 6).
#include <string>

namespace jz {

/// v with at most `digits` significant digits (printf "%.*g").
std::string formatNumber(double v, int digits = 6);

}  // namespace jz

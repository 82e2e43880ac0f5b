#pragma once
// Text broken into lines of a given width, for messages shown whole in a fixed space (the
// status bar): at spaces, and between letters inside a word wider than a line. No ImGui: the
// caller measures.
#include <functional>
#include <string>
#include <vector>

namespace jz::app {

using TextMeasure = std::function<float(const std::string&)>;

/// text's lines, each no wider than width by measure (a single letter may be). The spaces a
/// line was broken at are dropped; nothing else is: joining the lines with those spaces gives
/// text back.
std::vector<std::string> wrapText(const std::string& text, float width, const TextMeasure& measure);

}  // namespace jz::app

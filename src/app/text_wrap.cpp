#include "app/text_wrap.h"

namespace jz::app {

std::vector<std::string> wrapText(const std::string& text, float width, const TextMeasure& measure) {
  std::vector<std::string> lines;
  std::string line;
  std::size_t at = 0;
  while (at <= text.size()) {
    const std::size_t space = text.find(' ', at);
    const std::size_t end = space == std::string::npos ? text.size() : space;
    std::string word = text.substr(at, end - at);
    const std::string joined = line.empty() ? word : line + " " + word;
    if (line.empty() || measure(joined) <= width) {
      line = joined;
    } else {
      lines.push_back(line);
      line = word;
    }
    // A word wider than a line alone: broken between letters.
    while (line.size() > 1 && measure(line) > width) {
      std::size_t n = line.size() - 1;
      while (n > 1 && measure(line.substr(0, n)) > width) --n;
      lines.push_back(line.substr(0, n));
      line = line.substr(n);
    }
    if (space == std::string::npos) break;
    at = space + 1;
  }
  if (!line.empty() || lines.empty()) lines.push_back(line);
  return lines;
}

}  // namespace jz::app

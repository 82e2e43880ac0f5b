#include "core/closest_name.h"

#include <algorithm>
#include <cctype>

namespace jz {
namespace {

char lower(char c) { return char(std::tolower(static_cast<unsigned char>(c))); }

// Optimal string alignment distance (Damerau-Levenshtein without repeated edits of a span).
std::size_t editDistance(std::string_view a, std::string_view b) {
  const std::size_t n = a.size(), m = b.size();
  std::vector<std::vector<std::size_t>> d(n + 1, std::vector<std::size_t>(m + 1));
  for (std::size_t i = 0; i <= n; ++i) d[i][0] = i;
  for (std::size_t j = 0; j <= m; ++j) d[0][j] = j;
  for (std::size_t i = 1; i <= n; ++i)
    for (std::size_t j = 1; j <= m; ++j) {
      const std::size_t cost = lower(a[i - 1]) == lower(b[j - 1]) ? 0 : 1;
      d[i][j] = std::min({d[i - 1][j] + 1, d[i][j - 1] + 1, d[i - 1][j - 1] + cost});
      if (i > 1 && j > 1 && lower(a[i - 1]) == lower(b[j - 2]) && lower(a[i - 2]) == lower(b[j - 1]))
        d[i][j] = std::min(d[i][j], d[i - 2][j - 2] + 1);
    }
  return d[n][m];
}

bool isPrefix(std::string_view p, std::string_view s) {
  if (p.empty() || p.size() > s.size()) return false;
  for (std::size_t i = 0; i < p.size(); ++i)
    if (lower(p[i]) != lower(s[i])) return false;
  return true;
}

}  // namespace

std::optional<std::string> closestName(std::string_view given, const std::vector<std::string>& choices) {
  std::optional<std::string> best;
  std::size_t bestD = std::size_t(-1);
  const std::size_t limit = std::max<std::size_t>(1, given.size() / 3);
  for (const std::string& c : choices) {
    if (c == given) continue;
    const std::size_t d = editDistance(given, c);
    if ((d <= limit || isPrefix(given, c)) && d < bestD) best = c, bestD = d;
  }
  return best;
}

std::string didYouMean(std::string_view given, const std::vector<std::string>& choices) {
  const auto c = closestName(given, choices);
  return c ? " (did you mean '" + *c + "'?)" : "";
}

std::string choiceList(const std::vector<std::string>& choices, const std::string& conjunction,
                       const std::string& quote) {
  std::string out;
  for (std::size_t i = 0; i < choices.size(); ++i)
    out += (i == 0 ? "" : i + 1 == choices.size() ? " " + conjunction + " " : ", ") + quote + choices[i] + quote;
  return out;
}

}  // namespace jz

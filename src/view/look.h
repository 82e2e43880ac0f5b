#pragma once
// How a cut model is drawn (`jianzhi render --look`, a scene's "look" key): plain data, so
// the scene reader (io) and the renderer (render) share it without depending on each other.
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>

namespace jz {

enum class LookStyle {
  Shaded,  // smooth-shaded paper, two-sided, no outline (what picking renders use)
  Paper,   // the paper-cut look: smooth shading, the rims of holes outlined, a distinct inside
  Flat2d,  // the projected 2D paper cut (paper Fig. 11): flat paper red over a background,
           // holes show the background
};

struct Look {
  LookStyle style = LookStyle::Shaded;
  std::filesystem::path background;  // PNG behind the model (and through holes); empty: none
  std::optional<bool> outline;       // rim outline; unset: on for paper, off otherwise
  /// Outline of the model's picture where it meets the background (its silhouette and, in
  /// flat2d where holes show the background, every cut), drawn in image space from the
  /// triangle IDs; unset: on for flat2d when outlined, off otherwise.
  std::optional<bool> silhouette;
  double thickness = 0;              // > 0: draw (and export) the solid paper shell, model units
  double creaseDeg = 40;             // smooth normals: edges bent more than this stay sharp
  bool operator==(const Look&) const = default;
};

constexpr std::string_view toString(LookStyle s) {
  switch (s) {
    case LookStyle::Shaded: return "shaded";
    case LookStyle::Paper: return "paper";
    case LookStyle::Flat2d: return "flat2d";
  }
  return "shaded";
}

inline std::optional<LookStyle> lookStyleFromString(std::string_view s) {
  for (LookStyle l : {LookStyle::Shaded, LookStyle::Paper, LookStyle::Flat2d})
    if (toString(l) == s) return l;
  return std::nullopt;
}

}  // namespace jz

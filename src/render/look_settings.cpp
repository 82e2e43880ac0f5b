#include "render/look_settings.h"

#include <algorithm>

namespace jz::render {
namespace {

glm::vec3 rgb(int r, int g, int b) { return glm::vec3(r, g, b) / 255.0f; }

bool outlined(const Look& look) { return look.outline.value_or(look.style == LookStyle::Paper); }

bool silhouetted(const Look& look) {
  return look.silhouette.value_or(look.style == LookStyle::Flat2d && outlined(look));
}

// In flat2d every hole shows the background, so the silhouette outline draws the cuts too;
// the rim lines on top would draw them twice (and their pixels would move the border).
bool rimLines(const Look& look) {
  return outlined(look) && !(look.style == LookStyle::Flat2d && silhouetted(look));
}

}  // namespace

RenderOptions renderOptionsFor(const Look& look, int heightPx) {
  RenderOptions o;
  PaperShading& s = o.shading;
  s.outline = rimLines(look);
  o.silhouetteOutline = silhouetted(look);
  s.outlineWidthPx = std::max(1.5f, 2.0f * float(heightPx) / 720.0f);
  switch (look.style) {
    case LookStyle::Shaded:
      break;
    case LookStyle::Paper:
      // The inside is a deep wine, much darker than any lit front, and the cut edge gold
      // (it stands out against the red front, the dark inside and a pale background alike),
      // so a hole reads as a hole even where it is small.
      s.back = rgb(74, 8, 22);  // #4A0816
      s.ambient = 0.25f;
      break;
    case LookStyle::Flat2d:
      s.unlit = true;
      s.hideBackFaces = true;
      s.outlineColour = rgb(58, 0, 12);  // a dark line around each cut, #3A000C
      break;
  }
  return o;
}

UploadOptions uploadOptionsFor(const Look& look) {
  UploadOptions u;
  u.creaseDeg = look.creaseDeg;
  u.normals = look.style != LookStyle::Flat2d;  // unlit: no normals needed
  u.rimEdges = rimLines(look);
  return u;
}

}  // namespace jz::render

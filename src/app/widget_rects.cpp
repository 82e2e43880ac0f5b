#include "app/widget_rects.h"

#include <algorithm>
#include <cmath>

namespace jz::app {

bool isVisible(const WidgetRect& r) {
  // Where a click lands (its middle row) is inside the window's visible part.
  if (!(r.visibleMax.y > r.visibleMin.y)) return true;
  const double y = r.min.y + r.height / 2;
  return y >= r.visibleMin.y && y <= r.visibleMax.y;
}

double scrollTowards(const WidgetRect& r) { return r.min.y + r.height / 2 < r.visibleMin.y ? 1 : -1; }

Vec2 buttonClickPoint(const WidgetRect& r) { return r.min + Vec2(r.frameWidth / 2, r.height / 2); }

Vec2 sliderClickPoint(const WidgetRect& r, double value, double grabMinSize) {
  Vec2 at = buttonClickPoint(r);
  const double pad = 2;
  double t = r.logarithmic ? std::log(value / r.lo) / std::log(r.hi / r.lo) : (value - r.lo) / (r.hi - r.lo);
  t = std::clamp(t, 0.0, 1.0);
  at.x = r.min.x + pad + grabMinSize / 2 + t * (r.frameWidth - 2 * pad - grabMinSize);
  return at;
}

}  // namespace jz::app

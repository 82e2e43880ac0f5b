#include "pattern/star.h"

#include <cmath>

namespace jz::pattern {

Vec2 starAxis(const StarTemplate& t, int k) {
  const double a = t.rotation + 2.0 * kPi * k / t.n;
  return {std::cos(a), std::sin(a)};
}

std::vector<Bar> starSlots(const StarTemplate& t) {
  std::vector<Bar> slots;
  for (int k = 0; k < t.n; ++k) {
    const Vec2 d = starAxis(t, k);
    slots.push_back({t.distance * d, (t.distance + t.length) * d});
  }
  return slots;
}

}  // namespace jz::pattern

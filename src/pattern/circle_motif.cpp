#include "pattern/circle_motif.h"

#include <algorithm>
#include <cmath>

#include "core/error.h"

namespace jz::pattern {

int circleSides(double radius, double tol) {
  JZ_ASSERT(radius > 0 && tol > 0, "circle needs r > 0 and tol > 0");
  if (tol >= radius) return 8;
  const double n = std::ceil(kPi / std::acos(1.0 - tol / radius));
  return int(std::clamp(n, 8.0, 100000.0));
}

geom2::Loop circleMotif(const Vec2& centre, double radius, double tol) {
  const int n = circleSides(radius, tol);
  geom2::Loop loop;
  loop.reserve(std::size_t(n));
  for (int i = 0; i < n; ++i) {
    const double a = 2 * kPi * i / n;
    loop.push_back(centre + radius * Vec2(std::cos(a), std::sin(a)));
  }
  return loop;
}

}  // namespace jz::pattern

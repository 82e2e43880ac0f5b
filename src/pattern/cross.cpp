#include "pattern/cross.h"

#include "core/error.h"
#include "pattern/crescent.h"

namespace jz::pattern {

std::vector<geom2::Loop> rotated(std::vector<geom2::Loop> loops, double angle) {
  if (angle == 0.0) return loops;
  for (geom2::Loop& l : loops)
    for (Vec2& v : l) v = rotate2(v, angle);
  return loops;
}

std::vector<geom2::Loop> crossCrescents(const CrossTemplate& t, double lineWidth, double gap,
                                        double tol) {
  JZ_ASSERT(t.width > gap, "cross template: w_e must exceed the horn gap");
  const double half = 0.5 * t.length, y = 0.5 * gap;
  const double h = 0.5 * t.width - y;  // skeleton apex at the end of the w_e line
  std::vector<geom2::Loop> loops;
  loops.push_back(crescentOnSegment({-half, y}, {half, y}, h, lineWidth, tol));    // bulges up
  loops.push_back(crescentOnSegment({half, -y}, {-half, -y}, h, lineWidth, tol));  // bulges down
  return rotated(std::move(loops), t.rotation);
}

std::vector<std::vector<Vec2>> crossGuides(const CrossTemplate& t) {
  std::vector<std::vector<Vec2>> g{{{-0.5 * t.length, 0}, {0.5 * t.length, 0}},
                                   {{0, -0.5 * t.width}, {0, 0.5 * t.width}}};
  for (auto& line : g)
    for (Vec2& v : line) v = rotate2(v, t.rotation);
  return g;
}

}  // namespace jz::pattern

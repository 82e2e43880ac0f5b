#include "scene/growth_cap.h"

#include <cmath>
#include <string>

namespace jz::scene {

bool GrowthCap::exceeded(const surface::Region& region) {
  return surface::regionArea(mesh_, region.faces) > maxArea();
}

double GrowthCap::maxArea() {
  if (!(modelArea_ > 0))
    for (std::size_t f = 0; f < mesh_.faceCount(); ++f)
      if (!mesh_.isDeleted(surface::FaceId(f))) modelArea_ += mesh_.faceArea(surface::FaceId(f));
  return kMaxGrownShare * modelArea_;
}

std::string GrowthCap::why() {
  return "a larger region would cover more than " + std::to_string(int(std::lround(100 * kMaxGrownShare))) +
         "% of the model: scale the pattern down";
}

std::string GrowthCap::pastBudget(std::size_t lastFaces, double areaGrowth, const std::string& setting) const {
  const double next = double(lastFaces) * areaGrowth;
  if (!(next > double(faceBudget_))) return {};
  return "the next region (" + setting + ", about " + std::to_string(std::llround(next)) +
         " faces) is past automatic growth's bound of " + std::to_string(faceBudget_) + " faces: set " + setting +
         " to chart it, or scale the pattern down";
}

}  // namespace jz::scene

#pragma once
// How far a region may grow so that a pattern fits (§4.1's k grown by 1.5x, a strip widened):
// not past a share of the model's surface, for every region kind alike.
#include <string>

#include "scene/place_pattern.h"
#include "surface/region.h"

namespace jz::scene {

class GrowthCap {
 public:
  /// The model's area is options.modelArea, or summed from the mesh the first time a grown
  /// region is measured (O(mesh), once).
  GrowthCap(const surface::Mesh& mesh, const PlaceOptions& options) : mesh_(mesh), modelArea_(options.modelArea) {}

  /// True when `region` covers more than kMaxGrownShare of the model: growth stops there.
  [[nodiscard]] bool exceeded(const surface::Region& region);

  /// The area past which a region is exceeded (kMaxGrownShare of the model's).
  [[nodiscard]] double maxArea();

  /// What the refusal appends to the last region's problem.
  [[nodiscard]] static std::string why();

 private:
  const surface::Mesh& mesh_;
  double modelArea_;
};

}  // namespace jz::scene

#pragma once
// How far a region may grow so that a pattern fits (§4.1's k grown by 1.5x, a strip widened):
// not past a share of the model's surface, and not past PlaceOptions::growFaceBudget faces,
// for every region kind alike.
#include <string>

#include "scene/place_pattern.h"
#include "surface/region.h"

namespace jz::scene {

class GrowthCap {
 public:
  /// The model's area is options.modelArea, or summed from the mesh the first time a grown
  /// region is measured (O(mesh), once).
  GrowthCap(const surface::Mesh& mesh, const PlaceOptions& options)
      : mesh_(mesh), modelArea_(options.modelArea), faceBudget_(options.growFaceBudget) {}

  /// True when `region` covers more than kMaxGrownShare of the model: growth stops there.
  [[nodiscard]] bool exceeded(const surface::Region& region);

  /// The area past which a region is exceeded (kMaxGrownShare of the model's).
  [[nodiscard]] double maxArea();

  /// What the refusal appends to the last region's problem.
  [[nodiscard]] static std::string why();

  /// The work bound, before a region is grown: its faces come about with its area, so the
  /// next region of a region of lastFaces faces grown by `areaGrowth` (1.5^2 for a circle's
  /// k, 1.25 for a strip's width) has about lastFaces * areaGrowth. Empty while that is within
  /// the budget; past it growth stops, and this is what the refusal appends, naming the next
  /// region as the user would ask for it (setting: "region.k = 2.25"). The first region
  /// (lastFaces 0) is never past it.
  [[nodiscard]] std::string pastBudget(std::size_t lastFaces, double areaGrowth, const std::string& setting) const;

 private:
  const surface::Mesh& mesh_;
  double modelArea_;
  std::size_t faceBudget_;
};

}  // namespace jz::scene

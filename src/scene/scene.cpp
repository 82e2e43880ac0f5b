#include "scene/scene.h"

namespace jz::scene {

std::string_view toString(RegionMode m) {
  switch (m) {
    case RegionMode::Circle: return "circle";
    case RegionMode::Strip: return "strip";
    case RegionMode::Boundary: return "boundary";
  }
  return "?";
}

std::string_view toString(RegionDistance d) {
  switch (d) {
    case RegionDistance::ModeDefault: return "";
    case RegionDistance::Euclidean: return "euclidean";
    case RegionDistance::Geodesic: return "geodesic";
  }
  return "?";
}

std::string_view toString(MirrorPlaneKind k) {
  switch (k) {
    case MirrorPlaneKind::Auto: return "auto";
    case MirrorPlaneKind::Principal: return "principal";
    case MirrorPlaneKind::Given: return "given";
  }
  return "?";
}

std::optional<RegionMode> regionModeNamed(std::string_view name) {
  for (RegionMode m : {RegionMode::Circle, RegionMode::Strip, RegionMode::Boundary})
    if (toString(m) == name) return m;
  return std::nullopt;
}

std::optional<RegionDistance> regionDistanceNamed(std::string_view name) {
  for (RegionDistance d : {RegionDistance::Euclidean, RegionDistance::Geodesic})
    if (toString(d) == name) return d;
  return std::nullopt;
}

std::optional<MirrorPlaneKind> mirrorPlaneNamed(std::string_view name) {
  for (MirrorPlaneKind k : {MirrorPlaneKind::Auto, MirrorPlaneKind::Principal, MirrorPlaneKind::Given})
    if (toString(k) == name) return k;
  return std::nullopt;
}

}  // namespace jz::scene

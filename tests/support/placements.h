#pragma once
// Placements and anchors the tests and the benchmarks build their scenes from (bench/ links
// this library too, so both draw the same random scenes from the same seeds).
#include <random>
#include <string>

#include "core/math.h"
#include "scene/scene.h"
#include "surface/mesh.h"

namespace jz::test {

/// A placement of pattern at scale (default parameters, no rotation, circle region).
scene::Placement placementOf(const std::string& pattern, double scale);

/// The anchor at the centre of the face of a unit sphere toward dir (any length).
scene::SurfaceAnchor anchorToward(const surface::Mesh& sphere, const Vec3& dir);

/// A random placement: one of six patterns (eye1, circular, flower, nose, mouth, eye2), any
/// rotation, scale diag * (minScale + scaleSpan * u) with u uniform in [0, 1).
scene::Placement randomPlacement(std::mt19937& rng, double diag, double minScale, double scaleSpan);

}  // namespace jz::test

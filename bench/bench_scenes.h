#pragma once
// Scenes for the benchmarks: a circular pattern on icospheres of a chosen size, and on the 75k-face bunny (JZ_SHARED_MESHES/cgal_bunny00.obj): random
// placements that cut, and placements that cannot be cut after their regions grow. The same
// seeds give the same scenes in every benchmark program.
#include <random>
#include <vector>

#include "scene/scene.h"
#include "surface/mesh.h"

namespace jz::bench {

/// CPU milliseconds of this process, all its threads (the chart policy computes one fold-free
/// chart on a second thread; on a shared machine the wall clock counts others' work too).
double cpuMs();

/// bench::icosphere(faces) as a mesh.
surface::Mesh sphereMesh(std::size_t faces);

/// The face of the unit sphere nearest (0.013, 0.021, 1): the anchor of the sphere benchmarks.
surface::FaceId topFace(const surface::Mesh& m);

/// A `circular` placement (default parameters) scaled to the given radius in model units.
scene::Placement circularOfRadius(double radius);

/// The bunny, loaded once; nullptr where JZ_SHARED_MESHES does not hold it (benchmarks skip).
const surface::Mesh* bunnyMesh();

/// The benchmarks' random placement: test::randomPlacement (tests/support/placements.h) at
/// 2-5% of diag.
scene::Placement randomPlacement(std::mt19937& rng, double diag);

/// Appends random placements (and their anchors) to s until it has n, keeping only those that
/// cut (keep-going engine).
void randomScene(const surface::Mesh& m, std::size_t n, std::mt19937& rng, scene::Scene& s,
                 std::vector<scene::SurfaceAnchor>& anchors);

/// Appends n placements that cannot be cut: random placements at 8-18% of diag whose region
/// the chart policy refuses after growing ("does not fit its surface region", "is not a disk").
void failingPlacements(const surface::Mesh& m, std::size_t n, std::mt19937& rng, scene::Scene& s,
                       std::vector<scene::SurfaceAnchor>& anchors);

}  // namespace jz::bench

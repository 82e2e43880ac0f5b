#pragma once
// Generated meshes for tests and benchmarks: a flat grid (known areas, LSCM must return a
// similarity of it) and a subdivided icosahedron sphere (meshes of 10k..1M+ faces).
#include "surface/mesh.h"

namespace jz::surface {

/// Square grid of n x n cells (2 n^2 triangles) spanning [-size/2, size/2]^2 in the z = 0
/// plane, normal +z. jitter > 0 moves interior vertices pseudo-randomly by up to
/// jitter * cell size (deterministic), so edges don't line up with pattern axes.
Mesh makeGrid(int n, double size, double jitter = 0.0);

/// Torus around the z axis: ring radius R, tube radius r, n x m quads split in two (genus 1:
/// regions that reach around its hole are not disks).
Mesh makeTorus(double R, double r, int n, int m);

/// Unit-radius sphere: icosahedron subdivided `level` times (20 * 4^level faces).
Mesh makeIcosphere(int level, double radius = 1.0);

/// Sphere (times radius) from an icosahedron whose edges are cut into `frequency` parts:
/// 20 * frequency^2 faces (any size, for benchmarks), counter-clockwise seen from outside,
/// vertices shared; face order: the icosahedron's faces, each row by row.
Mesh makeGeodesicSphere(int frequency, double radius = 1.0);

}  // namespace jz::surface

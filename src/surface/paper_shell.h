#pragma once
// Paper thickness (the paper's B1 idea): the cut surface solidified into a shell. The surface
// is kept as the outside, an inner layer is offset by the thickness against the vertex
// normals, and every boundary edge (each rim of a hole, the border of an open sheet) gets a
// wall of two triangles joining the layers. A closed, consistently oriented manifold input
// gives two closed layers; an input with holes gives one closed solid whose holes are
// tunnels. No GPU; the result can be written like any mesh.
#include "surface/mesh.h"

namespace jz::surface {

struct ShellOptions {
  double thickness = 0.01;  // model units, > 0
  /// Creases: the inner layer moves along the angle-weighted vertex normal, so at a sharp
  /// edge the wall is thinner than `thickness` by cos(half the bend); this keeps one inner
  /// vertex per outer vertex, which is what keeps the shell manifold.
};

/// The shell of mesh (live faces only). Vertices: 2 V (outer layer = mesh's vertices, then
/// their offset copies); faces: 2 F + 2 * boundary edges, in this order: the outer layer
/// (mesh's live faces in order), the inner layer (same order, reversed), the walls.
/// Thickness beyond the local feature size (half a narrow bridge, a sharp inner bend) makes
/// the inner layer cross itself; the topology stays closed and manifold regardless.
/// Throws jz::Error(InvalidArgument) for thickness <= 0 or not finite.
surface::Mesh paperShell(const surface::Mesh& mesh, const ShellOptions& options = {});

}  // namespace jz::surface

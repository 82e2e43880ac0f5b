#pragma once
// The cut mesh as a file, the one way `apply -o`, the viewer's export and the Python module's
// `Session.export` write it: the same bytes for the same mesh and look.
#include <filesystem>

#include "surface/mesh.h"

namespace jz::output {

/// Writes mesh by extension: .obj/.ply (io/mesh_io.h), .gltf/.glb (io/gltf_writer.h, smooth
/// normals across edges below creaseDeg); with thickness > 0 the paper shell of mesh instead
/// (surface/paper_shell.h). Throws jz::Error(InvalidArgument) naming the path for another extension.
void writeCutMesh(const std::filesystem::path& path, const surface::Mesh& mesh, double thickness = 0,
                  double creaseDeg = 40);

}  // namespace jz::output

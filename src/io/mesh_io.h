#pragma once
// Mesh files through OpenMesh: read OBJ, PLY, OFF, STL (polygons are triangulated on load),
// write OBJ and PLY (atomically, full double precision; see writeMesh for why not OpenMesh).
#include <filesystem>

#include "surface/mesh.h"

namespace jz::io {

struct MeshReadInfo {
  std::size_t skippedFaces = 0;  // faces OpenMesh could not add (non-manifold, repeated vertex)
};

/// Throws jz::Error(IoError) if the file is missing/unreadable, ParseError if OpenMesh cannot
/// parse it or it has no faces; the message starts with the file name.
surface::Mesh readMesh(const std::filesystem::path& path, MeshReadInfo* info = nullptr);

/// Writes .obj or .ply (chosen by extension); throws InvalidArgument for other extensions.
void writeMesh(const std::filesystem::path& path, const surface::Mesh& mesh);

}  // namespace jz::io

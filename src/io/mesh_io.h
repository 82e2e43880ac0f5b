#pragma once
// Mesh files: read OBJ (our strict reader, io/obj_reader.h, full double precision), PLY, OFF
// and STL (OpenMesh's parsers, checked afterwards); polygons are fanned into triangles.
// Nothing is dropped or merged: every face of the file becomes a face of the mesh
// (surface/input_mesh.h), defects are reported. Writes OBJ and PLY atomically at full double
// precision, welded back to the input's vertices (see writeMesh).
#include <filesystem>
#include <string>
#include <string_view>

#include "surface/mesh.h"
#include "surface/mesh_defects.h"
#include "surface/mesh_repair.h"

namespace jz::io {

struct MeshReadOptions {
  /// Repair the mesh as read (surface/mesh_repair.h) before building it: a clean file gives
  /// the same mesh as without; the defects below are then what repair left.
  bool repair = false;
  /// readMesh warns about defects and repairs (the repair command prints them itself).
  bool log = true;
};

struct MeshReadInfo {
  surface::MeshDefects defects;   // as read, or left by repair (vertex and face numbers of the mesh built, 0-based)
  bool repaired = false;          // MeshReadOptions::repair was set
  surface::MeshRepairReport repair;  // what repair changed (input numbers) and left
  std::size_t splitVertices = 0;  // copies made so the half-edge mesh holds every face
  std::size_t inputVertices = 0, inputFaces = 0;  // faces after fanning polygons
  std::size_t inwardComponents = 0;  // closed components wound inside out (normals point in)
};

/// Throws jz::Error(IoError) if the file is missing/unreadable, ParseError if it cannot be
/// parsed, has no faces, a coordinate that is not a finite number or a face index out of
/// range; the message starts with the file name (and ":LINE" for OBJ). Defects and closed
/// components wound inside out are logged as a warning (the defects' list at -v) and
/// returned in *info.
/// With options.repair the mesh is repaired first (warned as a summary, listed at -v).
surface::Mesh readMesh(const std::filesystem::path& path, MeshReadInfo* info = nullptr,
                       const MeshReadOptions& options = {});

/// The same from bytes in memory: ext is ".obj", ".ply", ".off" or ".stl"; name is what error
/// messages call the file. Logs nothing (readMesh does). For readers of other sources and fuzzing.
surface::Mesh parseMesh(std::string_view bytes, const std::string& ext, const std::string& name,
                        MeshReadInfo* info = nullptr, const MeshReadOptions& options = {});

/// Mesh extensions readMesh accepts / writeMesh writes (lower case, with the dot).
bool isReadableMeshExtension(const std::string& ext);
bool isWritableMeshExtension(const std::string& ext);

/// Writes .obj or .ply (chosen by extension); throws InvalidArgument for other extensions.
/// Split copies of input vertices are welded back (surface::weldedGeometry), so a mesh read and
/// written unchanged has the same vertices, in the same order, shared by the same faces.
void writeMesh(const std::filesystem::path& path, const surface::Mesh& mesh);

}  // namespace jz::io

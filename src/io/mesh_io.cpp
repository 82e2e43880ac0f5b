// MeshIO.hh must come before the mesh kernel so OpenMesh registers its readers/writers.
#include <OpenMesh/Core/IO/MeshIO.hh>

#include "io/mesh_io.h"

#include <algorithm>
#include <fstream>
#include <iostream>
#include <sstream>

#include "core/error.h"
#include "io/atomic_file.h"
#include "surface/mesh_impl.h"
#include "surface/om_messages.h"

namespace jz::io {
namespace {

std::string lowerExtension(const std::filesystem::path& path) {
  std::string ext = path.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return std::tolower(c); });
  return ext;
}

}  // namespace

surface::Mesh readMesh(const std::filesystem::path& path, MeshReadInfo* info) {
  const std::string name = path.string();
  std::error_code ec;
  if (!std::filesystem::exists(path, ec))
    throw Error(ErrorCode::IoError, name + ": no such file");
  if (std::filesystem::is_directory(path, ec))
    throw Error(ErrorCode::IoError, name + ": is a folder, not a mesh file");
  const std::string ext = lowerExtension(path);
  if (ext != ".obj" && ext != ".ply" && ext != ".off" && ext != ".stl")
    throw Error(ErrorCode::ParseError,
                name + ": unsupported mesh format '" + ext + "' (expected .obj, .ply, .off or .stl)");
  {
    std::ifstream f(path);
    if (!f) throw Error(ErrorCode::IoError, name + ": cannot open for reading");
  }
  surface::Mesh mesh;
  surface::OmMesh& om = mesh.impl().om;
  surface::CaptureOmErr capture;
  OpenMesh::IO::Options opt;
  const bool ok = OpenMesh::IO::read_mesh(om, name, opt, /*clear=*/true);
  const std::string messages = capture.text();
  if (!ok)
    throw Error(ErrorCode::ParseError,
                name + ": not a readable " + ext.substr(1) + " mesh" +
                    (messages.empty() ? "" : " (" + messages + ")"));
  if (om.n_faces() == 0)
    throw Error(ErrorCode::ParseError, name + ": contains no faces" +
                                           (messages.empty() ? "" : " (" + messages + ")"));
  // OpenMesh may have kept vertices of faces it rejected; count complaints for the caller.
  std::size_t skipped = 0;
  for (std::size_t pos = messages.find("complex"); pos != std::string::npos;
       pos = messages.find("complex", pos + 1))
    ++skipped;
  if (info) info->skippedFaces = skipped;
  for (auto v : om.vertices()) {
    const auto& p = om.point(v);
    if (!std::isfinite(p[0]) || !std::isfinite(p[1]) || !std::isfinite(p[2]))
      throw Error(ErrorCode::ParseError,
                  name + ": vertex " + std::to_string(v.idx() + 1) + " has a non-finite coordinate");
  }
  return mesh;
}

void writeMesh(const std::filesystem::path& path, const surface::Mesh& mesh) {
  // OpenMesh 9's writers narrow positions to float (BaseExporter::point is a Vec3f), which
  // would move every vertex of the input on a round trip; both formats are simple enough to
  // write here with 17 significant digits, so untouched vertices stay bit-identical. Reading
  // stays with OpenMesh.
  const std::string ext = lowerExtension(path);
  if (ext != ".obj" && ext != ".ply")
    throw Error(ErrorCode::InvalidArgument,
                path.string() + ": can only write .obj or .ply, not '" + ext + "'");
  std::ostringstream os;
  os.precision(17);
  const auto positions = mesh.positions();
  const auto tris = mesh.triangles();
  if (ext == ".obj") {
    os << "# jianzhi cut mesh\n# " << positions.size() << " vertices, " << tris.size() << " faces\n";
    for (const Vec3& p : positions) os << "v " << p.x << ' ' << p.y << ' ' << p.z << '\n';
    for (const auto& t : tris) os << "f " << t[0] + 1 << ' ' << t[1] + 1 << ' ' << t[2] + 1 << '\n';
  } else {
    os << "ply\nformat ascii 1.0\ncomment jianzhi cut mesh\nelement vertex " << positions.size()
       << "\nproperty double x\nproperty double y\nproperty double z\nelement face " << tris.size()
       << "\nproperty list uchar int vertex_indices\nend_header\n";
    for (const Vec3& p : positions) os << p.x << ' ' << p.y << ' ' << p.z << '\n';
    for (const auto& t : tris) os << "3 " << t[0] << ' ' << t[1] << ' ' << t[2] << '\n';
  }
  writeTextAtomically(path, os.str());
}

}  // namespace jz::io

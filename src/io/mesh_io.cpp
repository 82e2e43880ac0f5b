// MeshIO.hh must come before the mesh kernel so OpenMesh registers its readers/writers.
#include <OpenMesh/Core/IO/MeshIO.hh>

#include "io/mesh_io.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>

#include "core/error.h"
#include "core/log.h"
#include "io/atomic_file.h"
#include "io/obj_reader.h"
#include "io/openmesh_precheck.h"
#include "surface/input_mesh.h"
#include "surface/mesh_impl.h"
#include "surface/om_messages.h"
#include "surface/topology.h"

namespace jz::io {
namespace {

std::string lowerExtension(const std::filesystem::path& path) {
  std::string ext = path.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return std::tolower(c); });
  return ext;
}

// Collects what OpenMesh's PLY/OFF/STL parsers read, before any half-edge logic can drop or
// split it. The scratch mesh behind ImporterT only gives the parsers valid handles.
class RawImporter : public OpenMesh::IO::ImporterT<surface::OmMesh> {
 public:
  RawImporter(surface::OmMesh& scratch, std::size_t fileBytes) : ImporterT(scratch), cap_(fileBytes) {}
  // Headers (OFF, PLY) ask for room up front; every element takes at least one byte of the
  // file, so no honest file needs more than its size (a negative count read as unsigned does).
  void reserve(unsigned int nV, unsigned int nE, unsigned int nF) override {
    const auto clamp = [&](unsigned int n) { return unsigned(std::min<std::size_t>(n, cap_)); };
    ImporterT::reserve(clamp(nV), clamp(nE), clamp(nF));
  }
  OpenMesh::VertexHandle add_vertex(const OpenMesh::Vec3f& p) override {
    raw.positions.push_back({p[0], p[1], p[2]});
    return ImporterT::add_vertex(p);
  }
  OpenMesh::VertexHandle add_vertex(const OpenMesh::Vec3d& p) override {
    raw.positions.push_back({p[0], p[1], p[2]});
    return ImporterT::add_vertex(p);
  }
  OpenMesh::VertexHandle add_vertex() override {
    raw.positions.push_back(Vec3(0));
    return ImporterT::add_vertex();
  }
  void set_point(OpenMesh::VertexHandle vh, const OpenMesh::Vec3f& p) override {
    if (vh.is_valid() && std::size_t(vh.idx()) < raw.positions.size())
      raw.positions[std::size_t(vh.idx())] = {p[0], p[1], p[2]};
    ImporterT::set_point(vh, p);
  }
  OpenMesh::FaceHandle add_face(const std::vector<OpenMesh::VertexHandle>& corners) override {
    ++faces;
    for (const auto& vh : corners)
      if (!vh.is_valid() || std::size_t(vh.idx()) >= raw.positions.size()) {
        if (badFace < 0) {
          badFace = int(faces);
          badIndex = vh.idx();
        }
        return OpenMesh::FaceHandle();
      }
    if (corners.size() < 3 && badFace < 0) {
      badFace = int(faces);
      badIndex = -2;
    }
    for (std::size_t k = 1; k + 1 < corners.size(); ++k)
      raw.triangles.push_back({corners[0].idx(), corners[k].idx(), corners[k + 1].idx()});
    return OpenMesh::FaceHandle();
  }
  RawMesh raw;
  std::size_t faces = 0;
  int badFace = -1, badIndex = 0;

 private:
  std::size_t cap_;
};

// Binary STL: an 80-byte header, a triangle count, 50 bytes per triangle. OpenMesh tells the
// two forms apart only when it opens the file itself.
bool isBinaryStl(std::string_view bytes) {
  if (bytes.size() < 84) return false;
  std::uint32_t n = 0;
  for (int k = 0; k < 4; ++k) n |= std::uint32_t(static_cast<unsigned char>(bytes[80 + k])) << (8 * k);
  return bytes.size() == 84 + std::uint64_t(n) * 50;
}

RawMesh parseWithOpenMesh(std::string_view bytes, const std::string& ext, const std::string& name) {
  surface::OmMesh scratch;
  RawImporter importer(scratch, bytes.size());
  OpenMesh::IO::Options opt;
  if (ext == ".stl" && isBinaryStl(bytes)) opt += OpenMesh::IO::Options::Binary;
  // OpenMesh checks a format's signature only when it opens a file itself, and trusts every
  // count it reads: the file's structure is checked first (io/openmesh_precheck.h).
  if (ext == ".off") checkOffStructure(bytes, name);
  else if (ext == ".ply") checkPlyStructure(bytes, name);
  std::istringstream is{std::string(bytes), std::ios::binary};
  surface::CaptureOmErr capture;
  bool ok = false;
  try {
    ok = OpenMesh::IO::IOManager().read(is, ext.substr(1), importer, opt);
  } catch (const std::exception& e) {  // e.g. bad_alloc for a header that claims 10^12 vertices
    throw Error(ErrorCode::ParseError, name + ": not a readable " + ext.substr(1) + " mesh (" + e.what() + ")");
  }
  const std::string messages = capture.text();
  if (!ok)
    throw Error(ErrorCode::ParseError, name + ": not a readable " + ext.substr(1) + " mesh" +
                                           (messages.empty() ? "" : " (" + messages + ")"));
  if (importer.badFace >= 0) {
    if (importer.badIndex == -2)
      throw Error(ErrorCode::ParseError, name + ": face " + std::to_string(importer.badFace) +
                                             " has fewer than 3 vertices");
    throw Error(ErrorCode::ParseError,
                name + ": face " + std::to_string(importer.badFace) + " refers to vertex " +
                    std::to_string(importer.badIndex) + ", but the file has " +
                    std::to_string(importer.raw.positions.size()) + " vertices (numbered from 0)");
  }
  return std::move(importer.raw);
}

}  // namespace

bool isReadableMeshExtension(const std::string& ext) {
  return ext == ".obj" || ext == ".ply" || ext == ".off" || ext == ".stl";
}
bool isWritableMeshExtension(const std::string& ext) { return ext == ".obj" || ext == ".ply"; }

surface::Mesh parseMesh(std::string_view bytes, const std::string& ext, const std::string& name,
                        MeshReadInfo* info, const MeshReadOptions& options) {
  if (!isReadableMeshExtension(ext))
    throw Error(ErrorCode::ParseError,
                name + ": unsupported mesh format '" + ext + "' (expected .obj, .ply, .off or .stl)");
  RawMesh raw = ext == ".obj" ? parseObj(bytes, name) : parseWithOpenMesh(bytes, ext, name);
  if (raw.triangles.empty()) throw Error(ErrorCode::ParseError, name + ": contains no faces");
  for (std::size_t v = 0; v < raw.positions.size(); ++v) {
    const Vec3& p = raw.positions[v];
    if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z))
      throw Error(ErrorCode::ParseError,
                  name + ": vertex " + std::to_string(v) + " has a coordinate that is not a finite number");
  }
  for (const auto& t : raw.triangles)  // the readers check; this keeps buildInputMesh's precondition local
    for (int i : t)
      if (i < 0 || std::size_t(i) >= raw.positions.size())
        throw Error(ErrorCode::ParseError, name + ": face index out of range");
  const std::size_t fileVertices = raw.positions.size(), fileFaces = raw.triangles.size();
  surface::MeshRepairReport repair;
  if (options.repair) {
    try {
      repair = surface::repairMesh(raw.positions, raw.triangles);
    } catch (const Error& e) {
      throw Error(e.code(), name + ": " + e.what());
    }
  }
  surface::InputMeshReport report;
  surface::Mesh mesh = surface::buildInputMesh(raw.positions, raw.triangles, &report);
  if (info) {
    info->defects = std::move(report.defects);
    info->splitVertices = report.splitVertices;
    info->inputVertices = fileVertices;
    info->inputFaces = fileFaces;
    info->inwardComponents = surface::inwardClosedComponents(raw.positions, raw.triangles);
    info->repaired = options.repair;
    info->repair = std::move(repair);
  }
  return mesh;
}

surface::Mesh readMesh(const std::filesystem::path& path, MeshReadInfo* info, const MeshReadOptions& options) {
  const std::string name = path.string();
  std::error_code ec;
  if (!std::filesystem::exists(path, ec)) throw Error(ErrorCode::IoError, name + ": no such file");
  if (std::filesystem::is_directory(path, ec))
    throw Error(ErrorCode::IoError, name + ": is a folder, not a mesh file");
  const std::string ext = lowerExtension(path);
  if (!isReadableMeshExtension(ext))
    throw Error(ErrorCode::ParseError,
                name + ": unsupported mesh format '" + ext + "' (expected .obj, .ply, .off or .stl)");
  std::ifstream f(path, std::ios::binary);
  if (!f) throw Error(ErrorCode::IoError, name + ": cannot open for reading");
  std::string bytes((std::istreambuf_iterator<char>(f)), std::istreambuf_iterator<char>());
  if (f.bad()) throw Error(ErrorCode::IoError, name + ": read failed");
  MeshReadInfo local;
  MeshReadInfo& r = info ? *info : local;
  surface::Mesh mesh = parseMesh(bytes, ext, name, &r, options);
  if (!options.log) return mesh;
  if (r.repaired && r.repair.changed()) {
    log::warn(name, ": repaired: ", r.repair.summary(), " (-v lists where)");
    log::info(name, ": repairs (vertex and face numbers of the file, from 1):\n", r.repair.listing());
  }
  if (!r.defects.empty() && r.repaired) {
    std::vector<Vec3> positions;
    std::vector<std::array<int, 3>> tris;
    surface::weldedGeometry(mesh, positions, tris);
    log::warn(name, ": repair left ", r.defects.summary(), " (a cut that touches them is refused; -v lists where)");
    log::info(name, ": left after repair (numbers of the repaired mesh, from 1):\n",
              r.repair.leftListing(positions, tris));
  } else if (!r.defects.empty()) {
    log::warn(name, ": ", r.defects.summary(),
              " (kept as read and written back as read; a cut that touches them is refused;"
              " --repair or `jianzhi repair` fixes them; -v lists them)");
    log::info(name, ": defects (vertex and face numbers from 1):\n", r.defects.listing());
  }
  if (r.inwardComponents > 0)
    log::warn(name, ": ", r.inwardComponents, r.inwardComponents == 1 ? " closed component is" : " closed components are",
              " wound inside out (faces clockwise seen from outside: normals point in, so renders show the"
              " inside); flip its faces in the modelling tool");
  return mesh;
}

void writeMesh(const std::filesystem::path& path, const surface::Mesh& mesh) {
  // OpenMesh 9's writers narrow positions to float (BaseExporter::point is a Vec3f), which
  // would move every vertex of the input on a round trip; both formats are simple enough to
  // write here with 17 significant digits, so untouched vertices stay bit-identical.
  const std::string ext = lowerExtension(path);
  if (!isWritableMeshExtension(ext))
    throw Error(ErrorCode::InvalidArgument,
                path.string() + ": can only write .obj or .ply, not '" + ext + "'");
  std::vector<Vec3> positions;
  std::vector<std::array<int, 3>> tris;
  surface::weldedGeometry(mesh, positions, tris);
  std::ostringstream os;
  os.precision(17);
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

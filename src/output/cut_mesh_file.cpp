#include "output/cut_mesh_file.h"

#include "core/error.h"
#include "io/gltf_writer.h"
#include "io/mesh_io.h"
#include "surface/paper_shell.h"

namespace jz::output {

void writeCutMesh(const std::filesystem::path& path, const surface::Mesh& mesh, double thickness,
                  double creaseDeg) {
  const std::string ext = path.extension().string();
  const bool gltf = ext == ".gltf" || ext == ".glb";
  if (!gltf && ext != ".obj" && ext != ".ply")
    throw Error(ErrorCode::InvalidArgument,
                path.string() + ": the cut mesh must end in .obj, .ply, .gltf or .glb");
  const surface::Mesh* out = &mesh;
  surface::Mesh shell;
  if (thickness > 0) {
    shell = surface::paperShell(mesh, {thickness});
    out = &shell;
  }
  if (gltf) {
    io::GltfOptions o;
    o.creaseDeg = creaseDeg;
    io::writeGltf(path, *out, o);
  } else {
    io::writeMesh(path, *out);
  }
}

}  // namespace jz::output

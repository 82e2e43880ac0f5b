// Mesh loading from arbitrary bytes (io::parseMesh, format JZ_FUZZ_EXT): either a jz::Error
// of the user class, or a mesh that kept every face of the file and welds back to it.
#include <cstdint>
#include <cstdlib>
#include <string_view>

#include "core/error.h"
#include "io/mesh_io.h"
#include "surface/input_mesh.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view bytes(reinterpret_cast<const char*>(data), size);
  try {
    jz::io::MeshReadInfo info;
    const jz::surface::Mesh mesh = jz::io::parseMesh(bytes, JZ_FUZZ_EXT, "fuzz" JZ_FUZZ_EXT, &info);
    // Lose nothing: every face read is a face of the mesh and of what the writer writes.
    if (mesh.faceCount() != info.inputFaces) std::abort();
    std::vector<jz::Vec3> positions;
    std::vector<std::array<int, 3>> tris;
    jz::surface::weldedGeometry(mesh, positions, tris);
    if (tris.size() != info.inputFaces || positions.size() > info.inputVertices) std::abort();
    for (const auto& t : tris)
      for (int v : t)
        if (v < 0 || std::size_t(v) >= positions.size()) std::abort();
  } catch (const jz::Error& e) {
    if (!e.isUserError()) std::abort();  // a bug: input must never reach one
  }
  return 0;
}

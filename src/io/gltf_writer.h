#pragma once
// glTF 2.0 export of cut meshes through tinygltf (Debian libtinygltf): positions, smooth
// normals with a crease angle (surface/crease_normals.h), uint32 indices, one double-sided
// paper material. ".glb" writes the binary container, ".gltf" JSON with the buffer embedded
// as a data URI (one self-contained file). Written atomically. The Khronos validator reports
// no errors or warnings on these files (tests/gltf_validate.mjs, run by the tests).
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "core/math.h"
#include "surface/mesh.h"

namespace jz::io {

struct GltfOptions {
  double creaseDeg = 40.0;  // normals: edges bent more than this stay sharp
  glm::vec3 colour{200 / 255.0f, 16 / 255.0f, 46 / 255.0f};  // sRGB, paper red #C8102E
  std::string name = "jianzhi";  // mesh / node name
};

/// Writes mesh (live faces) to path; the extension (.gltf or .glb) picks the container.
/// Throws jz::Error(InvalidArgument) for another extension or a mesh without faces,
/// IoError when the file cannot be written.
void writeGltf(const std::filesystem::path& path, const surface::Mesh& mesh,
               const GltfOptions& options = {});

/// A topology-changing animation as one glTF: one node (with its own mesh) per frame, all
/// children of one root node, and one animation whose STEP-interpolated scale channels show
/// exactly one node at a time (scale 1 from its frame's time until the next frame's, 0
/// otherwise), which Blender's importer plays. Frames are added in time order; meshes are
/// converted when added, so the caller need not keep them.
class GltfSequenceWriter {
 public:
  explicit GltfSequenceWriter(GltfOptions options = {});
  ~GltfSequenceWriter();
  GltfSequenceWriter(const GltfSequenceWriter&) = delete;
  GltfSequenceWriter& operator=(const GltfSequenceWriter&) = delete;

  /// timeSec strictly after the previous frame's; throws jz::Error(InvalidArgument) otherwise.
  /// A mesh without faces is a frame that shows nothing.
  void addFrame(const surface::Mesh& mesh, double timeSec);
  [[nodiscard]] std::size_t frameCount() const;
  /// Writes .gltf or .glb (by extension). Needs at least one frame.
  void write(const std::filesystem::path& path) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

/// The same in one call: frame k shown at times[k] (seconds, increasing).
void writeGltfSequence(const std::filesystem::path& path, const std::vector<surface::Mesh>& frames,
                       const std::vector<double>& times, const GltfOptions& options = {});

/// OBJ per frame: dir/<stem>_00001.obj ... (1-based, as jianzhi animate numbers its PNGs).
/// Creates dir. Returns the paths written.
std::vector<std::filesystem::path> writeObjSequence(const std::filesystem::path& dir,
                                                    const std::vector<surface::Mesh>& frames,
                                                    const std::string& stem = "frame");

}  // namespace jz::io

#include "app/scene_files.h"

#include "core/error.h"
#include "io/gltf_writer.h"
#include "io/mesh_io.h"
#include "io/scene_json.h"
#include "pattern/param_schema.h"
#include "trim/paper_shell.h"

namespace jz::app {

void writeCutMeshFile(const std::filesystem::path& path, const surface::Mesh& mesh, const Look& look) {
  // As `jianzhi apply -o` writes it (cli/look_options.h, writeCutMesh): the same bytes for the
  // same mesh and look.
  const std::string ext = path.extension().string();
  const bool gltf = ext == ".gltf" || ext == ".glb";
  if (!gltf && ext != ".obj" && ext != ".ply")
    throw Error(ErrorCode::InvalidArgument, path.string() + ": the cut mesh must end in .obj, .ply, .gltf or .glb");
  const surface::Mesh* out = &mesh;
  surface::Mesh shell;
  if (look.thickness > 0) {
    shell = trim::paperShell(mesh, {look.thickness});
    out = &shell;
  }
  if (gltf) {
    io::GltfOptions o;
    o.creaseDeg = look.creaseDeg;
    io::writeGltf(path, *out, o);
  } else {
    io::writeMesh(path, *out);
  }
}

SceneFiles::SceneFiles(std::filesystem::path scenePath, const scene::Scene& doc)
    : scenePath_(std::move(scenePath)),
      meshFile_(std::filesystem::absolute(scenePath_.empty() ? doc.meshPath : io::resolveMeshPath(scenePath_, doc))) {}

bool SceneFiles::save(EditSession& session, const std::filesystem::path& path) {
  try {
    scene::Scene s = session.doc();
    std::error_code ec;
    if (std::filesystem::exists(path, ec) && std::filesystem::equivalent(path, meshFile_, ec))
      throw Error(ErrorCode::InvalidArgument, path.string() + ": refusing to write the scene over the mesh");
    const bool sameFolder =
        !scenePath_.empty() &&
        std::filesystem::equivalent(std::filesystem::absolute(path).parent_path(),
                                    std::filesystem::absolute(scenePath_).parent_path(), ec);
    if (!sameFolder) {
      s.meshPath = meshFile_;
      if (!s.look.background.empty() && !scenePath_.empty())
        s.look.background = std::filesystem::absolute(io::resolveLook(scenePath_, s).background);
    }
    if (renumbering_) renumbering_->toFile(s);  // anchors name the mesh file's faces
    io::writeScene(path, s);
    session.markSaved();
    session.setMessage("saved " + path.string());
    if (scenePath_.empty()) scenePath_ = path;
    return true;
  } catch (const Error& e) {
    session.setMessage(std::string("save failed: ") + e.what());
    return false;
  }
}

void SceneFiles::exportMesh(EditSession& session, const std::filesystem::path& path) {
  try {
    std::error_code ec;
    if (std::filesystem::exists(path, ec) && std::filesystem::equivalent(path, meshFile_, ec))
      throw Error(ErrorCode::InvalidArgument, path.string() + ": refusing to overwrite the base mesh");
    writeCutMeshFile(path, session.documentMesh(), session.doc().look);
    session.setMessage("exported " + path.string() +
                       (session.doc().animation.empty() ? "" : " (the cut at t = " + pattern::formatNumber(session.time()) + " s)"));
  } catch (const Error& e) {
    session.setMessage(std::string("export failed: ") + e.what());
  }
}

void SceneFiles::opened(const std::filesystem::path& path, const std::filesystem::path& meshFile) {
  scenePath_ = path;  // empty for a mesh opened alone
  meshFile_ = std::filesystem::absolute(meshFile);
}

std::string SceneFiles::suggestedPath(PathPrompt prompt) const {
  if (prompt == PathPrompt::Export)
    return (scenePath_.empty() ? meshFile_.stem().string() : scenePath_.stem().string()) + ".cut.obj";
  return scenePath_.empty() ? meshFile_.stem().string() + ".scene.json" : scenePath_.string();
}

}  // namespace jz::app

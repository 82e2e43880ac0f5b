#include "app/scene_files.h"

#include "core/error.h"
#include "io/mesh_io.h"
#include "io/scene_json.h"

namespace jz::app {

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
    io::writeMesh(path, session.exportMesh());
    session.setMessage("exported " + path.string());
  } catch (const Error& e) {
    session.setMessage(std::string("export failed: ") + e.what());
  }
}

void SceneFiles::opened(const std::filesystem::path& path, const std::filesystem::path& meshFile) {
  scenePath_ = path;
  meshFile_ = std::filesystem::absolute(meshFile);
}

std::string SceneFiles::suggestedPath(PathPrompt prompt) const {
  if (prompt == PathPrompt::Export)
    return (scenePath_.empty() ? meshFile_.stem().string() : scenePath_.stem().string()) + ".cut.obj";
  return scenePath_.empty() ? meshFile_.stem().string() + ".scene.json" : scenePath_.string();
}

}  // namespace jz::app

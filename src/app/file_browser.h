#pragma once
// A small file browser for Open, Save as and Export: the folder's subfolders and the files a
// prompt can use (scenes and meshes to open, scenes to save, cut meshes to export: .obj, .ply,
// .gltf, .glb), a click on a folder going into it, a click on a file taking its name, and the
// name typed or changed. listFolder is the listing without ImGui.
#include <filesystem>
#include <string>
#include <vector>

namespace jz::app {

enum class PathPrompt { Open, Save, Export };

struct FolderEntry {
  std::string name;
  bool folder = false;
};

/// The extensions (lower case, with the dot) a prompt lists.
std::vector<std::string> promptExtensions(PathPrompt prompt);
/// folder's entries: ".." (unless at the root), then its subfolders, then the files ending in
/// one of extensions (any case), each group by name; hidden ones (".name") left out. Empty when
/// the folder cannot be read.
std::vector<FolderEntry> listFolder(const std::filesystem::path& folder, const std::vector<std::string>& extensions);
/// name with its extension replaced by ext (added when it has none).
std::string withExtension(const std::string& name, const std::string& ext);

}  // namespace jz::app

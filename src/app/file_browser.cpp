#include "app/file_browser.h"

#include <algorithm>
#include <cctype>

namespace jz::app {

std::vector<std::string> promptExtensions(PathPrompt prompt) {
  switch (prompt) {
    case PathPrompt::Open: return {".json", ".obj", ".ply", ".off", ".stl"};
    case PathPrompt::Save: return {".json"};
    case PathPrompt::Export: return {".obj", ".ply", ".gltf", ".glb"};
  }
  return {};
}

std::vector<FolderEntry> listFolder(const std::filesystem::path& folder, const std::vector<std::string>& extensions) {
  std::vector<FolderEntry> folders, files;
  std::error_code ec;
  std::filesystem::directory_iterator it(folder, ec), end;
  if (ec) return {};
  for (; it != end; it.increment(ec)) {
    if (ec) break;
    const std::string name = it->path().filename().string();
    if (name.empty() || name[0] == '.') continue;
    std::error_code e2;
    if (it->is_directory(e2)) {
      folders.push_back({name, true});
      continue;
    }
    std::string ext = it->path().extension().string();
    std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return char(std::tolower(c)); });
    if (std::find(extensions.begin(), extensions.end(), ext) != extensions.end()) files.push_back({name, false});
  }
  auto byName = [](const FolderEntry& a, const FolderEntry& b) { return a.name < b.name; };
  std::sort(folders.begin(), folders.end(), byName);
  std::sort(files.begin(), files.end(), byName);
  std::vector<FolderEntry> out;
  const std::filesystem::path abs = std::filesystem::absolute(folder, ec);
  if (abs.has_parent_path() && abs != abs.root_path()) out.push_back({"..", true});
  out.insert(out.end(), folders.begin(), folders.end());
  out.insert(out.end(), files.begin(), files.end());
  return out;
}

std::string withExtension(const std::string& name, const std::string& ext) {
  std::filesystem::path p(name);
  p.replace_extension(ext);
  return p.string();
}

}  // namespace jz::app

#include "app/file_prompts.h"

#include <imgui.h>

#include <cstdio>

#include "app/ui_widgets.h"

namespace jz::app {
namespace {

const char* titleOf(PathPrompt p) {
  switch (p) {
    case PathPrompt::Open: return "Open a scene (.json) or a mesh (.obj .ply .off .stl)";
    case PathPrompt::Save: return "Save the scene as (.json)";
    case PathPrompt::Export: return "Export the cut mesh (.obj .ply .gltf .glb)";
  }
  return "";
}

}  // namespace

void FilePrompts::drawPathPrompt(const SceneFiles& files, WidgetRects& rects, Choice& c) {
  if (pending_ && !ImGui::IsPopupOpen("File###path")) {
    ImGui::OpenPopup("File###path");
    std::error_code ec;
    const std::filesystem::path suggested = std::filesystem::absolute(files.suggestedPath(*pending_), ec);
    folder_ = suggested.parent_path();
    if (folder_.empty() || !std::filesystem::is_directory(folder_, ec)) folder_ = std::filesystem::current_path(ec);
    std::snprintf(name_, sizeof name_, "%s", suggested.filename().string().c_str());
  }
  ImGui::SetNextWindowSize(ImVec2(560, 0));
  if (!ImGui::BeginPopupModal("File###path", nullptr, ImGuiWindowFlags_AlwaysAutoResize)) return;
  const PathPrompt prompt = pending_.value_or(PathPrompt::Open);
  ImGui::TextUnformatted(titleOf(prompt));
  ImGui::PushTextWrapPos(540);
  ImGui::TextDisabled("%s", folder_.string().c_str());
  ImGui::PopTextWrapPos();
  bool accept = false;
  ImGui::BeginChild("entries", ImVec2(540, 260), true);
  for (const FolderEntry& e : listFolder(folder_, promptExtensions(prompt))) {
    const std::string label = e.folder ? "[" + e.name + "]" : e.name;
    const bool chosen = !e.folder && e.name == name_;
    if (ImGui::Selectable(label.c_str(), chosen, ImGuiSelectableFlags_AllowDoubleClick)) {
      if (e.folder) {
        folder_ = e.name == ".." ? folder_.parent_path() : folder_ / e.name;
      } else {
        std::snprintf(name_, sizeof name_, "%s", e.name.c_str());
        accept = ImGui::IsMouseDoubleClicked(ImGuiMouseButton_Left);
      }
    }
    recordItem(rects, (e.folder ? "folder " : "file ") + e.name, 0, 1, false);
  }
  ImGui::EndChild();
  if (prompt == PathPrompt::Export) {
    static const char* formats[] = {".obj", ".ply", ".gltf", ".glb"};
    const std::string ext = std::filesystem::path(name_).extension().string();
    for (int k = 0; k < 4; ++k) {
      if (k) ImGui::SameLine();
      if (ImGui::RadioButton(formats[k] + 1, ext == formats[k]))
        std::snprintf(name_, sizeof name_, "%s", withExtension(name_, formats[k]).c_str());
      recordItem(rects, std::string("format ") + (formats[k] + 1), 0, 1, false);
    }
  }
  ImGui::SetNextItemWidth(420);
  accept |= ImGui::InputText("name", name_, sizeof name_, ImGuiInputTextFlags_EnterReturnsTrue);
  recordItem(rects, "name", 0, 1, false);
  if (ImGui::Button("OK", ImVec2(80, 0)) || accept) {
    c.prompt = pending_;
    const std::filesystem::path name(name_);
    c.path = name.is_absolute() ? name : folder_ / name;
    pending_.reset();
    ImGui::CloseCurrentPopup();
  }
  recordItem(rects, "OK", 0, 1, false);
  ImGui::SameLine();
  if (ImGui::Button("Cancel", ImVec2(80, 0))) {
    pending_.reset();
    ImGui::CloseCurrentPopup();
  }
  recordItem(rects, "Cancel", 0, 1, false);
  ImGui::EndPopup();
}

void FilePrompts::drawClosePrompt(WidgetRects& rects, Choice& c) {
  if (closePrompt_ && !ImGui::IsPopupOpen("Unsaved changes")) ImGui::OpenPopup("Unsaved changes");
  if (!ImGui::BeginPopupModal("Unsaved changes", nullptr, ImGuiWindowFlags_AlwaysAutoResize)) return;
  ImGui::TextUnformatted("The scene has unsaved changes.");
  if (ImGui::Button("Save and quit")) {
    c.saveAndQuit = true;
    closePrompt_ = false;
    ImGui::CloseCurrentPopup();
  }
  recordItem(rects, "Save and quit", 0, 1, false);
  ImGui::SameLine();
  if (ImGui::Button("Quit without saving")) {
    c.quit = true;
    closePrompt_ = false;
    ImGui::CloseCurrentPopup();
  }
  recordItem(rects, "Quit without saving", 0, 1, false);
  ImGui::SameLine();
  if (ImGui::Button("Cancel")) {
    closePrompt_ = false;
    ImGui::CloseCurrentPopup();
  }
  recordItem(rects, "Cancel", 0, 1, false);
  ImGui::EndPopup();
}

FilePrompts::Choice FilePrompts::draw(const SceneFiles& files, WidgetRects& rects) {
  Choice c;
  drawPathPrompt(files, rects, c);
  drawClosePrompt(rects, c);
  return c;
}

}  // namespace jz::app

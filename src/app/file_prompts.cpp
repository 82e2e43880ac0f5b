#include "app/file_prompts.h"

#include <imgui.h>

#include <cstdio>

namespace jz::app {

void FilePrompts::drawPathPrompt(const SceneFiles& files, Choice& c) {
  if (pending_ && !ImGui::IsPopupOpen("path")) {
    ImGui::OpenPopup("path");
    std::snprintf(buffer_, sizeof buffer_, "%s", files.suggestedPath(*pending_).c_str());
  }
  if (!ImGui::BeginPopupModal("path", nullptr, ImGuiWindowFlags_AlwaysAutoResize)) return;
  ImGui::Text("%s", pending_ == PathPrompt::Open   ? "Open scene file"
                    : pending_ == PathPrompt::Save ? "Save scene as"
                                                   : "Export the cut mesh (.obj or .ply)");
  ImGui::SetNextItemWidth(480);
  const bool enter = ImGui::InputText("##path", buffer_, sizeof buffer_, ImGuiInputTextFlags_EnterReturnsTrue);
  if (ImGui::Button("OK") || enter) {
    c.prompt = pending_;
    c.path = buffer_;
    pending_.reset();
    ImGui::CloseCurrentPopup();
  }
  ImGui::SameLine();
  if (ImGui::Button("Cancel")) {
    pending_.reset();
    ImGui::CloseCurrentPopup();
  }
  ImGui::EndPopup();
}

void FilePrompts::drawClosePrompt(Choice& c) {
  if (closePrompt_ && !ImGui::IsPopupOpen("Unsaved changes")) ImGui::OpenPopup("Unsaved changes");
  if (!ImGui::BeginPopupModal("Unsaved changes", nullptr, ImGuiWindowFlags_AlwaysAutoResize)) return;
  ImGui::TextUnformatted("The scene has unsaved changes.");
  if (ImGui::Button("Save and quit")) {
    c.saveAndQuit = true;
    closePrompt_ = false;
    ImGui::CloseCurrentPopup();
  }
  ImGui::SameLine();
  if (ImGui::Button("Quit without saving")) {
    c.quit = true;
    closePrompt_ = false;
    ImGui::CloseCurrentPopup();
  }
  ImGui::SameLine();
  if (ImGui::Button("Cancel")) {
    closePrompt_ = false;
    ImGui::CloseCurrentPopup();
  }
  ImGui::EndPopup();
}

FilePrompts::Choice FilePrompts::draw(const SceneFiles& files) {
  Choice c;
  drawPathPrompt(files, c);
  drawClosePrompt(c);
  return c;
}

}  // namespace jz::app

#include "app/main_menu.h"

#include <imgui.h>

namespace jz::app {
namespace {

void fileMenu(CommandCall& c) {
  if (!ImGui::BeginMenu("File")) return;
  if (ImGui::MenuItem("Open scene or mesh...", "Ctrl+O")) c = {Command::Open};
  if (ImGui::MenuItem("Save", "Ctrl+S")) c = {Command::Save};
  if (ImGui::MenuItem("Save as...", "Ctrl+Shift+S")) c = {Command::SaveAs};
  if (ImGui::MenuItem("Export cut mesh (OBJ/PLY/glTF)...", "Ctrl+E")) c = {Command::Export};
  ImGui::Separator();
  if (ImGui::MenuItem("Quit")) c = {Command::Quit};
  ImGui::EndMenu();
}

void editMenu(const EditContext& ctx, CommandCall& c) {
  if (!ImGui::BeginMenu("Edit")) return;
  if (ImGui::MenuItem("Undo", "Ctrl+Z", false, ctx.session().canUndo())) c = {Command::Undo};
  if (ImGui::MenuItem("Redo", "Ctrl+Shift+Z", false, ctx.session().canRedo())) c = {Command::Redo};
  if (ImGui::MenuItem("Delete placement", "Del", false, ctx.selected.has_value())) c = {Command::DeleteSelected};
  ImGui::EndMenu();
}

void viewMenu(CommandCall& c) {
  if (!ImGui::BeginMenu("View")) return;
  if (ImGui::MenuItem("Frame all", "F / Home")) c = {Command::FrameAll};
  static const char* keys[] = {"1", "2", "3", "4", "5", "6"};
  for (int i = 0; i < 6; ++i)
    if (ImGui::MenuItem(kNamedViews[i], keys[i])) c = {Command::NamedView, i};
  if (ImGui::MenuItem("Scene camera", "0")) c = {Command::SceneCamera};
  ImGui::Separator();
  if (ImGui::MenuItem("Set scene camera from view", "Shift+C")) c = {Command::SetSceneCamera};
  ImGui::EndMenu();
}

}  // namespace

CommandCall drawMainMenu(const EditContext& ctx) {
  CommandCall c;
  if (!ImGui::BeginMainMenuBar()) return c;
  fileMenu(c);
  editMenu(ctx, c);
  viewMenu(c);
  ImGui::EndMainMenuBar();
  return c;
}

}  // namespace jz::app

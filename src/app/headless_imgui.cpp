#include "app/headless_imgui.h"

#include <imgui.h>

namespace jz::app {

HeadlessImGui::HeadlessImGui(float width, float height) {
  ImGui::CreateContext();
  ImGuiIO& io = ImGui::GetIO();
  io.IniFilename = nullptr;
  io.DisplaySize = ImVec2(width, height);
  unsigned char* pixels = nullptr;
  int w = 0, h = 0;
  io.Fonts->GetTexDataAsRGBA32(&pixels, &w, &h);
}

HeadlessImGui::~HeadlessImGui() { ImGui::DestroyContext(); }

void HeadlessImGui::frame(const std::function<void()>& draw) {
  ImGui::NewFrame();
  ImGui::SetNextWindowPos(ImVec2(0, 20));
  ImGui::SetNextWindowSize(ImVec2(300, 680));
  ImGui::Begin("Patterns");
  draw();
  ImGui::End();
  ImGui::Render();
}

float HeadlessImGui::textWidth(const std::string& text) { return ImGui::CalcTextSize(text.c_str()).x; }

}  // namespace jz::app

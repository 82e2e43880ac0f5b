#include "app/window_input.h"

#include <GLFW/glfw3.h>
#include <imgui.h>

namespace jz::app {

int keyFromGlfw(int k) {
  if (k >= GLFW_KEY_A && k <= GLFW_KEY_Z) return 'a' + (k - GLFW_KEY_A);
  if (k >= GLFW_KEY_0 && k <= GLFW_KEY_9) return '0' + (k - GLFW_KEY_0);
  switch (k) {
    case GLFW_KEY_DELETE: return kKeyDelete;
    case GLFW_KEY_BACKSPACE: return kKeyBackspace;
    case GLFW_KEY_HOME: return kKeyHome;
    case GLFW_KEY_ESCAPE: return kKeyEscape;
    case GLFW_KEY_ENTER: return kKeyEnter;
    case GLFW_KEY_F1: return kKeyF1;
    case GLFW_KEY_SPACE: return ' ';
    default: return kKeyNone;
  }
}

int modsFromGlfw(int m) {
  return ((m & GLFW_MOD_SHIFT) ? kModShift : 0) | ((m & GLFW_MOD_CONTROL) ? kModCtrl : 0) |
         ((m & GLFW_MOD_ALT) ? kModAlt : 0);
}

InputFrame liveInput(GLFWwindow* window, WindowEvents& events) {
  InputFrame in;
  // HiDPI: cursor positions are in screen coordinates, pixels are framebuffer pixels.
  in.mouse = Vec2(events.cursorX * events.scaleX(), events.cursorY * events.scaleY());
  in.down[0] = glfwGetMouseButton(window, GLFW_MOUSE_BUTTON_LEFT) == GLFW_PRESS;
  in.down[1] = glfwGetMouseButton(window, GLFW_MOUSE_BUTTON_RIGHT) == GLFW_PRESS;
  in.down[2] = glfwGetMouseButton(window, GLFW_MOUSE_BUTTON_MIDDLE) == GLFW_PRESS;
  // A click shorter than a frame: held this frame, released the next.
  for (int b = 0; b < 3; ++b) in.down[b] = in.down[b] || events.justPressed[b];
  auto key = [&](int k) { return glfwGetKey(window, k) == GLFW_PRESS; };
  in.mods = ((key(GLFW_KEY_LEFT_SHIFT) || key(GLFW_KEY_RIGHT_SHIFT)) ? kModShift : 0) |
            ((key(GLFW_KEY_LEFT_CONTROL) || key(GLFW_KEY_RIGHT_CONTROL)) ? kModCtrl : 0) |
            ((key(GLFW_KEY_LEFT_ALT) || key(GLFW_KEY_RIGHT_ALT)) ? kModAlt : 0);
  in.wheel = events.wheel;
  events.wheel = 0;
  for (const auto& [k, mods] : events.keys)
    if (const int viewerKey = keyFromGlfw(k); viewerKey != kKeyNone) in.keys.push_back({viewerKey, modsFromGlfw(mods)});
  events.keys.clear();
  return in;
}

void feedReplayToImGui(const InputFrame& in, const WindowEvents& events) {
  ImGuiIO& io = ImGui::GetIO();
  io.MousePos = ImVec2(float(in.mouse.x / events.scaleX()), float(in.mouse.y / events.scaleY()));
  for (int b = 0; b < 3; ++b) io.MouseDown[b] = in.down[b];
  io.MouseWheel = float(in.wheel);
  io.KeyCtrl = (in.mods & kModCtrl) != 0;
  io.KeyShift = (in.mods & kModShift) != 0;
  io.KeyAlt = (in.mods & kModAlt) != 0;
  if (!in.text.empty()) io.AddInputCharactersUTF8(in.text.c_str());  // into the focused field
}

}  // namespace jz::app

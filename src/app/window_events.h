#pragma once
// What the viewer needs from the window system each frame, kept from GLFW's callbacks instead
// of asked for: on X11 every glfwGetWindowSize / glfwGetFramebufferSize / glfwGetCursorPos /
// focus query is a round trip, and a round trip waits until the X server has taken the last
// frame's image (under Xvfb and lavapipe ~8 ms of a 1280x720 drag frame went there).
// beginImGuiFrame replaces ImGui_ImplGlfw_NewFrame, which makes four such queries per frame.
#include <utility>
#include <vector>

struct GLFWwindow;

namespace jz::app {

struct WindowEvents {
  int windowWidth = 1, windowHeight = 1;  // screen coordinates
  int framebufferWidth = 1, framebufferHeight = 1;  // pixels
  double cursorX = 0, cursorY = 0;  // screen coordinates, from the last cursor event
  bool cursorInside = false, focused = false;
  bool justPressed[3] = {false, false, false};  // a press since the last frame (left, right, middle)
  double wheel = 0;  // wheel steps since the last frame
  std::vector<std::pair<int, int>> keys;  // GLFW key and GLFW mods of presses and repeats
  int wake = 3;  // frames to draw after an event (the viewer counts it down)

  /// Framebuffer pixels per screen coordinate.
  [[nodiscard]] double scaleX() const { return windowWidth > 0 ? double(framebufferWidth) / windowWidth : 1; }
  [[nodiscard]] double scaleY() const { return windowHeight > 0 ? double(framebufferHeight) / windowHeight : 1; }
};

/// Installs the callbacks that fill events (before ImGui's backend installs its own, which
/// chain to them) and reads the window's state once. events must outlive the window's use.
void installWindowEvents(GLFWwindow* window, WindowEvents& events);

/// ImGui's per-frame input from events (display size and scale, time step, mouse), and the
/// mouse cursor shape ImGui asks for; clears justPressed. Keys and characters reach ImGui
/// through its backend's callbacks.
void beginImGuiFrame(GLFWwindow* window, WindowEvents& events);

}  // namespace jz::app

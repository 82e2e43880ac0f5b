#pragma once
// The viewer's window: GLFW initialised for its lifetime, a window with no client API (a
// Vulkan surface) at the size asked. No display is an environment problem the user can fix,
// so it gets a clear message.
#include <string>

struct GLFWwindow;

namespace jz::app {

class ViewerWindow {
 public:
  /// Throws jz::Error(GpuError) naming why there is no window (no DISPLAY, no Vulkan loader
  /// for windows, the window system's refusal).
  ViewerWindow(int width, int height, const std::string& title);
  ~ViewerWindow();
  ViewerWindow(const ViewerWindow&) = delete;
  ViewerWindow& operator=(const ViewerWindow&) = delete;
  [[nodiscard]] GLFWwindow* get() const { return window_; }

 private:
  GLFWwindow* window_ = nullptr;
};

}  // namespace jz::app

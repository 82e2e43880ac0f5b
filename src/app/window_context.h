#pragma once
// What a gpu::Context needs to present to a GLFW window: GLFW's instance extensions, the
// swapchain extension and the window's surface (the viewer, and the tests of its targets).
#include "gpu/context.h"

struct GLFWwindow;

namespace jz::app {

/// Options for a context presenting to window (which must outlive the context); validation
/// and the rest left as ContextOptions has them.
gpu::ContextOptions windowContextOptions(GLFWwindow* window);

/// A window with no client API (for a Vulkan surface), GLFW initialised for its lifetime: what
/// tests of the viewer's targets present to. Throws jz::Error(GpuError, an environment
/// problem) when there is no display.
class PlainWindow {
 public:
  PlainWindow(int width, int height, const char* title);
  ~PlainWindow();
  PlainWindow(const PlainWindow&) = delete;
  PlainWindow& operator=(const PlainWindow&) = delete;
  [[nodiscard]] GLFWwindow* get() const { return window_; }

 private:
  GLFWwindow* window_ = nullptr;
};

}  // namespace jz::app

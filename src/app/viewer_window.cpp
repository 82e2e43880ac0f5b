#include "app/viewer_window.h"

#define GLFW_INCLUDE_VULKAN
#include <GLFW/glfw3.h>

#include <cstdlib>

#include "core/error.h"

namespace jz::app {
namespace {

std::string glfwError;
void onGlfwError(int, const char* what) { glfwError = what ? what : ""; }

void initGlfw() {
  glfwSetErrorCallback(onGlfwError);
  if (!glfwInit()) {
    const char* d = std::getenv("DISPLAY");
    const char* w = std::getenv("WAYLAND_DISPLAY");
    std::string why = (!d || !*d) && (!w || !*w)
                          ? "no display (DISPLAY is not set): run it on a desktop, or headless as "
                            "`xvfb-run -a jianzhi view ...`"
                          : "the window system refused (" + glfwError + ")";
    throw Error(ErrorCode::GpuError, "cannot open the viewer window: " + why);
  }
  if (!glfwVulkanSupported()) {
    glfwTerminate();
    throw Error(ErrorCode::GpuError, "cannot open the viewer window: GLFW found no Vulkan loader for windows");
  }
}

}  // namespace

ViewerWindow::ViewerWindow(int width, int height, const std::string& title) {
  initGlfw();
  glfwWindowHint(GLFW_CLIENT_API, GLFW_NO_API);
  glfwWindowHint(GLFW_SCALE_TO_MONITOR, GLFW_TRUE);
  window_ = glfwCreateWindow(width, height, title.c_str(), nullptr, nullptr);
  if (!window_) {
    glfwTerminate();
    throw Error(ErrorCode::GpuError, "cannot open the viewer window: " + glfwError);
  }
}

ViewerWindow::~ViewerWindow() {
  glfwDestroyWindow(window_);
  glfwTerminate();
}

}  // namespace jz::app

#include "app/window_context.h"

#define GLFW_INCLUDE_VULKAN
#include <GLFW/glfw3.h>

#include "core/error.h"
#include "gpu/vk_check.h"

namespace jz::app {

gpu::ContextOptions windowContextOptions(GLFWwindow* window) {
  gpu::ContextOptions co;
  std::uint32_t n = 0;
  const char** exts = glfwGetRequiredInstanceExtensions(&n);
  for (std::uint32_t i = 0; i < n; ++i) co.instanceExtensions.push_back(exts[i]);
  co.deviceExtensions.push_back(VK_KHR_SWAPCHAIN_EXTENSION_NAME);
  co.createSurface = [window](VkInstance instance) {
    VkSurfaceKHR surface = VK_NULL_HANDLE;
    gpu::vkCheck(glfwCreateWindowSurface(instance, window, nullptr, &surface), "glfwCreateWindowSurface");
    return surface;
  };
  return co;
}

PlainWindow::PlainWindow(int width, int height, const char* title) {
  if (!glfwInit()) throw Error(ErrorCode::GpuError, "no display for a window (run under xvfb-run -a)");
  glfwWindowHint(GLFW_CLIENT_API, GLFW_NO_API);
  window_ = glfwCreateWindow(width, height, title, nullptr, nullptr);
  if (!window_) {
    glfwTerminate();
    throw Error(ErrorCode::GpuError, "could not create a window");
  }
}

PlainWindow::~PlainWindow() {
  glfwDestroyWindow(window_);
  glfwTerminate();
}

}  // namespace jz::app

#pragma once
// What a gpu::Context needs to present to a GLFW window: GLFW's instance extensions, the
// swapchain extension and the window's surface (the viewer, and the tests of its targets).
#include "gpu/context.h"

struct GLFWwindow;

namespace jz::app {

/// Options for a context presenting to window (which must outlive the context); validation
/// and the rest left as ContextOptions has them.
gpu::ContextOptions windowContextOptions(GLFWwindow* window);

}  // namespace jz::app

#include "app/window_events.h"

#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>
#include <imgui.h>

#include <cfloat>

namespace jz::app {
namespace {

WindowEvents& of(GLFWwindow* w) {
  static WindowEvents detached;  // events after the viewer let go of the window go nowhere
  auto* e = static_cast<WindowEvents*>(glfwGetWindowUserPointer(w));
  return e ? *e : detached;
}

void onScroll(GLFWwindow* w, double, double dy) {
  of(w).wheel += dy;
  of(w).wake = 3;
}
void onKey(GLFWwindow* w, int key, int, int action, int mods) {
  if (action == GLFW_PRESS || action == GLFW_REPEAT) of(w).keys.push_back({key, mods});
  of(w).wake = 3;
}
void onCursor(GLFWwindow* w, double x, double y) {
  of(w).cursorX = x;
  of(w).cursorY = y;
  of(w).cursorInside = true;
  of(w).wake = 3;
}
void onEnter(GLFWwindow* w, int entered) {
  of(w).cursorInside = entered != 0;
  of(w).wake = 3;
}
void onFocus(GLFWwindow* w, int focused) {
  of(w).focused = focused != 0;
  of(w).wake = 3;
}
void onButton(GLFWwindow* w, int button, int action, int) {
  if (action == GLFW_PRESS && button >= 0 && button < 3) of(w).justPressed[button] = true;
  of(w).wake = 3;
}
void onWindowSize(GLFWwindow* w, int width, int height) {
  of(w).windowWidth = width;
  of(w).windowHeight = height;
  of(w).wake = 3;
}
void onFramebufferSize(GLFWwindow* w, int width, int height) {
  of(w).framebufferWidth = width;
  of(w).framebufferHeight = height;
  of(w).wake = 3;
}

}  // namespace

void installWindowEvents(GLFWwindow* window, WindowEvents& events) {
  glfwSetWindowUserPointer(window, &events);
  glfwSetScrollCallback(window, onScroll);
  glfwSetKeyCallback(window, onKey);
  glfwSetCursorPosCallback(window, onCursor);
  glfwSetCursorEnterCallback(window, onEnter);
  glfwSetWindowFocusCallback(window, onFocus);
  glfwSetMouseButtonCallback(window, onButton);
  glfwSetWindowSizeCallback(window, onWindowSize);
  glfwSetFramebufferSizeCallback(window, onFramebufferSize);
  // Once, at the start: later changes arrive as events.
  glfwGetWindowSize(window, &events.windowWidth, &events.windowHeight);
  glfwGetFramebufferSize(window, &events.framebufferWidth, &events.framebufferHeight);
  glfwGetCursorPos(window, &events.cursorX, &events.cursorY);
  events.focused = glfwGetWindowAttrib(window, GLFW_FOCUSED) != 0;
  events.cursorInside = glfwGetWindowAttrib(window, GLFW_HOVERED) != 0;
}

void beginImGuiFrame(GLFWwindow* window, WindowEvents& events) {
  // What ImGui_ImplGlfw_NewFrame (1.86) sets, from the events instead of queries.
  ImGuiIO& io = ImGui::GetIO();
  io.DisplaySize = ImVec2(float(events.windowWidth), float(events.windowHeight));
  io.DisplayFramebufferScale = ImVec2(float(events.scaleX()), float(events.scaleY()));
  static double last = 0;
  const double now = glfwGetTime();
  io.DeltaTime = last > 0 && now > last ? float(now - last) : 1.0f / 60.0f;
  last = now;
  // A press shorter than a frame still counts as held this frame (as the backend does).
  for (int b = 0; b < 3; ++b) {
    io.MouseDown[b] = events.justPressed[b] || glfwGetMouseButton(window, b) == GLFW_PRESS;
    events.justPressed[b] = false;
  }
  io.MousePos = events.cursorInside || events.focused ? ImVec2(float(events.cursorX), float(events.cursorY))
                                                      : ImVec2(-FLT_MAX, -FLT_MAX);
  // The cursor shape, changed only when ImGui asks for another (glfwSetCursor is no round trip).
  static GLFWcursor* cursors[ImGuiMouseCursor_COUNT] = {};
  static int shown = -2;
  const int want = ImGui::GetMouseCursor();
  if (want == shown) return;
  shown = want;
  if (want == ImGuiMouseCursor_None) {
    glfwSetInputMode(window, GLFW_CURSOR, GLFW_CURSOR_HIDDEN);
    return;
  }
  int shape = GLFW_ARROW_CURSOR;
  switch (want) {
    case ImGuiMouseCursor_TextInput: shape = GLFW_IBEAM_CURSOR; break;
    case ImGuiMouseCursor_ResizeNS: shape = GLFW_VRESIZE_CURSOR; break;
    case ImGuiMouseCursor_ResizeEW: shape = GLFW_HRESIZE_CURSOR; break;
    case ImGuiMouseCursor_Hand: shape = GLFW_HAND_CURSOR; break;
    case ImGuiMouseCursor_ResizeAll: shape = GLFW_CROSSHAIR_CURSOR; break;
    default: break;
  }
  if (want >= 0 && want < ImGuiMouseCursor_COUNT && !cursors[want]) cursors[want] = glfwCreateStandardCursor(shape);
  glfwSetCursor(window, want >= 0 && want < ImGuiMouseCursor_COUNT ? cursors[want] : nullptr);
  glfwSetInputMode(window, GLFW_CURSOR, GLFW_CURSOR_NORMAL);
}

}  // namespace jz::app

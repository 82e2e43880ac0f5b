#pragma once
// Input at the window's edge: a frame of live input read from GLFW (what its callbacks kept,
// app/window_events.h, and the buttons and modifiers held), with GLFW's key codes turned into
// the viewer's (app/input_frame.h); and a replayed frame handed to ImGui in place of the
// window's, so the panels see the scripted cursor and buttons.
#include "app/input_frame.h"
#include "app/window_events.h"

struct GLFWwindow;

namespace jz::app {

/// The viewer's key for a GLFW key code (kKeyNone for a key the viewer does not use).
[[nodiscard]] int keyFromGlfw(int glfwKey);
/// Mod bits for GLFW's modifier bits.
[[nodiscard]] int modsFromGlfw(int glfwMods);

/// This frame's input; takes the wheel steps and keys events holds.
InputFrame liveInput(GLFWwindow* window, WindowEvents& events);

/// After ImGui's per-frame input (beginImGuiFrame) and before ImGui::NewFrame: in's cursor,
/// buttons, wheel and modifiers become ImGui's (screen coordinates); its text is typed into
/// the field that has the keyboard.
void feedReplayToImGui(const InputFrame& in, const WindowEvents& events);

}  // namespace jz::app

#pragma once
// Dear ImGui without a window or a backend: a context, a display size and a font atlas are
// all a frame needs, so the viewer's panels draw, record their widgets and measure their text
// as they do in the window (for tests and tools that drive the panels off screen). One at a
// time: it owns the current ImGui context from construction to destruction.
#include <functional>
#include <string>

namespace jz::app {

class HeadlessImGui {
 public:
  /// A context with a display of width x height pixels and the default font built.
  explicit HeadlessImGui(float width = 1280, float height = 720);
  ~HeadlessImGui();
  HeadlessImGui(const HeadlessImGui&) = delete;
  HeadlessImGui& operator=(const HeadlessImGui&) = delete;

  /// One whole frame with draw() inside a 300 x 680 window "Patterns" at (0, 20), where the
  /// viewer keeps its side panel.
  void frame(const std::function<void()>& draw);

  /// The width in pixels of text in the current font (call inside frame's draw).
  [[nodiscard]] static float textWidth(const std::string& text);
};

}  // namespace jz::app

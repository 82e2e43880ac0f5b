#pragma once
// The replay driver: a replay file's steps (app/replay.h) turned into one InputFrame per
// frame, the input a person would give. A "slider" or "button" step becomes a move, press and
// release on the widget the panels drew under that label (the panel first scrolled by the
// wheel when the widget is out of its view); "wait" holds the input for frames;
// "idle" and "resize" are the viewer's to do (takeIdle, Hooks::resize); "screenshot" names
// the PNG of the frame it happens in, "export" the mesh file (takeExport).
#include <deque>
#include <filesystem>
#include <functional>
#include <optional>
#include <vector>

#include "app/input_frame.h"
#include "app/replay.h"
#include "app/widget_rects.h"

namespace jz::app {

/// The key a replay names ("z", "0", "delete", ...). Throws jz::Error(ParseError) listing the
/// known names for another.
int keyFromName(const std::string& name);

class ReplayDriver {
 public:
  struct Hooks {
    /// Before each step is taken (the viewer ends a wheel gesture the step does not continue).
    std::function<void(const ReplayStep&)> beforeStep;
    /// A "resize" step: the window's new size in screen coordinates.
    std::function<void(int width, int height)> resize;
  };
  /// What the panels drew this frame, and how window coordinates map to framebuffer pixels.
  struct Screen {
    const WidgetRects* widgets = nullptr;
    double scaleX = 1, scaleY = 1;  // framebuffer pixels per screen coordinate
    double grabMinSize = 10;        // ImGui's style
  };

  /// steps: readReplay's; the cursor starts at startMouse (framebuffer pixels).
  ReplayDriver(std::vector<ReplayStep> steps, const Vec2& startMouse);

  /// Steps are left, or frames still to wait.
  [[nodiscard]] bool done() const { return steps_.empty() && waitFrames_ == 0; }
  /// An "idle" step at the head (no frames left to wait): taken, its seconds returned.
  std::optional<double> takeIdle();
  /// This frame's input: the held state, with the next step applied. Throws jz::Error
  /// (InvalidArgument) when a step names a widget that is not on screen, ParseError for an
  /// unknown key.
  InputFrame next(const Screen& screen, const Hooks& hooks);
  /// The PNG the frame just made should be written to ("screenshot"), once; empty if none.
  std::filesystem::path takeScreenshot();
  /// An "export" step of this frame, once.
  struct ExportStep {
    std::filesystem::path path;
    bool live = false;
  };
  std::optional<ExportStep> takeExport();

 private:
  void expandWidgetStep(const ReplayStep& s, const Screen& screen);

  std::deque<ReplayStep> steps_;
  InputFrame held_;
  int waitFrames_ = 0;
  std::filesystem::path screenshot_;
  std::optional<ExportStep> export_;
  static constexpr int kMaxScrolls = 100;
  int scrolls_ = 0;  // wheel steps taken to bring the current widget into view
};

}  // namespace jz::app

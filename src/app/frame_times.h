#pragma once
// What each frame of the viewer cost, kept for `--frame-times` (bench/bench_viewer.cpp reads
// it): the frame's parts, the interval to the next frame and the CPU time the process spent
// over it; and the frame time the status bar shows, which changes at most once a second so
// the panels stay the same from frame to frame while something is dragged.
#include <chrono>
#include <cstddef>
#include <string>
#include <vector>

namespace jz::app {

using Clock = std::chrono::steady_clock;

/// Seconds from a to b.
[[nodiscard]] double seconds(Clock::time_point a, Clock::time_point b);
/// CPU time of the process so far (all its threads, user and system), seconds.
[[nodiscard]] double cpuSeconds();

struct FrameTime {
  double ms = 0;          // the whole frame: input, edits, preview, UI, draw, present
  double gpuMs = 0;       // submit to fence: the mesh pass, overlays, UI
  double presentMs = 0;   // vkQueuePresentKHR (under Xvfb: the copy to the X server)
  double inputMs = 0;     // input handling with its edits (picking, preview, cut on release)
  double windowMs = 0;    // of which: reading the window system's input (GLFW, ImGui's backend)
  double uploadMs = 0;    // mesh and overlay uploads
  double uiMs = 0;        // building the panels (ImGui::NewFrame .. Render, without input)
  double acquireMs = 0;   // vkAcquireNextImageKHR
  double recordMs = 0;    // recording the command buffer
  double lookMs = 0;      // of which: the look's host parts drawn on the cached frame
  double intervalMs = 0;  // start of this frame to the start of the next (what fps is)
  double cpuMs = 0;       // CPU time of the process over that interval
  bool uiRedrawn = true;  // the UI was drawn whole (not only inside the preview's rectangle)
  bool gesture = false;   // something was being moved
};

class FrameTimes {
 public:
  /// keep: whether frames are kept (only when a file asks for them).
  explicit FrameTimes(bool keep) : keep_(keep) {}

  /// A frame that began at start and ended with the process at cpuNow CPU seconds: closes the
  /// interval of the frame before, counts it, and keeps ft.
  void add(const FrameTime& ft, Clock::time_point start, double cpuNow);
  /// Idle time replayed (the viewer asleep in its event wait) and the CPU it cost.
  void addIdle(double wallSeconds, double cpuSeconds);

  [[nodiscard]] std::size_t count() const { return count_; }
  [[nodiscard]] const std::vector<FrameTime>& frames() const { return frames_; }
  /// The JSON `--frame-times` writes: {"frames": [...], "previews": N, "idle": {...}}.
  [[nodiscard]] std::string json(std::size_t previewsShown) const;

 private:
  bool keep_;
  std::vector<FrameTime> frames_;
  std::size_t count_ = 0;
  Clock::time_point lastStart_ = Clock::now();
  double lastStartCpu_ = 0;
  double idleWall_ = 0, idleCpu_ = 0;
};

/// The frame time the status bar shows: the latest, taken at the first frame and then when a
/// second and 30 frames have passed since it was taken.
class ShownFrameTime {
 public:
  double update(double lastMs, std::size_t frameCount, Clock::time_point now);

 private:
  double shownMs_ = 0;
  Clock::time_point at_;
  std::size_t frame_ = 0;
};

}  // namespace jz::app

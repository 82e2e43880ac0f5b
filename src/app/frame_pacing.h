#pragma once
// When the viewer draws a frame. Idle, it sleeps in the window system's event wait and draws
// nothing until something happens (then a few frames: WindowEvents::wake); while something
// moves it draws continuously, capped at 60 frames a second because FIFO presentation is no
// cap under Xvfb; a replay draws one frame per step, as fast as it can.
namespace jz::app {

constexpr double kFrameCapSeconds = 1.0 / 60.0;

enum class EventWait {
  Poll,     // take the events there are and draw
  Block,    // sleep until an event arrives
  Timeout,  // sleep until an event or one frame cap
};

/// replaying: a replay drives the input. wake: frames still to draw after the last event.
/// busy: a drag, wheel or editor gesture is in progress. modal: a prompt is open.
[[nodiscard]] EventWait eventWaitFor(bool replaying, int wake, bool busy, bool modal);

/// How long to sleep after a frame that ended `sinceLastFrame` seconds after the one before,
/// to hold the cap (0 when the frame took longer).
[[nodiscard]] double frameCapSleep(double sinceLastFrame);

}  // namespace jz::app

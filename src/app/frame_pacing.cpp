#include "app/frame_pacing.h"

namespace jz::app {

EventWait eventWaitFor(bool replaying, int wake, bool busy, bool modal) {
  if (replaying) return EventWait::Poll;
  if (wake <= 0 && !busy && !modal) return EventWait::Block;
  if (busy) return EventWait::Poll;
  return EventWait::Timeout;
}

double frameCapSleep(double sinceLastFrame) {
  const double left = kFrameCapSeconds - sinceLastFrame;
  return left > 0 ? left : 0;
}

}  // namespace jz::app

#pragma once
// The status bar: the live mesh's face count, the frame time, the last cut's time, and the
// status line (what the last action did, or why it failed), '*' when there are unsaved changes.
// The face count is taken once per mesh revision and the frame time once a second
// (ShownFrameTime), so the bar stays the same from frame to frame while something is dragged.
#include <cstddef>
#include <cstdint>
#include <string>

#include "app/edit_session.h"
#include "app/frame_times.h"

namespace jz::app {

/// "12396 faces | frame  48 ms | cut  29 ms |"
[[nodiscard]] std::string statusStats(std::size_t faces, double frameMs, double cutMs);

class StatusBar {
 public:
  /// lastFrameMs: the last frame's time; frameCount: frames so far; now: this frame's time.
  void draw(const EditSession& session, double lastFrameMs, std::size_t frameCount, Clock::time_point now);
  /// A new document (its revisions say nothing about the count here).
  void forget() { facesRevision_ = ~0ull; }

 private:
  std::size_t faces_ = 0;
  std::uint64_t facesRevision_ = ~0ull;
  ShownFrameTime frameTime_;
};

}  // namespace jz::app

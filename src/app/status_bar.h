#pragma once
// The status bar: the live mesh's face count, the frame time, the last cut's time, and the
// status line (what the last action did, or why it failed), '*' when there are unsaved changes.
// The status line is shown whole: it wraps, the bar growing to kMaxLines lines; a longer one
// ends in "..." and hovering the bar shows all of it.
// The face count is taken once per mesh revision and the frame time once a second
// (ShownFrameTime), so the bar stays the same from frame to frame while something is dragged.
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "app/edit_session.h"
#include "app/frame_times.h"
#include "app/text_wrap.h"

namespace jz::app {

/// "12396 faces | frame  48 ms | cut  29 ms |"
[[nodiscard]] std::string statusStats(std::size_t faces, double frameMs, double cutMs);

/// The status line as shown beside the stats, `width` wide: at most maxLines lines, the last
/// ending in "..." when the message needs more (clipped: true).
struct StatusLines {
  std::vector<std::string> lines;
  bool clipped = false;
};
StatusLines statusLines(const std::string& message, float width, std::size_t maxLines, const TextMeasure& measure);

class StatusBar {
 public:
  static constexpr std::size_t kMaxLines = 3;

  /// The bar's height this frame for session's message (before the panels above it are laid
  /// out); draw() then uses the same lines.
  float layout(const EditSession& session);
  /// lastFrameMs: the last frame's time; frameCount: frames so far; now: this frame's time.
  void draw(const EditSession& session, double lastFrameMs, std::size_t frameCount, Clock::time_point now);
  /// A new document (its revisions say nothing about the count here).
  void forget() { facesRevision_ = ~0ull; }

 private:
  std::size_t faces_ = 0;
  std::uint64_t facesRevision_ = ~0ull;
  ShownFrameTime frameTime_;
  StatusLines lines_;
  std::string message_;
  float height_ = 0;
};

}  // namespace jz::app

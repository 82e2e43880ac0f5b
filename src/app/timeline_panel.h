#pragma once
// The timeline (paper §6): play and pause, the time (scrubbed with a slider: the document is
// cut as it is then, app/edit_session.h), the animation's duration, and one row per track of
// the selected placement (every track when none is) with its keys drawn where they are in
// time. A key is clicked to select it (the time jumps to it) and dragged to move it; the
// selected key's time is a slider of its own, it can be removed, and its track's
// interpolation chosen. timelineRows is the rows without ImGui.
#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "app/edit_context.h"
#include "app/frame_times.h"
#include "app/widget_rects.h"

namespace jz::app {

struct TimelineRow {
  std::size_t track = 0;        // index in doc.animation.tracks
  std::string label;            // "l_w", or "1: l_w" when every placement's rows are shown
  std::vector<double> keys;     // key times
};

/// The rows shown: the tracks of placement `selected`, or every track (camera tracks too).
std::vector<TimelineRow> timelineRows(const scene::Scene& doc, std::optional<std::size_t> selected);

class Timeline {
 public:
  static constexpr double kDefaultEnd = 4;  // seconds of timeline for a still scene
  static constexpr std::size_t kMaxRows = 6;

  /// The panel's height for this frame's rows.
  [[nodiscard]] float height(const EditContext& ctx) const;
  /// Draws the panel at (x, y), width w. Edits go through the session (one undo step each).
  void draw(EditContext& ctx, WidgetRects& rects, float x, float y, float w);
  /// While playing: the time moves on by the clock (from the start again at the end).
  void tick(EditContext& ctx, Clock::time_point now);
  [[nodiscard]] bool playing() const { return playing_; }
  void playPause();
  /// Whether the time changed since the last call (the view follows camera tracks then).
  bool takeTimeChanged();
  /// Whether the view should follow the document's camera tracks.
  [[nodiscard]] bool followCamera() const { return followCamera_; }
  /// A new document: no key selected, not playing.
  void forget();

 private:
  struct Key {
    std::size_t track = 0, key = 0;
  };
  struct KeyDrag {
    Key key;
    double t = 0;
    bool moved = false;
  };
  void setTime(EditContext& ctx, double t);
  void drawRows(EditContext& ctx, WidgetRects& rects, const std::vector<TimelineRow>& rows, double end);
  void drawSelectedKey(EditContext& ctx, WidgetRects& rects);

  bool playing_ = false;
  Clock::time_point last_{};
  bool timeChanged_ = false;
  bool followCamera_ = true;
  std::optional<Key> selected_;
  std::optional<KeyDrag> drag_;
  std::optional<double> pendingDuration_;
};

}  // namespace jz::app

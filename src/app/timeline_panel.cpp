#include "app/timeline_panel.h"

#include <imgui.h>

#include <algorithm>
#include <cmath>

#include "app/animation_edit.h"
#include "app/edit_commands.h"
#include "app/ui_widgets.h"
#include "pattern/param_schema.h"

namespace jz::app {
namespace {

bool isCameraTrack(const scene::Track& t) { return t.placement < 0; }

constexpr float kLabelWidth = 110;

}  // namespace

std::vector<TimelineRow> timelineRows(const scene::Scene& doc, std::optional<std::size_t> selected) {
  std::vector<TimelineRow> rows;
  const auto& tracks = doc.animation.tracks;
  for (std::size_t k = 0; k < tracks.size(); ++k) {
    const scene::Track& t = tracks[k];
    if (selected && t.placement != int(*selected)) continue;
    TimelineRow r;
    r.track = k;
    r.label = selected || isCameraTrack(t) ? trackLabel(t) : std::to_string(t.placement) + ": " + trackLabel(t);
    for (const scene::TrackKey& key : t.keys) r.keys.push_back(key.t);
    rows.push_back(std::move(r));
  }
  return rows;
}

float Timeline::height(const EditContext& ctx) const {
  const std::size_t all = timelineRows(ctx.session().doc(), ctx.selectedPlacement()).size();
  const std::size_t rows = std::min(kMaxRows, all) + (all > kMaxRows ? 1 : 0);
  const float line = ImGui::GetFrameHeightWithSpacing();
  return ImGui::GetStyle().WindowPadding.y * 2 + line * float(1 + (selected_ ? 1 : 0) + rows) + 2;
}

void Timeline::forget() {
  playing_ = false;
  selected_.reset();
  drag_.reset();
  pendingDuration_.reset();
}

void Timeline::playPause() {
  playing_ = !playing_;
  last_ = Clock::now();
}

bool Timeline::takeTimeChanged() {
  const bool c = timeChanged_;
  timeChanged_ = false;
  return c;
}

void Timeline::setTime(EditContext& ctx, double t) {
  if (t == ctx.session().time()) return;
  ctx.finishGestures();
  ctx.session().setTime(t);
  timeChanged_ = true;
}

void Timeline::tick(EditContext& ctx, Clock::time_point now) {
  if (!playing_) return;
  const double dt = std::chrono::duration<double>(now - last_).count();
  last_ = now;
  const double end = ctx.session().doc().animation.empty() ? 0 : timelineEnd(ctx.session().doc(), 0);
  if (!(end > 0)) {
    playing_ = false;
    return;
  }
  double t = ctx.session().time() + std::clamp(dt, 0.0, 0.25);
  if (t > end) t = 0;  // from the start again
  setTime(ctx, t);
}

void Timeline::draw(EditContext& ctx, WidgetRects& rects, float x, float y, float w) {
  EditSession& session = ctx.session();
  const scene::Scene& doc = session.doc();
  // A selection that an edit (undo, a removed key) left behind is dropped.
  if (selected_ && (selected_->track >= doc.animation.tracks.size() ||
                    selected_->key >= doc.animation.tracks[selected_->track].keys.size()))
    selected_.reset();
  const auto rows = timelineRows(doc, ctx.selectedPlacement());
  ImGui::SetNextWindowPos(ImVec2(x, y));
  ImGui::SetNextWindowSize(ImVec2(w, height(ctx)));
  ImGui::SetNextWindowBgAlpha(0.92f);
  ImGui::Begin("Timeline", nullptr,
               ImGuiWindowFlags_NoDecoration | ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoSavedSettings);
  const double end = timelineEnd(doc, kDefaultEnd);
  if (ImGui::Button(playing_ ? "pause" : "play", ImVec2(50, 0))) playPause();
  if (ImGui::IsItemHovered()) ImGui::SetTooltip("play the animation from this time (Space)");
  recordItem(rects, "play", 0, 1, false);
  ImGui::SameLine();
  ImGui::SetNextItemWidth(std::max(80.0f, w - kLabelWidth - 300));
  EditorField time;
  time.target = EditorField::Target::Other;
  time.label = "time";
  time.value = session.time();
  time.lo = 0;
  time.hi = std::max(end, session.time());
  time.format = "t = %.2f s";
  time.hasTooltip = true;
  time.tooltip = "the time the model is cut at (drag to scrub)";
  double v = 0;
  bool activated = false, deactivated = false;
  if (drawSlider(time, rects, v, activated, deactivated)) setTime(ctx, v);
  ImGui::SameLine();
  ImGui::SetNextItemWidth(150);
  EditorField duration;
  duration.target = EditorField::Target::Other;
  duration.label = "duration";
  duration.value = pendingDuration_.value_or(doc.animation.duration > 0 ? doc.animation.duration : doc.animation.endTime());
  duration.lo = 0.1;
  duration.hi = 600;
  duration.logarithmic = true;
  duration.format = doc.animation.duration > 0 || pendingDuration_ ? "%.3g s"
                    : doc.animation.empty()                         ? "none"
                                                                    : "%.3g s (last key)";
  duration.hasTooltip = true;
  duration.tooltip = "the animation's duration (what `jianzhi animate` renders); unset: until its last key";
  if (drawSlider(duration, rects, v, activated, deactivated)) pendingDuration_ = v;
  if (deactivated && pendingDuration_) {
    setDuration(ctx, *pendingDuration_);
    pendingDuration_.reset();
  }
  bool cameraTracks = false;
  for (const auto& t : doc.animation.tracks) cameraTracks |= isCameraTrack(t);
  if (cameraTracks) {
    ImGui::SameLine();
    if (ImGui::Checkbox("view follows camera", &followCamera_) && followCamera_) timeChanged_ = true;
  }
  if (selected_) drawSelectedKey(ctx, rects);
  drawRows(ctx, rects, rows, time.hi);
  ImGui::End();
}

void Timeline::drawSelectedKey(EditContext& ctx, WidgetRects& rects) {
  const scene::Scene& doc = ctx.session().doc();
  const scene::Track& tr = doc.animation.tracks[selected_->track];
  ImGui::Text("key of %s:", trackLabel(tr).c_str());
  ImGui::SameLine();
  ImGui::SetNextItemWidth(180);
  EditorField t;
  t.target = EditorField::Target::Other;
  t.label = "key time";
  t.value = drag_ ? drag_->t : tr.keys[selected_->key].t;
  t.lo = 0;
  t.hi = std::max(timelineEnd(doc, kDefaultEnd), t.value);
  t.format = "at %.2f s";
  double v = 0;
  bool activated = false, deactivated = false;
  if (drawSlider(t, rects, v, activated, deactivated)) drag_ = KeyDrag{*selected_, v, true};
  if (deactivated && drag_) {
    const KeyDrag d = *drag_;
    drag_.reset();
    moveKeyTo(ctx, d.key.track, d.key.key, d.t);
    selected_.reset();  // its index may have changed
    return;
  }
  ImGui::SameLine();
  if (ImGui::Button("delete key")) {
    const Key k = *selected_;
    selected_.reset();
    moveKeyTo(ctx, k.track, k.key, std::nullopt);
    return;
  }
  recordItem(rects, "delete key", 0, 1, false);
  if (tr.kind == scene::TrackKind::Visible) return;  // always step
  static const char* names[] = {"step", "linear", "smooth"};
  static const scene::Interpolation modes[] = {scene::Interpolation::Step, scene::Interpolation::Linear,
                                               scene::Interpolation::Smooth};
  for (int m = 0; m < 3; ++m) {
    ImGui::SameLine();
    if (ImGui::RadioButton(names[m], tr.interpolation == modes[m])) {
      setInterpolation(ctx, selected_->track, modes[m]);
      return;
    }
    recordItem(rects, names[m], 0, 1, false);
  }
}

void Timeline::drawRows(EditContext& ctx, WidgetRects& rects, const std::vector<TimelineRow>& rows, double end) {
  ImDrawList* dl = ImGui::GetWindowDrawList();
  const float rowH = ImGui::GetFrameHeight();
  const float x0 = ImGui::GetCursorScreenPos().x + kLabelWidth;
  const float x1 = ImGui::GetWindowPos().x + ImGui::GetWindowWidth() - ImGui::GetStyle().WindowPadding.x - 6;
  auto xAt = [&](double t) { return x0 + float(t / end) * (x1 - x0); };
  auto tAt = [&](float x) { return std::clamp(double(x - x0) / double(x1 - x0) * end, 0.0, end); };
  const double now = ctx.session().time();
  for (std::size_t r = 0; r < rows.size() && r < kMaxRows; ++r) {
    const TimelineRow& row = rows[r];
    const ImVec2 p = ImGui::GetCursorScreenPos();
    ImGui::TextUnformatted(row.label.c_str());
    const float cy = p.y + rowH / 2;
    dl->AddLine(ImVec2(x0, cy), ImVec2(x1, cy), IM_COL32(170, 160, 150, 255));
    dl->AddLine(ImVec2(xAt(now), p.y), ImVec2(xAt(now), p.y + rowH), IM_COL32(200, 16, 46, 255), 1.5f);
    for (std::size_t k = 0; k < row.keys.size(); ++k) {
      const bool isSelected = selected_ && selected_->track == row.track && selected_->key == k;
      const bool dragged = drag_ && drag_->key.track == row.track && drag_->key.key == k;
      const double kt = dragged ? drag_->t : row.keys[k];
      const float kx = xAt(kt);
      ImGui::SetCursorScreenPos(ImVec2(kx - rowH / 2, p.y));
      const std::string id = "keyframe " + row.label + " " + std::to_string(k);
      ImGui::InvisibleButton(id.c_str(), ImVec2(rowH, rowH));
      recordItem(rects, id, 0, 1, false);
      if (ImGui::IsItemActivated()) drag_ = KeyDrag{{row.track, k}, row.keys[k], false};
      if (ImGui::IsItemActive() && drag_ && ImGui::IsMouseDragging(ImGuiMouseButton_Left, 2)) {
        drag_->t = tAt(ImGui::GetIO().MousePos.x);
        drag_->moved = true;
      }
      if (ImGui::IsItemDeactivated() && drag_) {
        const KeyDrag d = *drag_;
        drag_.reset();
        if (d.moved) {
          selected_.reset();
          moveKeyTo(ctx, d.key.track, d.key.key, d.t);
          return;
        }
        selected_ = d.key;  // a click selects the key and goes to its time
        setTime(ctx, row.keys[k]);
        return;
      }
      if (ImGui::IsItemHovered()) ImGui::SetTooltip("%s at %.3g s (click: select, drag: move)", row.label.c_str(), kt);
      const float s = rowH * 0.32f;
      const ImVec2 q[4] = {{kx, cy - s}, {kx + s, cy}, {kx, cy + s}, {kx - s, cy}};
      dl->AddConvexPolyFilled(q, 4, isSelected || dragged ? IM_COL32(200, 16, 46, 255) : IM_COL32(214, 160, 20, 255));
    }
    ImGui::SetCursorScreenPos(ImVec2(p.x, p.y + ImGui::GetFrameHeightWithSpacing()));
  }
  if (rows.size() > kMaxRows) ImGui::TextDisabled("(%zu more tracks: select a placement)", rows.size() - kMaxRows);
}

}  // namespace jz::app

#include "app/status_bar.h"

#include <imgui.h>

#include <cmath>
#include <cstdio>

namespace jz::app {

std::string statusStats(std::size_t faces, double frameMs, double cutMs) {
  char stats[160];
  std::snprintf(stats, sizeof stats, "%zu faces | frame %3d ms | cut %3d ms |", faces, int(std::lround(frameMs)),
                int(std::lround(cutMs)));
  return stats;
}

StatusLines statusLines(const std::string& message, float width, std::size_t maxLines, const TextMeasure& measure) {
  StatusLines out;
  out.lines = wrapText(message, width, measure);
  if (out.lines.size() <= maxLines) return out;
  out.clipped = true;
  out.lines.resize(maxLines);
  std::string& last = out.lines.back();
  while (!last.empty() && measure(last + "...") > width) last.pop_back();
  last += "...";
  return out;
}

namespace {

float statsWidth() { return ImGui::CalcTextSize(statusStats(999999, 999, 999).c_str()).x + ImGui::GetStyle().ItemSpacing.x; }

}  // namespace

float StatusBar::layout(const EditSession& session) {
  const ImGuiIO& io = ImGui::GetIO();
  message_ = (session.dirty() ? "* " : "") + session.message();
  const float width = io.DisplaySize.x - statsWidth() - 2 * ImGui::GetStyle().WindowPadding.x;
  lines_ = statusLines(message_, std::max(width, 50.0f), kMaxLines,
                       [](const std::string& s) { return ImGui::CalcTextSize(s.c_str()).x; });
  height_ = ImGui::GetFrameHeight() + 6 + float(lines_.lines.size() - 1) * ImGui::GetTextLineHeightWithSpacing();
  return height_;
}

void StatusBar::draw(const EditSession& session, double lastFrameMs, std::size_t frameCount, Clock::time_point now) {
  const ImGuiIO& io = ImGui::GetIO();
  if (height_ <= 0) layout(session);
  ImGui::SetNextWindowPos(ImVec2(0, io.DisplaySize.y - height_));
  ImGui::SetNextWindowSize(ImVec2(io.DisplaySize.x, height_));
  ImGui::Begin("status", nullptr,
               ImGuiWindowFlags_NoDecoration | ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoSavedSettings);
  if (facesRevision_ != session.liveRevision()) {
    faces_ = session.live().liveFaceCount();
    facesRevision_ = session.liveRevision();
  }
  const double frameMs = frameTime_.update(lastFrameMs, frameCount, now);
  ImGui::TextUnformatted(statusStats(faces_, frameMs, session.lastCutMs()).c_str());
  ImGui::SameLine(statsWidth() + ImGui::GetStyle().WindowPadding.x);
  ImGui::BeginGroup();
  for (const std::string& l : lines_.lines) ImGui::TextUnformatted(l.c_str());
  ImGui::EndGroup();
  if (lines_.clipped && ImGui::IsWindowHovered()) {
    ImGui::BeginTooltip();
    ImGui::PushTextWrapPos(io.DisplaySize.x * 0.6f);
    ImGui::TextUnformatted(message_.c_str());
    ImGui::PopTextWrapPos();
    ImGui::EndTooltip();
  }
  ImGui::End();
  height_ = 0;
}

}  // namespace jz::app

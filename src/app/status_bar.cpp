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

void StatusBar::draw(const EditSession& session, double lastFrameMs, std::size_t frameCount, Clock::time_point now) {
  const ImGuiIO& io = ImGui::GetIO();
  const float h = ImGui::GetFrameHeight() + 6;
  ImGui::SetNextWindowPos(ImVec2(0, io.DisplaySize.y - h));
  ImGui::SetNextWindowSize(ImVec2(io.DisplaySize.x, h));
  ImGui::Begin("status", nullptr,
               ImGuiWindowFlags_NoDecoration | ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoSavedSettings);
  if (facesRevision_ != session.liveRevision()) {
    faces_ = session.live().liveFaceCount();
    facesRevision_ = session.liveRevision();
  }
  const double frameMs = frameTime_.update(lastFrameMs, frameCount, now);
  ImGui::TextUnformatted(statusStats(faces_, frameMs, session.lastCutMs()).c_str());
  ImGui::SameLine();
  ImGui::Text("%s%s", session.dirty() ? "* " : "", session.message().c_str());
  ImGui::End();
}

}  // namespace jz::app

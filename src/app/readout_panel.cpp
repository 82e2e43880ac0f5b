#include "app/readout_panel.h"

#include <imgui.h>

#include <cstdio>

#include "scene/place_pattern.h"

namespace jz::app {
namespace {

template <typename... Args>
std::string format(const char* f, Args... args) {
  char buf[256];
  std::snprintf(buf, sizeof buf, f, args...);
  return buf;
}

void drawLines(const std::vector<ReadoutLine>& lines) {
  for (const ReadoutLine& l : lines)
    if (l.tone == ReadoutLine::Tone::Warning)
      ImGui::TextColored(ImVec4(0.8f, 0.4f, 0, 1), "%s", l.text.c_str());
    else
      ImGui::TextUnformatted(l.text.c_str());
}

}  // namespace

std::vector<ReadoutLine> readoutLines(const Readout& r, bool warnCoverage) {
  std::vector<ReadoutLine> lines = {
      {format("region: %zu faces, k = %.2f", r.regionFaces, r.k)},
      {format("angle s1/s2: max %.3f, mean %.3f", r.distortion.maxAngle, r.distortion.meanAngle)},
      {format("area s1*s2: %.3f .. %.3f", r.distortion.minArea, r.distortion.maxArea)},
      {format("region covers %.1f%% of the model", 100 * r.regionShare)},
  };
  if (warnCoverage && r.regionShare > scene::kCoverageWarning)
    lines.push_back({format("warning: more than %.0f%% of the model", 100 * scene::kCoverageWarning),
                     ReadoutLine::Tone::Warning});
  return lines;
}

void drawPlacementReadout(EditSession& session, std::size_t i) {
  ImGui::Separator();
  const PlacementState& st = session.states()[i];
  if (st.cut) {
    ImGui::TextColored(ImVec4(0.1f, 0.5f, 0.1f, 1), "cut");
  } else {
    ImGui::PushTextWrapPos();
    ImGui::TextColored(ImVec4(0.75f, 0.1f, 0.1f, 1), "preview only, not cut: %s", st.message.c_str());
    ImGui::PopTextWrapPos();
  }
  if (session.gestureIndex()) return;
  const Readout& r = session.readout(i);
  if (r.error.empty()) drawLines(readoutLines(r, true));
}

void drawDraftReadout(const Readout& d) {
  ImGui::Separator();
  if (d.error.empty()) {
    ImGui::TextColored(ImVec4(0.6f, 0.45f, 0.0f, 1), "drawing: preview");
    drawLines(readoutLines(d, false));
  } else {
    ImGui::PushTextWrapPos();
    ImGui::TextColored(ImVec4(0.75f, 0.1f, 0.1f, 1), "drawing, not placeable: %s", d.error.c_str());
    ImGui::PopTextWrapPos();
  }
}

}  // namespace jz::app

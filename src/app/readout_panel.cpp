#include "app/readout_panel.h"

#include <imgui.h>

#include <cstdio>

#include "scene/place_pattern.h"

namespace jz::app {
namespace {

template <typename... Args>
std::string format(const char* f, Args... args) {
  char buf[512];
  std::snprintf(buf, sizeof buf, f, args...);
  return buf;
}

ImVec4 colourOf(ReadoutLine::Tone t) {
  switch (t) {
    case ReadoutLine::Tone::Warning: return ImVec4(0.8f, 0.4f, 0, 1);
    case ReadoutLine::Tone::Good: return ImVec4(0.1f, 0.5f, 0.1f, 1);
    case ReadoutLine::Tone::Failure: return ImVec4(0.75f, 0.1f, 0.1f, 1);
    case ReadoutLine::Tone::Preview: return ImVec4(0.6f, 0.45f, 0.0f, 1);
    case ReadoutLine::Tone::Plain: break;
  }
  return ImGui::GetStyleColorVec4(ImGuiCol_Text);
}

void drawLines(const std::vector<ReadoutLine>& lines) {
  ImGui::PushTextWrapPos();  // every line whole, wrapped to the panel
  for (const ReadoutLine& l : lines) {
    ImGui::PushStyleColor(ImGuiCol_Text, colourOf(l.tone));
    ImGui::TextUnformatted(l.text.c_str());
    ImGui::PopStyleColor();
  }
  ImGui::PopTextWrapPos();
}

}  // namespace

std::string regionWords(const scene::RegionSpec& region, double k) {
  // As `jianzhi apply` says it: a circle's factor, a strip's width, or the drawn boundary.
  if (region.mode == scene::RegionMode::Strip) return format("strip %.3g wide", k * region.width);
  if (region.mode == scene::RegionMode::Boundary) return "inside the drawn boundary";
  return format("k = %.3g", k);
}

std::vector<ReadoutLine> readoutLines(const Readout& r, bool warnCoverage, const scene::RegionSpec& region) {
  std::vector<ReadoutLine> lines = {
      {region.mode == scene::RegionMode::Circle ? format("region: %zu faces, k = %.2f", r.regionFaces, r.k)
                               : format("region: %zu faces, %s", r.regionFaces, regionWords(region, r.k).c_str())},
      {format("angle s1/s2: max %.3f, mean %.3f", r.distortion.maxAngle, r.distortion.meanAngle)},
      {format("area s1*s2: %.3f .. %.3f", r.distortion.minArea, r.distortion.maxArea)},
      {format("region covers %.1f%% of the model", 100 * r.regionShare)},
  };
  if (warnCoverage && r.regionShare > scene::kCoverageWarning)
    lines.push_back({format("warning: more than %.0f%% of the model", 100 * scene::kCoverageWarning),
                     ReadoutLine::Tone::Warning});
  return lines;
}

std::vector<ReadoutLine> reportLines(const scene::PlaceReport& r, const scene::RegionSpec& region, const std::string& who) {
  std::vector<ReadoutLine> lines = {
      {format("%s%zu %s cut, region %zu faces (%s)", who.c_str(), r.patternLoops, r.patternLoops == 1 ? "loop" : "loops", r.regionFaces,
              regionWords(region, r.k).c_str())},
      {format("%shole %.3g x pattern area", who.c_str(), r.areaRatio)},
      {format("%slocal scale %.3g .. %.3g", who.c_str(), r.minScale, r.maxScale)},
      // The reach only for a circle: a drawn region's pattern follows the region, not a radius.
      {region.mode == scene::RegionMode::Circle ? format("%sreach %.3g pattern radii, chart %s", who.c_str(), r.reach, r.chartMethod.c_str())
                               : format("%schart %s", who.c_str(), r.chartMethod.c_str())},
  };
  if (!r.note.empty()) lines.push_back({who + r.note});
  for (const std::string& w : r.warnings)
    lines.push_back({"warning: " + who + w + " (cut anyway: params.check = 1)", ReadoutLine::Tone::Warning});
  if (r.regionShare > scene::kCoverageWarning)
    lines.push_back({format("warning: %sits region covers %.0f%% of the model's surface (more than %.0f%%): the cut "
                            "may take more than meant; scale the pattern down or lower the region's k",
                            who.c_str(), 100 * r.regionShare, 100 * scene::kCoverageWarning),
                     ReadoutLine::Tone::Warning});
  return lines;
}

ReadoutLine placementStatus(const EditSession& session, std::size_t i) {
  const PlacementState& st = session.states()[i];
  if (session.gestureIndex() == i) {
    // Being edited: shown as a preview, cut when the gesture ends. Not a failure unless the
    // preview itself says the placement cannot be cut where it is.
    if (st.message.empty()) return {"preview while editing: cut when let go", ReadoutLine::Tone::Preview};
    return {"preview, cannot be cut like this: " + st.message, ReadoutLine::Tone::Warning};
  }
  if (st.hidden) return {"hidden at this time (its visibility track)", ReadoutLine::Tone::Plain};
  if (st.cut) return {"cut", ReadoutLine::Tone::Good};
  return {"not cut: " + st.message, ReadoutLine::Tone::Failure};
}

void drawPlacementReadout(EditSession& session, std::size_t i) {
  ImGui::Separator();
  drawLines({placementStatus(session, i)});
  const PlacementState& st = session.states()[i];
  if (session.gestureIndex()) return;
  const scene::RegionSpec& region = session.doc().placements[i].region;
  if (st.cut) {
    drawLines(reportLines(st.report, region));
    if (st.partnerReport) drawLines(reportLines(*st.partnerReport, region, "partner: "));
  }
  const Readout& r = session.readout(i);
  if (!r.error.empty()) return;
  std::vector<ReadoutLine> lines = readoutLines(r, !st.cut, region);
  if (st.cut) lines.erase(lines.begin());  // the region's faces and k: the cut's line has them
  drawLines(lines);
}

void drawDraftReadout(const Readout& d, const scene::RegionSpec& region) {
  ImGui::Separator();
  if (d.error.empty()) {
    drawLines({{"drawing: preview", ReadoutLine::Tone::Preview}});
    drawLines(readoutLines(d, false, region));
  } else {
    drawLines({{"drawing, not placeable: " + d.error, ReadoutLine::Tone::Failure}});
  }
}

}  // namespace jz::app

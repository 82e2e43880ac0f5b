#include "app/placement_list.h"

#include <imgui.h>

namespace jz::app {

std::vector<PlacementRow> placementRows(const EditContext& ctx) {
  const EditSession& session = ctx.session();
  const auto& placements = session.doc().placements;
  std::vector<PlacementRow> rows;
  for (std::size_t i = 0; i < placements.size(); ++i) {
    const PlacementState& st = session.states()[i];
    PlacementRow r;
    r.index = i;
    // Being edited is not a failure: the row says which it is.
    const bool editing = session.gestureIndex() == i;
    const char* state = editing ? "  [editing]" : st.hidden ? "  [hidden]" : st.cut ? "" : "  [not cut]";
    r.label = std::to_string(i) + "  " + placements[i].pattern + (placements[i].mirror ? "  + mirror" : "") + state;
    r.cut = st.cut;
    r.selected = ctx.selected && *ctx.selected == i;
    r.why = editing || st.cut ? "" : st.message;
    rows.push_back(std::move(r));
  }
  return rows;
}

void drawPlacementList(EditContext& ctx) {
  const std::vector<PlacementRow> rows = placementRows(ctx);
  ImGui::Text("Placements (%zu)", rows.size());
  for (const PlacementRow& r : rows) {
    const std::string id = r.label + "##placement" + std::to_string(r.index);
    if (ImGui::Selectable(id.c_str(), r.selected)) ctx.selected = r.index;
    if (!r.why.empty() && ImGui::IsItemHovered()) {
      ImGui::BeginTooltip();
      ImGui::PushTextWrapPos(ImGui::GetFontSize() * 40);
      ImGui::TextUnformatted(r.why.c_str());
      ImGui::PopTextWrapPos();
      ImGui::EndTooltip();
    }
  }
}

}  // namespace jz::app

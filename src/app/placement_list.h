#pragma once
// The placement list panel: one row per placement of the document, its index, pattern, mirror
// and whether it is cut, being edited, hidden at this time or not cut (hovering says why, in
// full); a click selects it.
// placementRows is the list without ImGui.
#include <string>
#include <vector>

#include "app/edit_context.h"

namespace jz::app {

struct PlacementRow {
  std::size_t index = 0;
  std::string label;  // "0  eye1  + mirror  [not cut]"
  bool cut = false;
  bool selected = false;
  std::string why;  // why it is not cut (empty while it is edited)
};

std::vector<PlacementRow> placementRows(const EditContext& ctx);
void drawPlacementList(EditContext& ctx);

}  // namespace jz::app

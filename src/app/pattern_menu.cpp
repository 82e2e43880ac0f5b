#include "app/pattern_menu.h"

#include <imgui.h>

#include <algorithm>

#include "app/ui_widgets.h"

namespace jz::app {

bool menuHighlights(const EditContext& ctx, const std::string& id) {
  const bool chosen = !ctx.selected && ctx.next.pattern == id;
  const auto i = ctx.selectedPlacement();
  return chosen || (i && ctx.session().doc().placements[*i].pattern == id);
}

namespace {

void drawThumbnail(const PatternThumbnail& t, ImDrawList* dl, ImVec2 p0, float cell, bool current, bool hovered) {
  dl->AddRectFilled(p0, ImVec2(p0.x + cell, p0.y + cell),
                    current ? IM_COL32(250, 226, 180, 255) : hovered ? IM_COL32(240, 234, 222, 255)
                                                                      : IM_COL32(252, 250, 245, 255),
                    4);
  dl->AddRect(p0, ImVec2(p0.x + cell, p0.y + cell), current ? IM_COL32(200, 16, 46, 255) : IM_COL32(180, 170, 160, 255), 4);
  const ImU32 red = IM_COL32(200, 16, 46, 255);
  auto at = [&](const Vec2& q) { return ImVec2(p0.x + float(q.x) * cell, p0.y + float(q.y) * cell); };
  for (std::size_t k = 0; k + 2 < t.triangles.size(); k += 3)
    dl->AddTriangleFilled(at(t.triangles[k]), at(t.triangles[k + 1]), at(t.triangles[k + 2]), red);
  if (!t.error.empty()) dl->AddText(ImVec2(p0.x + 4, p0.y + 4), IM_COL32(0, 0, 0, 255), "?");
}

}  // namespace

std::vector<std::string> menuLabelLines(const std::string& id, float width,
                                        const std::function<float(const std::string&)>& measure) {
  // Parts end after each hyphen; lines take whole parts while they fit.
  std::vector<std::string> parts;
  for (std::size_t at = 0; at < id.size();) {
    const std::size_t h = id.find('-', at);
    const std::size_t end = h == std::string::npos ? id.size() : h + 1;
    parts.push_back(id.substr(at, end - at));
    at = end;
  }
  std::vector<std::string> lines;
  std::string line;
  for (const std::string& part : parts) {
    if (!line.empty() && measure(line + part) > width) {
      lines.push_back(line);
      line.clear();
    }
    line += part;
    // A part wider than the cell alone: broken between letters.
    while (line.size() > 1 && measure(line) > width) {
      std::size_t n = line.size() - 1;
      while (n > 1 && measure(line.substr(0, n)) > width) --n;
      lines.push_back(line.substr(0, n));
      line = line.substr(n);
    }
  }
  if (!line.empty()) lines.push_back(line);
  return lines;
}

float menuCellWidth() { return 56 * ImGui::GetIO().FontGlobalScale; }

void drawPatternMenu(EditContext& ctx, WidgetRects& rects) {
  ImGui::TextUnformatted("Pattern menu: pick one, click the model");
  const float cell = menuCellWidth();
  const float labelWidth = cell + 8;  // a label may be a little wider than its picture
  const int columns = std::max(1, int(ImGui::GetContentRegionAvail().x / (labelWidth + ImGui::GetStyle().ItemSpacing.x)));
  const auto& patterns = ctx.patterns();
  // Two rows of thumbnails in view, the rest scrolled to: the editor below keeps its place
  // in the panel however many patterns there are.
  const ImGuiStyle& style = ImGui::GetStyle();
  const float row = cell + 2 * ImGui::GetTextLineHeightWithSpacing() + style.ItemSpacing.y;  // labels of two lines
  const int rows = int((patterns.size() + std::size_t(columns) - 1) / std::size_t(columns));
  ImGui::BeginChild("pattern grid", ImVec2(0, std::min(rows, 2) * row + (rows > 2 ? style.ItemSpacing.y : 0)));
  ImDrawList* dl = ImGui::GetWindowDrawList();
  for (std::size_t i = 0; i < patterns.size(); ++i) {
    const PatternThumbnail& t = patterns[i];
    if (i % columns) ImGui::SameLine();
    ImGui::BeginGroup();
    const ImVec2 p0 = ImGui::GetCursorScreenPos();
    const bool current = menuHighlights(ctx, t.id);
    if (ImGui::InvisibleButton(t.id.c_str(), ImVec2(cell, cell))) ctx.choosePattern(t.id);
    recordItem(rects, t.id, 0, 1, false);
    const bool hovered = ImGui::IsItemHovered();
    drawThumbnail(t, dl, p0, cell, current, hovered);
    if (hovered) {
      ImGui::BeginTooltip();
      ImGui::PushTextWrapPos(ImGui::GetFontSize() * 30);
      ImGui::Text("%s: %s", t.id.c_str(), t.title.c_str());
      if (!t.error.empty()) ImGui::TextUnformatted(t.error.c_str());
      ImGui::PopTextWrapPos();
      ImGui::EndTooltip();
    }
    // The whole id under the picture, wrapped at its hyphens (the tooltip has the title).
    for (const std::string& line : menuLabelLines(t.id, labelWidth,
                                                  [](const std::string& s) { return ImGui::CalcTextSize(s.c_str()).x; }))
      ImGui::TextUnformatted(line.c_str());
    ImGui::EndGroup();
  }
  ImGui::EndChild();
}

}  // namespace jz::app

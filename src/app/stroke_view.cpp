#include "app/stroke_view.h"

#include <imgui.h>

#include <vector>

namespace jz::app {

void drawStrokePoints(const StrokeTool& stroke, const Camera& cam, double scaleX, double scaleY) {
  if (!stroke.active() || stroke.world().empty()) return;
  const float sx = float(1 / scaleX), sy = float(1 / scaleY);
  ImDrawList* dl = ImGui::GetBackgroundDrawList();
  std::vector<ImVec2> pts;
  for (const Vec3& w : stroke.world()) {
    const Vec3 q = cam.project(w);
    pts.emplace_back(float(q.x + 0.5) * sx, float(q.y + 0.5) * sy);
  }
  const ImU32 ink = IM_COL32(20, 60, 200, 255);
  dl->AddPolyline(pts.data(), int(pts.size()), ink, stroke.closed() ? ImDrawFlags_Closed : ImDrawFlags_None, 2.0f);
  if (!stroke.freehand())  // a freehand stroke is its line; points clicked are marked
    for (const ImVec2& q : pts) dl->AddCircleFilled(q, 4.0f, ink);
}

}  // namespace jz::app

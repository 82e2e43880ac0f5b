#include "app/place_tool.h"

#include <cmath>
#include <sstream>

namespace jz::app {

std::size_t placeAt(EditContext& ctx, const Pick& hit) {
  scene::Scene next = ctx.session().doc();
  scene::Placement p = ctx.next;
  p.anchor = {};
  p.anchor.surface = hit.base;
  next.placements.push_back(p);
  const std::size_t i = next.placements.size() - 1;
  ctx.session().commit(std::move(next), "placed '" + p.pattern + "' as placement " + std::to_string(i));
  ctx.selected = i;
  return i;
}

void clickAt(EditContext& ctx, const std::optional<Pick>& hit, std::optional<std::size_t> placement,
             const Vec2& at) {
  EditSession& session = ctx.session();
  if (placement) {
    ctx.selected = placement;
    session.setMessage("selected placement " + std::to_string(*placement) + " (" +
                       session.doc().placements[*placement].pattern + ")");
  } else if (hit) {
    placeAt(ctx, *hit);
  } else {
    std::ostringstream os;
    os << "nothing under the cursor at (" << std::lround(at.x) << ", " << std::lround(at.y)
       << "): click on the model to place '" << ctx.next.pattern << "'";
    session.setMessage(os.str());
  }
}

}  // namespace jz::app

#include "app/edit_context.h"

namespace jz::app {

EditContext::EditContext(EditSession& session, std::vector<PatternThumbnail> patterns)
    : session_(&session), patterns_(std::move(patterns)) {
  finishGestures = [this] { session_->endGesture(); };
}

void EditContext::setSession(EditSession& session) {
  session_ = &session;
  diagonalOf_ = nullptr;
  selected.reset();
  pickPartnerFor.reset();
}

std::optional<std::size_t> EditContext::selectedPlacement() const {
  if (selected && *selected < session_->doc().placements.size()) return selected;
  return std::nullopt;
}

const scene::Placement& EditContext::shownPlacement() const {
  const auto i = selectedPlacement();
  return i ? session_->shown(*i) : next;
}

void EditContext::choosePattern(const std::string& chosen) {
  const std::string id = chosen;  // chosen may be next.pattern itself, which the next line clears
  next = {};
  next.pattern = id;
  next.scale = defaultScale(id);
  selected.reset();
}

std::optional<double> EditContext::unitRadius(const std::string& id) const {
  std::optional<double> r;
  for (const auto& t : patterns_)
    if (t.id == id) r = t.unitRadius;
  return r;
}

double EditContext::defaultScale(const std::string& id) {
  return 0.025 * modelDiagonal() / unitRadius(id).value_or(1.0);
}

double EditContext::modelDiagonal() {
  if (diagonalOf_ != &session_->base()) {
    diagonal_ = session_->base().bounds().diagonal();
    diagonalOf_ = &session_->base();
  }
  return diagonal_;
}

}  // namespace jz::app

#pragma once
// The readouts of a placement's chart (paper §5.1) in the editor panel: the region's faces and
// k, the distortion under the pattern, the share of the model its region covers, and whether
// the placement is cut or why it stays a preview. readoutLines is the text, without ImGui.
#include <string>
#include <vector>

#include "app/edit_session.h"

namespace jz::app {

struct ReadoutLine {
  enum class Tone { Plain, Warning };
  std::string text;
  Tone tone = Tone::Plain;
};

/// The lines for r: region, angle and area distortion, coverage; with warnCoverage, a warning
/// when the region covers more than scene::kCoverageWarning of the model.
std::vector<ReadoutLine> readoutLines(const Readout& r, bool warnCoverage);

/// Placement i's state (cut, or why not) and, outside a gesture, its readout.
void drawPlacementReadout(EditSession& session, std::size_t i);
/// The draft of a region being drawn: its readout, or why it cannot be placed.
void drawDraftReadout(const Readout& draft);

}  // namespace jz::app

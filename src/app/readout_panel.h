#pragma once
// The readouts of a placement in the editor panel: whether it is cut, a preview being edited,
// or why it is not cut (in full, wrapped); the cut's figures as `jianzhi apply` reports them
// (hole over pattern area, the chart's local scale over the pattern, reach in pattern radii,
// the chart used, the manufacturability warnings of params.check = 1, a region over a
// quarter of the model); and the chart's distortion (paper §5.1). The *Lines functions are
// the text, without ImGui.
#include <string>
#include <vector>

#include "app/edit_session.h"

namespace jz::app {

struct ReadoutLine {
  enum class Tone { Plain, Warning, Good, Failure, Preview };
  std::string text;
  Tone tone = Tone::Plain;
};

/// What a region is, as `jianzhi apply` says it: "k = 1.5" for a circle, "strip 0.07 wide"
/// (k times the width), "inside the drawn boundary".
std::string regionWords(const scene::RegionSpec& region, double k);

/// The lines for r: region (its faces and what it is), angle and area distortion, coverage;
/// with warnCoverage, a warning when the region covers more than scene::kCoverageWarning of
/// the model.
std::vector<ReadoutLine> readoutLines(const Readout& r, bool warnCoverage, const scene::RegionSpec& region = {});

/// The figures of a cut (scene::PlaceReport): loops, region (regionWords), hole / pattern
/// area, local scale min..max, reach (a circle region's only), chart, note; then each
/// warning, and the coverage warning. who: "" for the placement, "partner: " for its mirror
/// partner's lines.
std::vector<ReadoutLine> reportLines(const scene::PlaceReport& r, const scene::RegionSpec& region,
                                     const std::string& who = "");

/// What placement i is now: cut (Good), a preview while it is edited (Preview, or Warning
/// when the preview cannot be cut where it is), hidden at this time, or not cut and why
/// (Failure). One line, the reason in full.
ReadoutLine placementStatus(const EditSession& session, std::size_t i);

/// Placement i's status, its cut's figures and, outside a gesture, its chart's readout.
void drawPlacementReadout(EditSession& session, std::size_t i);
/// The draft of a region being drawn: its readout, or why it cannot be placed.
void drawDraftReadout(const Readout& draft, const scene::RegionSpec& region);

}  // namespace jz::app

#pragma once
// What the viewer's input tools and panels act on, apart from any window: the edit session
// (the document, its cut and undo), the selected placement, the next placement a click makes,
// and the pattern menu's entries (for default scales and hit radii). The tools and panels take
// it per call, so a newly opened scene is one setSession away.
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "app/edit_session.h"
#include "app/param_ranges.h"
#include "app/pattern_thumbnail.h"

namespace jz::app {

class EditContext {
 public:
  /// patterns: the menu's entries (makePatternThumbnails()); none is allowed (unit radii of 1).
  EditContext(EditSession& session, std::vector<PatternThumbnail> patterns);
  EditContext(const EditContext&) = delete;
  EditContext& operator=(const EditContext&) = delete;

  [[nodiscard]] EditSession& session() const { return *session_; }
  /// Another document (File > Open): forgets the selection and the model's cached size.
  void setSession(EditSession& session);
  [[nodiscard]] const std::vector<PatternThumbnail>& patterns() const { return patterns_; }

  /// The selected placement, when it still names one of the document's.
  [[nodiscard]] std::optional<std::size_t> selectedPlacement() const;
  /// The value the editor shows: the selected placement, else the next one.
  [[nodiscard]] const scene::Placement& shownPlacement() const;

  /// Pattern `id` becomes the next placement, at its defaults and default scale; nothing is
  /// selected.
  void choosePattern(const std::string& id);
  /// The radius of pattern `id` about its anchor at scale 1 (pattern units); nullopt for a
  /// pattern the menu does not list.
  [[nodiscard]] std::optional<double> unitRadius(const std::string& id) const;
  /// A new pattern's scale: its radius a fortieth of the model's diagonal (the bull's eyes).
  [[nodiscard]] double defaultScale(const std::string& id);
  /// The base mesh's bounding-box diagonal (kept: bounds() visits every vertex).
  [[nodiscard]] double modelDiagonal();

  /// The selected placement (an index of the document's placements, or none).
  std::optional<std::size_t> selected;
  /// What a click places: the pattern chosen in the menu with the editor's values.
  scene::Placement next;
  /// Set by the editor's "partner here": the next click on the model mirrors this placement
  /// in the plane between its anchor and the click (edit_commands.h, mirrorOnto).
  std::optional<std::size_t> pickPartnerFor;
  /// The editor's slider ranges (the values each parameter accepts given the others).
  ParamRanges ranges;
  /// Ends every gesture in progress before an edit of the whole document (set by the owner of
  /// the tools, ViewportTools::finishGestures; by default the session's own gesture).
  std::function<void()> finishGestures;
  /// Pixel anchors of the document's camera on the base mesh (render/anchor_resolver.h); empty
  /// when the document has none.
  PixelResolver resolvePixel;

 private:
  EditSession* session_;
  std::vector<PatternThumbnail> patterns_;
  double diagonal_ = 1;
  const surface::Mesh* diagonalOf_ = nullptr;
};

}  // namespace jz::app

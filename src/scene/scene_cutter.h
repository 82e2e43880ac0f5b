#pragma once
// A document cut into its base mesh: its mirrored placements expanded (scene/mirror.h) and the
// expanded placements brought into the live mesh by the incremental engine (scene/engine.h).
// What `jianzhi apply` does once and the viewer does per edit; anchors come resolved (pixel
// anchors through the GPU: apply/apply_scene.h), so this part needs no Vulkan.
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "scene/engine.h"
#include "scene/mirror.h"
#include "scene/recompute.h"
#include "scene/scene.h"
#include "surface/mesh.h"

namespace jz::scene {

/// Per document placement, after SceneCutter::apply: it and its mirror partner (if any).
struct DocumentPlacementStatus {
  bool cut = false;             // every cut of the entry is in the live mesh
  std::string error;            // why not, without the placement's name (the partner's: "mirror partner: ...")
  PlaceReport report;           // of the placement itself (its partner's in partnerReport)
  std::optional<PlaceReport> partnerReport;
  std::optional<MirrorPlane> plane;  // the plane of a mirrored entry
  std::optional<SurfaceAnchor> partnerAnchor;  // on the base mesh
  /// Whether the entry's pattern (its partner's) was laid out in a chart before any failure
  /// (PlacementStatus::laidOut); true when cut.
  bool laidOut = true, partnerLaidOut = true;
};

class SceneCutter {
 public:
  explicit SceneCutter(surface::Mesh base, EngineOptions options = {});
  ~SceneCutter();
  SceneCutter(const SceneCutter&) = delete;
  SceneCutter& operator=(const SceneCutter&) = delete;

  /// anchors[i]: document placement i's anchor on the base mesh. Strict engine options: throws
  /// jz::Error naming the document placement ("placement 0 (mirror partner): ...") and nothing
  /// changes. keepGoing: an entry whose partner cannot be made (reflection off the surface, on
  /// the plane, a region that cannot be mirrored) is cut alone and reports why.
  /// unresolved (keepGoing, one per document placement): why an entry's anchor or curve could
  /// not be found on the model (a pixel on the background, a stroke off the model); such an
  /// entry is left out of the cut and reported like any failure.
  UpdateStats apply(const Scene& doc, const std::vector<SurfaceAnchor>& anchors,
                    const std::vector<std::string>& unresolved = {});

  /// The plain placements last given to the engine (mirror partners included).
  [[nodiscard]] const ExpandedScene& expanded() const { return expanded_; }
  /// One per document placement of the last apply().
  [[nodiscard]] std::vector<DocumentPlacementStatus> documentStatus() const;
  [[nodiscard]] const Engine& engine() const { return engine_; }
  /// keepGoing: per document placement of the last apply(), why its mirror partner could not
  /// be made (the error names placement i or its partner), none where it was or none was asked for.
  [[nodiscard]] const std::vector<std::optional<Error>>& mirrorErrors() const { return mirrorErrors_; }

 private:
  Engine engine_;
  bool keepGoing_ = false;
  ExpandedScene expanded_;
  std::vector<std::optional<Error>> mirrorErrors_;  // per document placement (keepGoing)
  std::vector<std::string> unresolved_;    // per document placement (keepGoing)
};

/// Expands doc's mirrors placement by placement (scene/mirror.h: expandPlacement).
/// errors: when given, an entry whose partner fails is kept alone and (*errors)[i] says why;
/// when null, the failure throws as expandMirrors does.
/// Entries with a non-empty unresolved[i] are left out (planes[i] empty).
ExpandedScene expandMirrorsEach(const Scene& doc, const surface::Mesh& base,
                                const std::vector<SurfaceAnchor>& anchors,
                                std::vector<std::optional<Error>>* errors,
                                const std::vector<std::string>& unresolved = {});

/// What applying a scene once yields (`jianzhi apply`, `render`, `demo`).
struct AppliedScene {
  RecomputeResult result;                // cut mesh (compacted), face sources, reports
  std::vector<SurfaceAnchor> anchors;    // of the expanded scene (mirror partners included)
  std::vector<PlacementStatus> status;   // per expanded placement, with stage timings
  double cutMs = 0;                      // engine update, no file IO
  double anchorMs = 0;                   // resolving pixel anchors and strokes
  ExpandedScene expanded;                // the plain placements that were cut
  /// keepGoing: per document placement, why its mirror partner could not be made (then the
  /// entry was cut alone and expanded has no partner for it); none where none failed.
  std::vector<std::optional<Error>> mirrorErrors;
  /// keepGoing: per document placement, why its anchor or curve could not be resolved on the
  /// model (then it was left out, and expanded has nothing for it); empty where it was.
  std::vector<std::string> unresolved;
  std::string computePath = "cpu";       // what ran region growth's distances
  std::size_t curveKernelRuns = 0;       // strips whose curve distances the GPU kernel gave
};

/// Expands and cuts s (anchors resolved, one per document placement) with a fresh engine.
/// Strict unless options.keepGoing: throws jz::Error naming the placement; base is untouched.
AppliedScene applyResolved(const surface::Mesh& base, const Scene& s,
                           const std::vector<SurfaceAnchor>& anchors, EngineOptions options = {},
                           const std::vector<std::string>& unresolved = {});

}  // namespace jz::scene

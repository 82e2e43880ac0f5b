#pragma once
// The engine that takes the cut mesh from one document to the next (docs/architecture.md,
// "The engine"). The document (base mesh + ordered placements) stays the truth; the engine keeps
// the cut mesh alive between edits and, per placement, a record of what its cut changed, so that
// an edit undoes and re-cuts only the placements it reaches:
//   - placements are matched between the old and the new document by value (longest common
//     subsequence), so an insertion, a deletion, a reorder or a change of one placement leaves
//     every other placement where it is;
//   - a changed placement is undone together with the later placements whose regions saw
//     faces it made (recorded owners), then re-cut in document order; a re-cut that reaches
//     the region of a later placement undoes that one too and re-cuts it after;
//   - keepGoing: a placement that could not be cut is not tried again while no cut before it
//     changes the surface its attempt read (an attempt, a growth to k = 5 and every chart of
//     the policy, costs far more than an edit should);
//   - nothing per edit is proportional to the mesh: faces are deleted in place (no garbage
//     collection), anchors are found through a base-face -> live-faces index, bounds come
//     from the base mesh. exportMesh() compacts, once.
// The result is the same mesh as a from-scratch run of the same document (same triangles,
// vertex positions bit for bit): every stage reads its region in a canonical order, so it
// does not depend on face or vertex ids (test_engine replays random edits against it).
#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "core/error.h"
#include "scene/place_pattern.h"
#include "scene/scene.h"
#include "surface/mesh.h"

namespace jz::scene {

struct PlacementStatus {
  bool cut = false;          // its holes are in the live mesh
  /// Why it is not cut (none when cut). Its context names this placement, the key of a value
  /// scene::validate refused, and the placements in its way, as the document numbers them.
  std::optional<Error> failure;
  [[nodiscard]] ErrorCode errorCode() const { return failure ? failure->code() : ErrorCode::Internal; }
  /// failure's reason: its message without this placement's name (empty when cut).
  [[nodiscard]] std::string error() const { return failure ? failure->reason() : std::string(); }
  /// Earlier placements (document indices) whose cuts keep this one from being cut: its
  /// anchor lies in their hole, or it can be cut on the uncut mesh and its region reaches
  /// their cuts. Empty when cut, or when it fails on its own. Named in failure too.
  std::vector<int> blockedBy;
  PlaceReport report;        // of its last successful cut
  StageTimes times;          // of its last (re)cut attempt
  /// Its last attempt laid the pattern out in a chart (scene::preparePlacement succeeded):
  /// a failure came after that (the cut, a placement in its way). False when it failed
  /// before, so preparing it again on the same mesh fails the same way.
  bool laidOut = false;
};

struct EngineOptions {
  /// Per placement: distances of the live mesh's faces from the anchor point, for region
  /// growth. Empty = the CPU twin (what the compute policy picks on lavapipe).
  std::function<surface::FaceDistanceFn(const surface::Mesh&, const Vec3& centre)> distanceField;
  /// Per strip placement: distances of the live mesh's faces from the strip's curve (the
  /// polyline through its samples located on the live mesh), for the strip's growth (the GPU
  /// kernel gpu/gpu_curve_distance.h). Empty = growth measures the faces it reaches itself.
  std::function<surface::FaceDistanceFn(const surface::Mesh&, const std::vector<Vec3>& curve)> curveDistanceField;
  /// false (default): update() is all or nothing; the first placement that cannot be cut
  /// throws and the engine stays as it was. true: a placement that cannot be cut is skipped
  /// (status(i).cut == false, with its message) and the others are cut.
  bool keepGoing = false;
  /// keepGoing: a placement that could not be cut is not tried again while nothing it read
  /// changes (UpdateStats::failedKept). false: every update tries it again (the baseline
  /// bench_engine compares with).
  bool keepFailures = true;
  /// A placement that does not fit on its own (ErrorCode::PatternDoesNotFit, nothing cut
  /// before it in the way) gets the largest scale that fits at its anchor in its message,
  /// found by a search on the base mesh (scene/scale_search.h; a dozen placements' work, so
  /// for one-shot commands, not for every frame or edit).
  bool suggestScale = false;
};

struct UpdateStats {
  std::size_t undone = 0;  // cuts taken back
  std::size_t recut = 0;   // cuts made
  std::size_t kept = 0;    // placements left as they were
  /// keepGoing: placements that could not be cut and were not tried again, since nothing
  /// they read has changed (counted in kept too).
  std::size_t failedKept = 0;
  double ms = 0;
};

class Engine {
 public:
  /// Takes the base mesh (the document's mesh as loaded). Costs one pass over the mesh.
  explicit Engine(surface::Mesh base, EngineOptions options = {});
  ~Engine();
  Engine(const Engine&) = delete;
  Engine& operator=(const Engine&) = delete;
  Engine(Engine&&) noexcept;
  Engine& operator=(Engine&&) noexcept;

  /// Brings the live mesh to doc. anchors[i] is placement i's anchor on the *base* mesh
  /// (pixel anchors already resolved by reverse projection). doc's camera and each placement
  /// it has not seen pass scene::validate first (the checks a scene file passes). Strict
  /// mode: throws jz::Error naming the placement (ErrorContext::placement: "placement 2
  /// (eye1): ...", or "placements[2].scale: ..." for a value validate refuses) and leaves the
  /// engine (live mesh and document) as it was. keepGoing: failures are reported in status().
  UpdateStats update(const Scene& doc, const std::vector<SurfaceAnchor>& anchors);

  [[nodiscard]] const surface::Mesh& base() const;
  /// The cut mesh. It has deleted faces: skip them with live().isDeleted(f) (toSoup and the
  /// other whole-mesh accessors of surface::Mesh skip them already).
  [[nodiscard]] const surface::Mesh& live() const;
  /// The cut mesh compacted (deleted elements removed): what is written out. O(mesh).
  [[nodiscard]] surface::Mesh exportMesh() const;
  /// Per face of exportMesh(), the base face it lies in.
  [[nodiscard]] std::vector<surface::FaceId> exportFaceSource() const;
  /// The base face live face f lies in (f a live face of live(), not deleted).
  [[nodiscard]] surface::FaceId sourceOf(surface::FaceId f) const;
  /// One per placement of the last document given to update().
  [[nodiscard]] const std::vector<PlacementStatus>& status() const;
  /// The document of the last successful update.
  [[nodiscard]] const Scene& document() const;
  /// Index of the placement whose cut made live face f, or -1 (base face, or deleted).
  [[nodiscard]] int ownerOf(surface::FaceId f) const;
  /// Increases whenever the live mesh changes (by one per face added or deleted).
  [[nodiscard]] std::uint64_t revision() const;
  /// The live faces added or deleted since revision `since` (ids, in order, possibly
  /// repeated: a face deleted and re-added), so a copy of the live mesh (the viewer's GPU
  /// buffers) can be patched instead of rebuilt; nullopt when the log does not reach back
  /// that far (copy everything then).
  [[nodiscard]] std::optional<std::vector<surface::FaceId>> facesChangedSince(std::uint64_t since) const;

  struct Impl;

 private:
  std::unique_ptr<Impl> impl_;
};

}  // namespace jz::scene

#pragma once
// The document being edited and everything that follows from it, apart from any window: the
// scene (the document), undo/redo as a stack of documents, the engine that keeps the cut
// mesh (scene::Engine), and per placement whether it is cut or only a preview and why.
// A gesture (drag, slider, wheel) takes its placement out of the cut mesh, shows it as a
// preview while it changes and cuts it on release: one undo step per gesture.
// An animated document is cut as it is at the timeline's time (animate::Animator, what `jianzhi
// animate` cuts per frame): placements are read and edited as shown then (shown(i)); an edit of
// an animated value keys it at that time (app/animation_edit.h).
#include <filesystem>
#include <functional>
#include <future>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "app/animation_edit.h"
#include "app/face_locator.h"
#include "app/pattern_overlay.h"
#include "scene/engine.h"
#include "scene/scene_cutter.h"
#include "scene/scene.h"

namespace jz::app {

struct PlacementState {
  bool cut = false;
  bool hidden = false;          // hidden at the session's time (a visibility track): not cut
  std::string message;          // why it is not cut (empty when cut)
  scene::PlaceReport report;    // of its cut (or of the preview's preparation)
  std::optional<scene::PlaceReport> partnerReport;  // of its mirror partner's cut
  /// A mirrored entry (scene/mirror.h): its plane and its partner's anchor on the base mesh.
  std::optional<scene::MirrorPlane> plane;
  std::optional<scene::SurfaceAnchor> partnerAnchor;
  /// Its pattern (its partner's) was laid out before the cut failed (DocumentPlacementStatus):
  /// when not, the failed overlay does not lay it out again only to fail the same way.
  bool laidOut = true, partnerLaidOut = true;
};

/// Readouts of one placement's chart (paper §5.1): its region, distortion under the pattern,
/// share of the model's surface its region covers.
struct Readout {
  std::size_t regionFaces = 0;
  double k = 0;
  ChartDistortion distortion;
  double regionShare = 0;       // region area / model area
  std::string error;            // when the placement cannot be prepared
};

/// A pixel anchor of the document's camera resolved on the base mesh by reverse projection
/// (the headless path, render/reverse_projection.h); nullopt on the background. The session
/// asks once per pixel and camera.
using PixelResolver = std::function<std::optional<scene::SurfaceAnchor>(
    const surface::Mesh& base, const Camera&, const scene::PixelAnchor&)>;

/// Dense samples of a scene's drawn regions on base (render/stroke_resolver.h); throws
/// jz::Error naming the point for a stroke that leaves the model.
using StrokeResolver = std::function<void(const surface::Mesh& base, scene::Scene&)>;

class EditSession {
 public:
  /// base is the document's mesh as loaded. resolver is needed when placements have pixel
  /// anchors. Cuts the document (placements that fail stay as previews).
  /// strokes: fills region.samples of the strip / boundary placements of a scene on base
  /// (render::resolveStrokes); needed for drawn regions.
  EditSession(scene::Scene doc, surface::Mesh base, PixelResolver resolver, StrokeResolver strokes = {});
  // The document is cut by scene::SceneCutter (what `jianzhi apply` uses): mirrored entries
  // are two cuts, and an edit of the entry edits both.
  ~EditSession();

  [[nodiscard]] const scene::Scene& doc() const { return doc_; }
  [[nodiscard]] const surface::Mesh& base() const { return engine().base(); }
  [[nodiscard]] const surface::Mesh& live() const { return engine().live(); }
  [[nodiscard]] std::uint64_t liveRevision() const { return engine().revision(); }
  /// Live faces added or deleted since revision `since` (scene::Engine::facesChangedSince).
  [[nodiscard]] std::optional<std::vector<surface::FaceId>> facesChangedSince(std::uint64_t since) const {
    return engine().facesChangedSince(since);
  }
  [[nodiscard]] const std::vector<PlacementState>& states() const { return states_; }
  [[nodiscard]] const FaceLocator& baseLocator() const { return *baseLocator_; }
  /// Locator over the live mesh (rebuilt when it changed).
  const FaceLocator& liveLocator();
  /// Placement i's anchor on the base mesh.
  [[nodiscard]] scene::SurfaceAnchor anchorOf(std::size_t i) const;
  /// Placement i as it is at time(): its tracks applied (the document's own value where it
  /// has none). What the tools and panels read and edit.
  [[nodiscard]] const scene::Placement& shown(std::size_t i) const { return frame_.placements[i]; }
  [[nodiscard]] bool visible(std::size_t i) const { return frame_.visible[i]; }
  /// The document's camera with its tracks applied at time().
  [[nodiscard]] const Camera& animatedView() const { return frame_.view; }

  /// The timeline's time, seconds: the document is cut as it is then. Setting it ends the
  /// gesture and cuts what changed (no undo step: time is not part of the document).
  [[nodiscard]] double time() const { return time_; }
  void setTime(double t);

  /// One edit: next replaces the document (undo restores the current one). what names it in
  /// the status message, followed by the first placement that is not cut and why.
  void commit(scene::Scene next, const std::string& what);
  [[nodiscard]] bool canUndo() const { return !undo_.empty(); }
  [[nodiscard]] bool canRedo() const { return !redo_.empty(); }
  bool undo();
  bool redo();
  [[nodiscard]] bool dirty() const { return dirty_; }
  void markSaved() { dirty_ = false; }

  /// Gestures on placement i: begin takes it out of the cut mesh; update shows p (its new
  /// value as shown at time(): animated values are keyed then) as a preview over the live
  /// mesh; end cuts it (one undo step, nothing if unchanged).
  /// liveHint: its anchor on the live mesh when the caller has it (a pick), else derived.
  void beginGesture(std::size_t i);
  void updateGesture(const scene::Placement& p,
                     const std::optional<scene::SurfaceAnchor>& liveHint = std::nullopt);
  void endGesture();
  [[nodiscard]] std::optional<std::size_t> gestureIndex() const { return gesture_; }

  /// Previews off the frame: with asyncPreview, updateGesture hands the preview to a worker
  /// thread (the live mesh does not change during a gesture) and returns at once; the newest
  /// request wins. pollPreview() takes a finished one (true when the overlay changed);
  /// settlePreview() waits for the newest. Off: updateGesture computes it in place.
  void setAsyncPreview(bool on);
  bool pollPreview();
  void settlePreview();
  /// Previews shown so far (each a finished preparePlacement + overlay).
  [[nodiscard]] std::size_t previewsShown() const { return previewsShown_; }

  /// The pattern drawn over the surface: the gesture's preview, plus every placement that
  /// could not be cut (marked). Empty soups when there is none.
  [[nodiscard]] const PatternOverlay& previewOverlay() const { return preview_; }
  [[nodiscard]] const PatternOverlay& failedOverlay() const { return failed_; }
  [[nodiscard]] std::uint64_t overlayRevision() const { return overlayRevision_; }
  /// Changes with the failed overlay only (the preview moves without it).
  [[nodiscard]] std::uint64_t failedRevision() const { return failedRevision_; }

  /// Readouts of placement i (computed on the base mesh; cached until the placement changes).
  const Readout& readout(std::size_t i);

  /// A region being drawn, not yet in the document (p's anchor a surface anchor of the base
  /// mesh): its pattern becomes the preview overlay (while no gesture is on) and draft() its
  /// readout, error included. nullopt clears both; commit() clears them too.
  void setDraft(const std::optional<scene::Placement>& p);
  [[nodiscard]] const std::optional<Readout>& draft() const { return draft_; }

  /// Status line: what the last edit did, or why it failed.
  [[nodiscard]] const std::string& message() const { return message_; }
  void setMessage(std::string m);
  /// Milliseconds of the last engine update and of the last preview.
  [[nodiscard]] double lastCutMs() const { return lastCutMs_; }
  [[nodiscard]] double lastPreviewMs() const { return lastPreviewMs_; }

  /// The live cut mesh compacted (its vertex order follows the edits made).
  [[nodiscard]] surface::Mesh exportMesh() const { return engine().exportMesh(); }
  /// The document at time() cut afresh, as `jianzhi apply` cuts it (scene::applyResolved with
  /// the anchors and strokes resolved as here): the same mesh, vertex for vertex, as apply
  /// writes for the saved document (its placements that cannot be cut left out, as apply
  /// --keep-going does).
  [[nodiscard]] surface::Mesh documentMesh();

 private:
  /// Placement i's base anchor (as shown at time()), nullopt when a pixel anchor hits the
  /// background.
  std::optional<scene::SurfaceAnchor> resolve(std::size_t i);
  /// frame_ from doc_ at time_.
  void evaluateFrame();
  /// Brings the engine to the document at time_ without placement `skip`; fills states_ (one
  /// per placement).
  void cut(std::optional<std::size_t> skip);
  /// What cut() gives the engine: the placements that have an anchor on the model, their
  /// strokes resolved (the others get their message in states_; before: the states as they
  /// were, for the placement being edited).
  struct CutInputs {
    std::vector<std::size_t> index;  // document index of each placement given to the engine
    std::vector<scene::SurfaceAnchor> anchors;
    std::vector<scene::Placement> resolved;
  };
  CutInputs cutInputs(std::optional<std::size_t> skip, const std::vector<PlacementState>& before);
  /// Cuts them all, or (an engine that stops at the first failure) one at a time, keeping
  /// those that cut; fills their states.
  void applyCuts(const CutInputs& in);
  /// The still document the engine is given for in (frame_'s placements, no animation).
  [[nodiscard]] scene::Scene stillDocument(const CutInputs& in, const std::vector<std::size_t>& which) const;
  void rebuildFailedOverlay();
  /// p with its drawn region's samples (scene::resolveSurfaceCurves, or the stroke resolver
  /// for pixel curves); p itself for a circle. Throws the resolver's jz::Error.
  scene::Placement withSamples(const scene::Placement& p);
  Readout readoutOf(const scene::Placement& p, const scene::SurfaceAnchor& a);
  std::optional<std::pair<scene::RegionSpec, std::vector<Vec3>>> lastSampled_;
  std::optional<Readout> draft_;
  scene::PlaceOptions placeOptions() const;
  struct PreviewJob {
    PatternOverlay overlay;
    scene::PlaceReport report;
    std::string error;  // user error of the preview (nothing drawn)
    double ms = 0;
  };
  /// The preview of p at live anchor la, on the live mesh (no member is written: a worker runs it).
  PreviewJob computePreview(const scene::Placement& p, const scene::SurfaceAnchor& la,
                            const scene::SurfaceAnchor& baseAnchor) const;
  void showPreview(PreviewJob job);
  void startPreview(const scene::Placement& p, const scene::SurfaceAnchor& la,
                    const scene::SurfaceAnchor& baseAnchor);
  void dropPreviewJob();  // waits for a running worker, discards what it made
  /// The plain placements entry p (at base anchor a) is cut as: itself and its mirror partner.
  [[nodiscard]] std::vector<std::pair<scene::Placement, scene::SurfaceAnchor>> cutsOf(
      const scene::Placement& p, const scene::SurfaceAnchor& a) const;

  scene::Scene doc_;
  double time_ = 0;
  FrameValues frame_;  // doc_ at time_
  std::unique_ptr<scene::SceneCutter> cutter_;
  [[nodiscard]] const scene::Engine& engine() const { return cutter_->engine(); }
  std::unique_ptr<FaceLocator> baseLocator_, liveLocator_;
  std::uint64_t liveLocatorRevision_ = ~0ull;
  PixelResolver resolver_;
  StrokeResolver strokes_;
  Camera resolvedCamera_;
  // Resolved pixel anchors: the camera they are pixels of (the scene's, or a drawn region's
  // own, RegionSpec::camera, as `jianzhi apply` reads them), the pixel, the surface point.
  struct PixelHit {
    Camera camera;
    Vec2 px;
    scene::SurfaceAnchor anchor;
  };
  std::vector<PixelHit> pixelCache_;
  [[nodiscard]] const PixelHit* cachedPixel(const Camera& camera, const Vec2& px) const;
  std::vector<PlacementState> states_;
  std::vector<scene::Scene> undo_, redo_;
  bool dirty_ = false;
  std::optional<std::size_t> gesture_;
  scene::Scene gestureStart_;
  scene::Placement gestureStartShown_;  // the placement as shown when the gesture began
  PatternOverlay preview_, failed_;
  std::uint64_t overlayRevision_ = 0, failedRevision_ = 0;
  std::vector<std::optional<std::pair<scene::Placement, Readout>>> readouts_;
  std::string message_;
  double lastCutMs_ = 0, lastPreviewMs_ = 0;
  double modelDiagonal_ = 0;
  bool asyncPreview_ = false;
  std::future<PreviewJob> previewJob_;
  struct PreviewRequest {
    scene::Placement p;
    scene::SurfaceAnchor live, base;
  };
  std::optional<PreviewRequest> pendingPreview_;
  std::size_t previewsShown_ = 0;
};

/// Whether two placements are the same edit-wise (pattern, params, anchor, scale, rotation,
/// region).
bool samePlacement(const scene::Placement& a, const scene::Placement& b);

}  // namespace jz::app

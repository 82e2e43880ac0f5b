#pragma once
// The document at time t (paper §6): every track of scene.animation sampled at t and written
// into a copy of the scene, which is then a still document like any other (no animation,
// hidden placements left out). What `jianzhi animate` cuts and renders per frame, and what
// `jianzhi apply` of that copy gives the same mesh for.
#include <vector>

#include "core/error.h"

#include "scene/scene.h"
#include "surface/mesh.h"

namespace jz::animate {

/// The animation at one time: the still document to cut, and the camera to look at it with.
/// Camera tracks move the view only: doc.camera stays the document's own camera, which keeps
/// defining the pixel anchors and the patterns' up direction (scene::recompute takes "up"
/// from it), so an orbit does not turn the patterns or re-cut them.
struct FrameState {
  scene::Scene doc;       // no animation; hidden placements left out
  Camera view;            // doc.camera with the camera tracks applied
  std::vector<std::size_t> sourcePlacement;  // per placement of doc, its index in the animated document
};

/// e with the placements it names (ErrorContext::placement and the blockers) moved from a
/// frame's document to the animated document's numbering: placement i becomes source[i]
/// (FrameState::sourcePlacement, or what is left of it); its other fields as they were.
Error inAnimatedDocument(const Error& e, const std::vector<std::size_t>& source);

/// Evaluates one animated document many times. base (the document's mesh as loaded) is
/// needed only for anchor tracks; it must outlive the Animator.
class Animator {
 public:
  /// Throws jz::Error(InvalidArgument) naming the key path ("animation.tracks[1].keys[0].face:
  /// ...") for a track that does not fit the document or the mesh (placement index, face
  /// index); the JSON reader checks everything else.
  explicit Animator(scene::Scene doc, const surface::Mesh* base = nullptr);

  /// The animation at t seconds. Throws jz::Error(InvalidArgument) for a camera that
  /// degenerates at t (up parallel to the view, eye on the target).
  [[nodiscard]] FrameState at(double t) const;
  /// at(t).doc: the still document whose cut is frame t's cut.
  [[nodiscard]] scene::Scene evaluate(double t) const { return at(t).doc; }

  [[nodiscard]] const scene::Scene& document() const { return doc_; }

 private:
  scene::Scene doc_;
  const surface::Mesh* base_;
  std::vector<std::vector<Vec3>> anchorPoints_;  // per track: key positions (anchor tracks)
};

/// True when a and b cut the same mesh: the same placements (pattern, parameters, points,
/// anchor, scale, rotation, region), in order, and the same camera up (which orients them).
/// Frames between keys of camera-only tracks compare equal, so nothing is re-cut for them.
bool sameCut(const scene::Scene& a, const scene::Scene& b);

/// Animator(doc, base).evaluate(t).
scene::Scene evaluate(const scene::Scene& doc, double t, const surface::Mesh* base = nullptr);

/// Frame times from, from + 1/fps, ... up to and including to (within 1e-9 of a frame):
/// floor((to - from) * fps) + 1 frames. Throws jz::Error(InvalidArgument) for fps <= 0 or
/// to < from.
std::vector<double> frameTimes(double from, double to, double fps);

}  // namespace jz::animate

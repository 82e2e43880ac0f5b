#pragma once
// Edits of a document's animation (paper §6) as the viewer makes them: the values of every
// placement at a time (hidden ones included, so the editor can show them), keys set, moved and
// removed, and an edit of a placement as shown at a time written back into the document: an
// animated value gets a key at that time, the others change in the document itself. No ImGui.
#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "scene/scene.h"
#include "surface/mesh.h"

namespace jz::app {

/// Which value of a placement a track animates.
struct TrackTarget {
  scene::TrackKind kind = scene::TrackKind::Param;
  int placement = -1;
  std::string param;  // Param tracks
  bool operator==(const TrackTarget&) const = default;
};

[[nodiscard]] TrackTarget targetOf(const scene::Track& t);
/// The index of target's track in doc.animation.tracks, or -1.
[[nodiscard]] int trackIndex(const scene::Scene& doc, const TrackTarget& target);
/// What the timeline calls a track: "l_w", "scale", "rotation", "anchor", "visible", "camera eye".
[[nodiscard]] std::string trackLabel(const scene::Track& t);
/// The timeline's end: the animation's duration when it has one (or its last key when that is
/// later), else its last key and at least `least` seconds.
[[nodiscard]] double timelineEnd(const scene::Scene& doc, double least);

/// Every placement of doc at time t, tracks applied (animate::Animator, what `jianzhi animate`
/// cuts), and whether each is shown then. base: the document's mesh (anchor tracks).
struct FrameValues {
  std::vector<scene::Placement> placements;
  std::vector<bool> visible;
  Camera view;  // the camera with its tracks applied (the document's own camera stays)
};
FrameValues valuesAt(const scene::Scene& doc, const surface::Mesh& base, double t);

/// Sets target's key at time t to the value in p (anchor: p.anchor.surface, which must be
/// set; visible: `visible`), creating the track when there is none: linear, or step for
/// visibility. A key at t is replaced. Returns the track's index.
std::size_t setKey(scene::Scene& doc, const TrackTarget& target, double t, const scene::Placement& p,
                   bool visible = true);
/// Removes key k of track tr; a track left without keys is removed.
void removeKey(scene::Scene& doc, std::size_t tr, std::size_t k);
/// Moves key k of track tr to time t (clamped to >= 0); a key already at t is replaced.
/// Returns the key's new index.
std::size_t moveKey(scene::Scene& doc, std::size_t tr, std::size_t k, double t);

/// Placement i's visibility at t set: a key of its visibility track (made when missing, with a
/// key at 0 saying it was shown before when t > 0).
void setVisible(scene::Scene& doc, std::size_t i, double t, bool visible);

/// doc with placement i changed from `before` to `after`, both as shown at time t: each value
/// that changed gets a key at t when it has a track, else is changed in the document.
void writeShown(scene::Scene& doc, std::size_t i, double t, const scene::Placement& before,
                const scene::Placement& after);

/// After placement i is removed from doc.placements: its tracks are dropped, later placements'
/// renumbered.
void dropPlacementTracks(scene::Scene& doc, std::size_t i);

/// Whether two animations are the same (tracks, keys, duration).
[[nodiscard]] bool sameAnimation(const scene::Animation& a, const scene::Animation& b);

}  // namespace jz::app

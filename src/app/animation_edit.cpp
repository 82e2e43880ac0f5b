#include "app/animation_edit.h"

#include <algorithm>
#include <cmath>

#include "animate/evaluate.h"
#include "animate/interpolate.h"
#include "core/error.h"
#include "pattern/pattern_registry.h"

namespace jz::app {
namespace {

using scene::TrackKind;

bool isCamera(TrackKind k) {
  return k == TrackKind::CameraEye || k == TrackKind::CameraTarget || k == TrackKind::CameraUp ||
         k == TrackKind::CameraFov;
}

scene::TrackKey keyOf(const TrackTarget& target, double t, const scene::Placement& p, bool visible) {
  scene::TrackKey key;
  key.t = t;
  switch (target.kind) {
    case TrackKind::Param: {
      // A parameter the placement does not give has its default (what the editor shows).
      const auto it = p.params.find(target.param);
      if (it != p.params.end()) {
        key.value.x = it->second;
      } else {
        const pattern::ParamSpec* spec = pattern::findParam(pattern::patternInfo(p.pattern), target.param);
        JZ_ASSERT(spec != nullptr, "a key of a parameter the pattern does not have");
        key.value.x = spec->defaultValue;
      }
      break;
    }
    case TrackKind::Scale: key.value.x = p.scale; break;
    case TrackKind::Rotation: key.value.x = p.rotationDeg; break;
    case TrackKind::Visible: key.value.x = visible ? 1 : 0; break;
    case TrackKind::Anchor:
      JZ_ASSERT(p.anchor.surface.has_value(), "an anchor key needs a surface anchor");
      key.anchor = *p.anchor.surface;
      break;
    default: JZ_ASSERT(false, "camera tracks are not a placement's");
  }
  return key;
}

// Inserts key into tr's keys in time order, replacing one at the same time.
std::size_t insertKey(scene::Track& tr, const scene::TrackKey& key) {
  auto it = std::lower_bound(tr.keys.begin(), tr.keys.end(), key.t,
                             [](const scene::TrackKey& k, double t) { return k.t < t; });
  if (it != tr.keys.end() && it->t == key.t) {
    *it = key;
  } else {
    it = tr.keys.insert(it, key);
  }
  return std::size_t(it - tr.keys.begin());
}

}  // namespace

TrackTarget targetOf(const scene::Track& t) { return {t.kind, t.placement, t.kind == TrackKind::Param ? t.param : ""}; }

int trackIndex(const scene::Scene& doc, const TrackTarget& target) {
  const auto& tracks = doc.animation.tracks;
  for (std::size_t k = 0; k < tracks.size(); ++k)
    if (targetOf(tracks[k]) == target) return int(k);
  return -1;
}

std::string trackLabel(const scene::Track& t) {
  switch (t.kind) {
    case TrackKind::Param: return t.param;
    case TrackKind::Scale: return "scale";
    case TrackKind::Rotation: return "rotation";
    case TrackKind::Anchor: return "anchor";
    case TrackKind::Visible: return "visible";
    case TrackKind::CameraEye: return "camera eye";
    case TrackKind::CameraTarget: return "camera target";
    case TrackKind::CameraUp: return "camera up";
    case TrackKind::CameraFov: return "camera fov";
  }
  return "?";
}

double timelineEnd(const scene::Scene& doc, double least) {
  double last = 0;
  for (const auto& tr : doc.animation.tracks)
    if (!tr.keys.empty()) last = std::max(last, tr.keys.back().t);
  return doc.animation.duration > 0 ? std::max(doc.animation.duration, last) : std::max(last, least);
}

FrameValues valuesAt(const scene::Scene& doc, const surface::Mesh& base, double t) {
  FrameValues out;
  out.visible.assign(doc.placements.size(), true);
  out.view = doc.camera;
  if (doc.animation.empty()) {
    out.placements = doc.placements;
    return out;
  }
  // The Animator leaves hidden placements out; evaluated without the visibility tracks it
  // gives every placement's values, and the tracks themselves say which are shown.
  scene::Scene all = doc;
  std::erase_if(all.animation.tracks, [](const scene::Track& tr) { return tr.kind == TrackKind::Visible; });
  const animate::FrameState state = animate::Animator(std::move(all), &base).at(t);
  out.placements = state.doc.placements;
  out.view = state.view;
  for (const scene::Track& tr : doc.animation.tracks)
    if (tr.kind == TrackKind::Visible && tr.placement >= 0 && std::size_t(tr.placement) < out.visible.size())
      out.visible[std::size_t(tr.placement)] = animate::sampleTrack(tr, t).value.x > 0.5;
  return out;
}

std::size_t setKey(scene::Scene& doc, const TrackTarget& target, double t, const scene::Placement& p, bool visible) {
  JZ_ASSERT(!isCamera(target.kind) && target.placement >= 0, "a key of a placement's value");
  int k = trackIndex(doc, target);
  if (k < 0) {
    scene::Track tr;
    tr.kind = target.kind;
    tr.placement = target.placement;
    tr.param = target.param;
    tr.interpolation = target.kind == TrackKind::Visible ? scene::Interpolation::Step : scene::Interpolation::Linear;
    doc.animation.tracks.push_back(std::move(tr));
    k = int(doc.animation.tracks.size() - 1);
  }
  insertKey(doc.animation.tracks[std::size_t(k)], keyOf(target, std::max(0.0, t), p, visible));
  return std::size_t(k);
}

void removeKey(scene::Scene& doc, std::size_t tr, std::size_t k) {
  auto& tracks = doc.animation.tracks;
  JZ_ASSERT(tr < tracks.size() && k < tracks[tr].keys.size(), "no such key");
  tracks[tr].keys.erase(tracks[tr].keys.begin() + std::ptrdiff_t(k));
  if (tracks[tr].keys.empty()) tracks.erase(tracks.begin() + std::ptrdiff_t(tr));
}

std::size_t moveKey(scene::Scene& doc, std::size_t tr, std::size_t k, double t) {
  auto& tracks = doc.animation.tracks;
  JZ_ASSERT(tr < tracks.size() && k < tracks[tr].keys.size(), "no such key");
  scene::TrackKey key = tracks[tr].keys[k];
  key.t = std::max(0.0, t);
  tracks[tr].keys.erase(tracks[tr].keys.begin() + std::ptrdiff_t(k));
  return insertKey(tracks[tr], key);
}

void setVisible(scene::Scene& doc, std::size_t i, double t, bool visible) {
  const TrackTarget target{TrackKind::Visible, int(i), ""};
  const bool had = trackIndex(doc, target) >= 0;
  setKey(doc, target, t, {}, visible);
  if (!had && t > 0) setKey(doc, target, 0, {}, true);  // shown until now, as before the track
}

void writeShown(scene::Scene& doc, std::size_t i, double t, const scene::Placement& before,
                const scene::Placement& after) {
  JZ_ASSERT(i < doc.placements.size(), "no such placement");
  scene::Placement& p = doc.placements[i];
  auto keyed = [&](TrackKind kind, const std::string& param = "") {
    const TrackTarget target{kind, int(i), param};
    if (trackIndex(doc, target) < 0) return false;
    setKey(doc, target, t, after);
    return true;
  };
  if (after.scale != before.scale && !keyed(TrackKind::Scale)) p.scale = after.scale;
  if (after.rotationDeg != before.rotationDeg && !keyed(TrackKind::Rotation)) p.rotationDeg = after.rotationDeg;
  if (!(after.anchor == before.anchor)) {
    const bool surface = after.anchor.surface.has_value();
    if (!(surface && keyed(TrackKind::Anchor))) p.anchor = after.anchor;
  }
  for (const auto& [name, v] : after.params) {
    const auto b = before.params.find(name);
    if (b != before.params.end() && b->second == v) continue;
    if (!keyed(TrackKind::Param, name)) p.params[name] = v;
  }
  for (const auto& [name, v] : before.params)
    if (!after.params.count(name)) p.params.erase(name);
  // The rest is not animated: it is the document's.
  p.pattern = after.pattern;
  p.points = after.points;
  p.region = after.region;
  p.svg = after.svg;
  p.svgDesign = after.svgDesign;
  p.mirror = after.mirror;
  p.mirrored = after.mirrored;
}

void dropPlacementTracks(scene::Scene& doc, std::size_t i) {
  auto& tracks = doc.animation.tracks;
  std::erase_if(tracks, [&](const scene::Track& tr) { return tr.placement == int(i); });
  for (scene::Track& tr : tracks)
    if (tr.placement > int(i)) --tr.placement;
}

bool sameAnimation(const scene::Animation& a, const scene::Animation& b) {
  if (a.duration != b.duration || a.tracks.size() != b.tracks.size()) return false;
  for (std::size_t k = 0; k < a.tracks.size(); ++k) {
    const scene::Track& x = a.tracks[k];
    const scene::Track& y = b.tracks[k];
    if (!(targetOf(x) == targetOf(y)) || x.interpolation != y.interpolation || x.keys.size() != y.keys.size())
      return false;
    for (std::size_t j = 0; j < x.keys.size(); ++j)
      if (x.keys[j].t != y.keys[j].t || x.keys[j].value != y.keys[j].value || !(x.keys[j].anchor == y.keys[j].anchor))
        return false;
  }
  return true;
}

}  // namespace jz::app

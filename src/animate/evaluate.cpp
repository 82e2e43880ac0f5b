#include "animate/evaluate.h"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "animate/interpolate.h"
#include "animate/surface_point.h"
#include "core/error.h"
#include "pattern/pattern_registry.h"

namespace jz::animate {
namespace {

std::string keyPath(std::size_t track, std::size_t key) {
  return "animation.tracks[" + std::to_string(track) + "].keys[" + std::to_string(key) + "]";
}

std::string timeText(double t) {
  std::ostringstream o;
  o << t;
  return o.str();
}

}  // namespace

Animator::Animator(scene::Scene doc, const surface::Mesh* base) : doc_(std::move(doc)), base_(base) {
  const auto& tracks = doc_.animation.tracks;
  anchorPoints_.resize(tracks.size());
  for (std::size_t i = 0; i < tracks.size(); ++i) {
    const scene::Track& tr = tracks[i];
    const std::string path = "animation.tracks[" + std::to_string(i) + "]";
    if (tr.keys.empty()) throw Error(ErrorCode::InvalidArgument, path + ".keys: needs at least one key");
    if (tr.placement >= int(doc_.placements.size()) ||
        (tr.placement < 0 && tr.kind != scene::TrackKind::CameraEye &&
         tr.kind != scene::TrackKind::CameraTarget && tr.kind != scene::TrackKind::CameraUp &&
         tr.kind != scene::TrackKind::CameraFov))
      throw Error(ErrorCode::InvalidArgument,
                  path + ".target: placement " + std::to_string(tr.placement) + " does not exist (the scene has " +
                      std::to_string(doc_.placements.size()) + ")");
    for (std::size_t k = 1; k < tr.keys.size(); ++k)
      if (!(tr.keys[k].t > tr.keys[k - 1].t))
        throw Error(ErrorCode::InvalidArgument, keyPath(i, k) + ".t: key times must increase");
    if (tr.kind != scene::TrackKind::Anchor) continue;
    if (!base_) throw Error(ErrorCode::InvalidArgument, path + ": an anchor track needs the base mesh");
    for (std::size_t k = 0; k < tr.keys.size(); ++k) {
      const auto f = tr.keys[k].anchor.face;
      if (f < 0 || std::size_t(f) >= base_->faceCount())
        throw Error(ErrorCode::InvalidArgument, keyPath(i, k) + ".face: " + std::to_string(f) +
                                                    " is not a face of the mesh (it has " +
                                                    std::to_string(base_->faceCount()) + " faces)");
      anchorPoints_[i].push_back(anchorPoint(*base_, tr.keys[k].anchor));
    }
  }
}

FrameState Animator::at(double t) const {
  scene::Scene s = doc_;
  s.animation = {};
  std::vector<bool> visible(s.placements.size(), true);
  const auto& tracks = doc_.animation.tracks;
  for (std::size_t i = 0; i < tracks.size(); ++i) {
    const scene::Track& tr = tracks[i];
    scene::Placement* p = tr.placement >= 0 ? &s.placements[std::size_t(tr.placement)] : nullptr;
    switch (tr.kind) {
      case scene::TrackKind::Param: {
        // A count's keys are whole numbers (io/animation_json.cpp refuses others); between
        // keys it takes the nearest whole number (halves away from zero), so every frame's
        // document holds whole counts as a scene file must.
        const double v = sampleTrack(tr, t).value.x;
        const pattern::ParamSpec* spec = pattern::findParam(pattern::patternInfo(p->pattern), tr.param);
        p->params[tr.param] = spec && spec->integer ? std::round(v) : v;
        break;
      }
      case scene::TrackKind::Scale: p->scale = sampleTrack(tr, t).value.x; break;
      case scene::TrackKind::Rotation: p->rotationDeg = sampleTrack(tr, t).value.x; break;
      case scene::TrackKind::Visible: visible[std::size_t(tr.placement)] = sampleTrack(tr, t).value.x > 0.5; break;
      case scene::TrackKind::CameraEye: s.camera.eye = sampleTrack(tr, t).value; break;
      case scene::TrackKind::CameraTarget: s.camera.target = sampleTrack(tr, t).value; break;
      case scene::TrackKind::CameraUp: s.camera.up = sampleTrack(tr, t).value; break;
      case scene::TrackKind::CameraFov: s.camera.fovYDeg = sampleTrack(tr, t).value.x; break;
      case scene::TrackKind::Anchor: {
        std::vector<double> times;
        for (const auto& key : tr.keys) times.push_back(key.t);
        const Sample smp = interpolateKeys(times, anchorPoints_[i], tr.interpolation, t, false);
        p->anchor.pixel.reset();
        if (smp.exactKey >= 0) {
          p->anchor.surface = tr.keys[std::size_t(smp.exactKey)].anchor;  // keys hit exactly
          break;
        }
        const std::size_t k =
            std::size_t(std::upper_bound(times.begin(), times.end(), t) - times.begin()) - 1;
        const Vec3& a = anchorPoints_[i][k];
        const Vec3& b = anchorPoints_[i][k + 1];
        const double radius = std::max(glm::length(smp.value - a), glm::length(smp.value - b));
        p->anchor.surface = closestSurfacePoint(*base_, smp.value,
                                                {tr.keys[k].anchor.face, tr.keys[k + 1].anchor.face}, radius);
        break;
      }
    }
  }
  const Camera& c = s.camera;
  if (!(glm::length(c.eye - c.target) > 0) ||
      glm::length(glm::cross(c.target - c.eye, c.up)) <= 1e-12 * glm::length(c.target - c.eye))
    throw Error(ErrorCode::InvalidArgument,
                "animation at t = " + timeText(t) +
                    " s: the camera degenerates (eye on the target, or up parallel to the view)");
  FrameState out;
  out.view = s.camera;
  out.doc = s;
  out.doc.camera = doc_.camera;
  out.doc.placements.clear();
  for (std::size_t i = 0; i < s.placements.size(); ++i)
    if (visible[i]) {
      out.doc.placements.push_back(std::move(s.placements[i]));
      out.sourcePlacement.push_back(i);
    }
  return out;
}

Error inAnimatedDocument(const Error& e, const std::vector<std::size_t>& source) {
  Error out = e;
  out.mapPlacements([&](const PlacementRef& r) {
    return PlacementRef{r.index < source.size() ? source[r.index] : r.index, r.partner, r.pattern};
  });
  return out;
}

bool sameCut(const scene::Scene& a, const scene::Scene& b) {
  return a.placements == b.placements && a.camera.screenUp() == b.camera.screenUp();
}

scene::Scene evaluate(const scene::Scene& doc, double t, const surface::Mesh* base) {
  return Animator(doc, base).evaluate(t);
}

std::vector<double> frameTimes(double from, double to, double fps) {
  if (!(fps > 0) || !std::isfinite(fps))
    throw Error(ErrorCode::InvalidArgument, "--fps must be > 0");
  if (!(to >= from)) throw Error(ErrorCode::InvalidArgument, "--to must not be before --from");
  const auto n = std::size_t(std::floor((to - from) * fps + 1e-9)) + 1;
  std::vector<double> t(n);
  for (std::size_t k = 0; k < n; ++k) t[k] = from + double(k) / fps;
  return t;
}

}  // namespace jz::animate

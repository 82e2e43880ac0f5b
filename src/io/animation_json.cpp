#include "io/animation_json.h"

#include <cmath>
#include <limits>
#include <regex>
#include <set>

#include "core/closest_name.h"
#include "core/error.h"
#include "pattern/pattern_registry.h"
#include "scene/validate.h"

namespace jz::io {
namespace {

using nlohmann::json;
using scene::TrackKind;

[[noreturn]] void fail(const std::string& origin, const std::string& key, const std::string& what) {
  ErrorContext c;
  c.origin = origin;
  c.key = key;
  throw Error(ErrorCode::InvalidArgument, what, std::move(c));
}

void checkKeys(const json& j, const std::string& origin, const std::string& path,
               const std::set<std::string>& allowed) {
  if (!j.is_object()) fail(origin, path, "must be an object");
  for (const auto& [k, v] : j.items())
    if (!allowed.count(k)) {
      std::string known;
      for (const auto& a : allowed) known += (known.empty() ? "" : ", ") + a;
      fail(origin, path + "." + k,
           "unknown key" + didYouMean(k, {allowed.begin(), allowed.end()}) + " (expected one of: " + known + ")");
    }
}

double number(const json& j, const std::string& origin, const std::string& key) {
  if (!j.is_number()) fail(origin, key, "must be a number");
  const double v = j.get<double>();
  if (!std::isfinite(v)) fail(origin, key, "must be finite");
  return v;
}

Vec3 vec3(const json& j, const std::string& origin, const std::string& key) {
  if (!j.is_array() || j.size() != 3) fail(origin, key, "must be an array of 3 numbers");
  return {number(j[0], origin, key + "[0]"), number(j[1], origin, key + "[1]"),
          number(j[2], origin, key + "[2]")};
}

const char* kTargets =
    "placements[i].params.NAME, placements[i].scale, placements[i].rotation_deg, "
    "placements[i].anchor, placements[i].visible, camera.eye, camera.target, camera.up, "
    "camera.fov_deg";

scene::Track parseTarget(const std::string& target, const std::string& origin, const std::string& path,
                         const scene::Scene& s) {
  scene::Track t;
  static const std::map<std::string, TrackKind> camera = {{"camera.eye", TrackKind::CameraEye},
                                                          {"camera.target", TrackKind::CameraTarget},
                                                          {"camera.up", TrackKind::CameraUp},
                                                          {"camera.fov_deg", TrackKind::CameraFov}};
  if (auto it = camera.find(target); it != camera.end()) {
    t.kind = it->second;
    return t;
  }
  static const std::regex re(R"(placements\[(\d+)\]\.(params\.([A-Za-z_][A-Za-z0-9_]*)|scale|rotation_deg|anchor|visible))");
  std::smatch m;
  if (!std::regex_match(target, m, re))
    fail(origin, path, "unknown target '" + target + "' (expected one of: " + kTargets + ")");
  const std::string index = m[1].str();
  if (index.size() > 6 || std::stoul(index) >= s.placements.size())
    fail(origin, path, "placement " + index + " does not exist (the scene has " +
                           std::to_string(s.placements.size()) + " placements)");
  t.placement = int(std::stoul(index));
  const std::string what = m[2].str();
  if (what == "scale") t.kind = TrackKind::Scale;
  else if (what == "rotation_deg") t.kind = TrackKind::Rotation;
  else if (what == "anchor") t.kind = TrackKind::Anchor;
  else if (what == "visible") t.kind = TrackKind::Visible;
  else {
    t.kind = TrackKind::Param;
    t.param = m[3].str();
    const auto& info = pattern::patternInfo(s.placements[std::size_t(t.placement)].pattern);
    if (!pattern::findParam(info, t.param)) {
      std::string known;
      for (const auto& p : info.params) known += (known.empty() ? "" : ", ") + p.name;
      fail(origin, path, "pattern '" + info.id + "' has no parameter '" + t.param + "' (it has: " + known + ")");
    }
  }
  return t;
}

// One key's value for the track's kind, range-checked like the static document's fields.
void parseValue(scene::Track& tr, scene::TrackKey& key, const json& k, const std::string& origin,
                const std::string& kp, const scene::Scene& s) {
  if (tr.kind == TrackKind::Anchor) {
    checkKeys(k, origin, kp, {"t", "face", "barycentric"});
    if (!k.contains("face")) fail(origin, kp + ".face", "is required (anchor keys are face + barycentric)");
    const double f = number(k["face"], origin, kp + ".face");
    if (f != std::floor(f) || std::abs(f) > double(std::numeric_limits<int>::max()))
      fail(origin, kp + ".face", "must be a face index >= 0");
    key.anchor.face = surface::FaceId(f);
    if (k.contains("barycentric")) key.anchor.bary = vec3(k["barycentric"], origin, kp + ".barycentric");
    scene::Anchor a;  // the values as a placement's anchor has them (scene/validate.h)
    a.surface = key.anchor;
    try {
      scene::validate(a);
    } catch (Error& e) {
      e.under(kp);
      e.inFile(origin);
      throw;
    }
    return;
  }
  checkKeys(k, origin, kp, {"t", "value"});
  if (!k.contains("value")) fail(origin, kp + ".value", "is required");
  const json& v = k["value"];
  const std::string vp = kp + ".value";
  switch (tr.kind) {
    case TrackKind::Visible:
      if (!v.is_boolean()) fail(origin, vp, "must be true or false");
      key.value.x = v.get<bool>() ? 1 : 0;
      return;
    case TrackKind::CameraEye:
    case TrackKind::CameraTarget:
    case TrackKind::CameraUp:
      key.value = vec3(v, origin, vp);
      if (tr.kind == TrackKind::CameraUp && glm::length(key.value) <= 0) fail(origin, vp, "must not be zero");
      return;
    default: break;
  }
  key.value.x = number(v, origin, vp);
  const double x = key.value.x;
  if (tr.kind == TrackKind::Scale) {
    try {
      scene::validateScale(x);
    } catch (const Error& e) {
      fail(origin, vp, e.message());
    }
  }
  if (tr.kind == TrackKind::CameraFov && !(x > 1 && x < 170)) fail(origin, vp, "must be in (1, 170)");
  if (tr.kind == TrackKind::Param) {
    // A key's value is checked as the placement's own params.NAME is (scene/validate.h); the
    // values between keys of a count are rounded (animate/evaluate.cpp).
    const auto& placement = s.placements[std::size_t(tr.placement)];
    try {
      scene::validateParam(pattern::patternInfo(placement.pattern), tr.param, x);
    } catch (const Error& e) {
      fail(origin, vp, e.message());
    }
  }
}

}  // namespace

std::string trackTarget(const scene::Track& t) {
  const std::string p = "placements[" + std::to_string(t.placement) + "].";
  switch (t.kind) {
    case TrackKind::Param: return p + "params." + t.param;
    case TrackKind::Scale: return p + "scale";
    case TrackKind::Rotation: return p + "rotation_deg";
    case TrackKind::Anchor: return p + "anchor";
    case TrackKind::Visible: return p + "visible";
    case TrackKind::CameraEye: return "camera.eye";
    case TrackKind::CameraTarget: return "camera.target";
    case TrackKind::CameraUp: return "camera.up";
    case TrackKind::CameraFov: return "camera.fov_deg";
  }
  return "?";
}

scene::Animation animationFromJson(const json& j, const std::string& origin, const scene::Scene& s) {
  checkKeys(j, origin, "animation", {"duration", "tracks"});
  scene::Animation a;
  if (j.contains("duration")) {
    a.duration = number(j["duration"], origin, "animation.duration");
    if (!(a.duration > 0)) fail(origin, "animation.duration", "must be > 0 seconds");
  }
  if (!j.contains("tracks") || !j["tracks"].is_array()) fail(origin, "animation.tracks", "is required: an array of tracks");
  std::set<std::string> targets;
  for (std::size_t i = 0; i < j["tracks"].size(); ++i) {
    const json& tj = j["tracks"][i];
    const std::string path = "animation.tracks[" + std::to_string(i) + "]";
    checkKeys(tj, origin, path, {"target", "interpolation", "keys"});
    if (!tj.contains("target") || !tj["target"].is_string())
      fail(origin, path + ".target", std::string("is required: a string, one of ") + kTargets);
    const std::string target = tj["target"].get<std::string>();
    scene::Track tr = parseTarget(target, origin, path + ".target", s);
    if (!targets.insert(trackTarget(tr)).second)
      fail(origin, path + ".target", "'" + target + "' already has a track");
    if (tj.contains("interpolation")) {
      const json& m = tj["interpolation"];
      const std::string name = m.is_string() ? m.get<std::string>() : "";
      if (name == "step") tr.interpolation = scene::Interpolation::Step;
      else if (name == "linear") tr.interpolation = scene::Interpolation::Linear;
      else if (name == "smooth") tr.interpolation = scene::Interpolation::Smooth;
      else
        fail(origin, path + ".interpolation", "must be \"step\", \"linear\" or \"smooth\", got " + m.dump() +
                                                  didYouMean(name, {"step", "linear", "smooth"}));
      if (tr.kind == TrackKind::Visible && tr.interpolation != scene::Interpolation::Step)
        fail(origin, path + ".interpolation", "visibility is always \"step\"");
    }
    if (tr.kind == TrackKind::Visible) tr.interpolation = scene::Interpolation::Step;
    if (!tj.contains("keys") || !tj["keys"].is_array() || tj["keys"].empty())
      fail(origin, path + ".keys", "is required: an array of at least one key");
    for (std::size_t k = 0; k < tj["keys"].size(); ++k) {
      const json& kj = tj["keys"][k];
      const std::string kp = path + ".keys[" + std::to_string(k) + "]";
      if (!kj.is_object()) fail(origin, kp, "must be an object");
      scene::TrackKey key;
      if (!kj.contains("t")) fail(origin, kp + ".t", "is required (seconds)");
      key.t = number(kj["t"], origin, kp + ".t");
      if (key.t < 0) fail(origin, kp + ".t", "must be >= 0 seconds");
      if (!tr.keys.empty() && !(key.t > tr.keys.back().t))
        fail(origin, kp + ".t", "key times must increase (" + pattern::formatNumber(key.t) +
                                    " after " + pattern::formatNumber(tr.keys.back().t) + ")");
      parseValue(tr, key, kj, origin, kp, s);
      tr.keys.push_back(key);
    }
    a.tracks.push_back(std::move(tr));
  }
  return a;
}

json animationToJson(const scene::Animation& a) {
  json j;
  if (a.duration > 0) j["duration"] = a.duration;
  j["tracks"] = json::array();
  for (const auto& tr : a.tracks) {
    json tj;
    tj["target"] = trackTarget(tr);
    tj["interpolation"] = tr.interpolation == scene::Interpolation::Step     ? "step"
                          : tr.interpolation == scene::Interpolation::Linear ? "linear"
                                                                             : "smooth";
    tj["keys"] = json::array();
    for (const auto& k : tr.keys) {
      json kj = {{"t", k.t}};
      switch (tr.kind) {
        case TrackKind::Anchor:
          kj["face"] = k.anchor.face;
          kj["barycentric"] = {k.anchor.bary.x, k.anchor.bary.y, k.anchor.bary.z};
          break;
        case TrackKind::Visible: kj["value"] = k.value.x > 0.5; break;
        case TrackKind::CameraEye:
        case TrackKind::CameraTarget:
        case TrackKind::CameraUp: kj["value"] = {k.value.x, k.value.y, k.value.z}; break;
        default: kj["value"] = k.value.x;
      }
      tj["keys"].push_back(kj);
    }
    j["tracks"].push_back(tj);
  }
  return j;
}

}  // namespace jz::io

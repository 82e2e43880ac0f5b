#include "io/scene_json.h"

#include <algorithm>
#include <fstream>
#include <limits>
#include <set>
#include <sstream>

#include "core/closest_name.h"
#include "core/error.h"
#include "io/animation_json.h"
#include "io/atomic_file.h"
#include "io/look_json.h"
#include "io/mesh_io.h"
#include "io/output_set.h"
#include "io/svg_reader.h"
#include "pattern/pattern_registry.h"
#include "pattern/svg_pattern.h"

namespace jz::io {
namespace {

using nlohmann::json;

[[noreturn]] void fail(const std::string& origin, const std::string& key, const std::string& what) {
  throw Error(ErrorCode::InvalidArgument, origin + ": " + key + ": " + what);
}

void checkKeys(const json& j, const std::string& origin, const std::string& path,
               const std::set<std::string>& allowed) {
  if (!j.is_object()) fail(origin, path.empty() ? "(top level)" : path, "must be an object");
  for (const auto& [k, v] : j.items())
    if (!allowed.count(k)) {
      std::string known;
      for (const auto& a : allowed) known += (known.empty() ? "" : ", ") + a;
      fail(origin, (path.empty() ? "" : path + ".") + k,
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

Vec2 vec2(const json& j, const std::string& origin, const std::string& key) {
  if (!j.is_array() || j.size() != 2) fail(origin, key, "must be an array of 2 numbers");
  return {number(j[0], origin, key + "[0]"), number(j[1], origin, key + "[1]")};
}

Camera cameraFromJson(const json& j, const std::string& origin, const std::string& path = "camera") {
  checkKeys(j, origin, path, {"eye", "target", "up", "fov_deg", "width", "height", "near", "far"});
  Camera c;
  for (const char* req : {"eye", "target", "width", "height"})
    if (!j.contains(req)) fail(origin, path + "." + req, "is required");
  c.eye = vec3(j["eye"], origin, path + ".eye");
  c.target = vec3(j["target"], origin, path + ".target");
  if (j.contains("up")) c.up = vec3(j["up"], origin, path + ".up");
  if (j.contains("fov_deg")) c.fovYDeg = number(j["fov_deg"], origin, path + ".fov_deg");
  auto integer = [&](const char* k) {
    const double v = number(j[k], origin, path + "." + k);
    if (v != std::floor(v) || v < 16 || v > 16384)
      fail(origin, path + "." + k, "must be a whole number of pixels in [16, 16384]");
    return int(v);
  };
  c.width = integer("width");
  c.height = integer("height");
  if (j.contains("near")) c.nearPlane = number(j["near"], origin, path + ".near");
  if (j.contains("far")) c.farPlane = number(j["far"], origin, path + ".far");
  c.fitPlanes = !j.contains("near") && !j.contains("far");
  if (!(c.fovYDeg > 1 && c.fovYDeg < 170)) fail(origin, path + ".fov_deg", "must be in (1, 170)");
  if (!(c.nearPlane > 0 && c.farPlane > c.nearPlane))
    fail(origin, path + ".near", "must be > 0 and less than " + path + ".far");
  if (glm::length(c.eye - c.target) <= 0) fail(origin, path + ".eye", "must differ from camera.target");
  if (glm::length(glm::cross(c.target - c.eye, c.up)) <= 1e-12 * glm::length(c.target - c.eye))
    fail(origin, path + ".up", "must not be parallel to the view direction");
  return c;
}

scene::MirrorSpec mirrorFromJson(const json& j, const std::string& origin, const std::string& path) {
  checkKeys(j, origin, path, {"plane", "axis", "point", "normal"});
  scene::MirrorSpec m;
  if (j.contains("plane")) {
    if (!j["plane"].is_string()) fail(origin, path + ".plane", "must be \"auto\", \"principal\" or \"given\"");
    m.plane = j["plane"].get<std::string>();
  } else if (j.contains("normal")) {
    m.plane = "given";
  }
  if (m.plane != "auto" && m.plane != "principal" && m.plane != "given")
    fail(origin, path + ".plane", "must be \"auto\", \"principal\" or \"given\", got \"" + m.plane + "\"" +
                                      didYouMean(m.plane, {"auto", "principal", "given"}));
  if (j.contains("axis")) {
    if (m.plane != "principal") fail(origin, path + ".axis", "only goes with \"plane\": \"principal\"");
    const double a = number(j["axis"], origin, path + ".axis");
    if (a != 0 && a != 1 && a != 2) fail(origin, path + ".axis", "must be 0, 1 or 2 (0 = the axis of largest spread)");
    m.axis = int(a);
  }
  if (m.plane == "given") {
    if (!j.contains("point") || !j.contains("normal"))
      fail(origin, path, "a given plane needs \"point\": [x, y, z] and \"normal\": [x, y, z]");
    m.point = vec3(j["point"], origin, path + ".point");
    m.normal = vec3(j["normal"], origin, path + ".normal");
    if (!(glm::length(m.normal) > 0)) fail(origin, path + ".normal", "must not be zero");
  } else if (j.contains("point") || j.contains("normal")) {
    fail(origin, path + (j.contains("point") ? ".point" : ".normal"), "only goes with \"plane\": \"given\"");
  }
  return m;
}

scene::Anchor anchorFromJson(const json& a, const std::string& origin, const std::string& ap) {
  scene::Anchor out;
  checkKeys(a, origin, ap, {"pixel", "face", "barycentric"});
  if (a.contains("pixel") == a.contains("face"))
    fail(origin, ap, "needs either \"pixel\": [x, y] or \"face\" with \"barycentric\"");
  if (a.contains("pixel")) {
    if (a.contains("barycentric")) fail(origin, ap + ".barycentric", "only goes with \"face\"");
    const Vec2 px = vec2(a["pixel"], origin, ap + ".pixel");
    out.pixel = scene::PixelAnchor{px.x, px.y};
  } else {
    const double f = number(a["face"], origin, ap + ".face");
    if (f < 0 || f != std::floor(f) || f > double(std::numeric_limits<int>::max()))
      fail(origin, ap + ".face", "must be a face index >= 0");
    scene::SurfaceAnchor s;
    s.face = surface::FaceId(f);
    if (a.contains("barycentric")) s.bary = vec3(a["barycentric"], origin, ap + ".barycentric");
    if (s.bary.x < 0 || s.bary.y < 0 || s.bary.z < 0 ||
        std::abs(s.bary.x + s.bary.y + s.bary.z - 1) > 1e-6)
      fail(origin, ap + ".barycentric", "must be three weights >= 0 that sum to 1");
    out.surface = s;
  }
  return out;
}

// A curve drawn on the model: an array of points, each a pixel [x, y] (or {"pixel": [x, y]})
// or a surface point {"face": f, "barycentric": [...]}, all of one kind.
std::vector<scene::Anchor> curveFromJson(const json& c, const std::string& origin,
                                         const std::string& path, std::size_t minPoints) {
  if (!c.is_array() || c.size() < minPoints)
    fail(origin, path, "must be an array of at least " + std::to_string(minPoints) +
                           " points ([x, y] pixels or {\"face\", \"barycentric\"} surface points)");
  std::vector<scene::Anchor> out;
  for (std::size_t i = 0; i < c.size(); ++i) {
    const std::string ip = path + "[" + std::to_string(i) + "]";
    if (c[i].is_array()) {
      const Vec2 px = vec2(c[i], origin, ip);
      scene::Anchor a;
      a.pixel = scene::PixelAnchor{px.x, px.y};
      out.push_back(a);
    } else {
      out.push_back(anchorFromJson(c[i], origin, ip));
    }
    if (out.back().pixel.has_value() != out.front().pixel.has_value())
      fail(origin, ip, "mixes pixels and surface points: give every point of a curve the same way");
  }
  return out;
}

void regionFromJson(const json& r, scene::Placement& p, bool hasAnchor, const std::string& origin,
                    const std::string& path) {
  const std::string rp = path + ".region";
  checkKeys(r, origin, rp, {"mode", "k", "width", "curve", "boundary", "seed", "distance", "camera"});
  if (r.contains("mode")) {
    const std::string m = r["mode"].is_string() ? r["mode"].get<std::string>() : "";
    if (m != "circle" && m != "strip" && m != "boundary")
      fail(origin, rp + ".mode", "must be \"circle\", \"strip\" or \"boundary\", got " + r["mode"].dump() +
                                     didYouMean(m, {"circle", "strip", "boundary"}));
    p.region.mode = m;
  }
  const std::string& mode = p.region.mode;
  auto onlyWith = [&](const char* key, const char* m) {
    if (r.contains(key) && mode != m)
      fail(origin, rp + "." + key, std::string("only goes with \"mode\": \"") + m + "\"");
  };
  onlyWith("k", "circle");
  onlyWith("width", "strip");
  onlyWith("curve", "strip");
  onlyWith("boundary", "boundary");
  onlyWith("seed", "boundary");
  if (r.contains("camera")) {
    if (mode != "strip" && mode != "boundary")
      fail(origin, rp + ".camera", "only goes with \"mode\": \"strip\" or \"boundary\" (the camera of their pixels)");
    p.region.camera = cameraFromJson(r["camera"], origin, rp + ".camera");
  }
  if (r.contains("k")) {
    p.region.k = number(r["k"], origin, rp + ".k");
    if (!(p.region.k >= 1.0 && p.region.k <= 10.0)) fail(origin, rp + ".k", "must be in [1, 10]");
  }
  if (r.contains("distance")) {
    const std::string d = r["distance"].is_string() ? r["distance"].get<std::string>() : "";
    if (d != "euclidean" && d != "geodesic")
      fail(origin, rp + ".distance", "must be \"euclidean\" or \"geodesic\", got " + r["distance"].dump() +
                                         didYouMean(d, {"euclidean", "geodesic"}));
    if (mode == "boundary") fail(origin, rp + ".distance", "does not go with mode boundary (the boundary decides the region)");
    p.region.distance = d;
  }
  if (mode == "strip") {
    if (!r.contains("curve")) fail(origin, rp + ".curve", "is required for mode strip: the central line's points");
    if (!r.contains("width")) fail(origin, rp + ".width", "is required for mode strip: the strip's width w_g (model units)");
    p.region.curve = curveFromJson(r["curve"], origin, rp + ".curve", 2);
    p.region.width = number(r["width"], origin, rp + ".width");
    if (!(p.region.width > 0)) fail(origin, rp + ".width", "must be > 0");
    if (!hasAnchor) p.anchor = p.region.curve.front();
  }
  if (mode == "boundary") {
    if (!r.contains("boundary")) fail(origin, rp + ".boundary", "is required for mode boundary: the closed curve's points");
    p.region.boundary = curveFromJson(r["boundary"], origin, rp + ".boundary", 3);
    if (r.contains("seed")) {
      if (hasAnchor) fail(origin, rp + ".seed", "give either the seed or the placement's anchor (they are the same point)");
      p.anchor = anchorFromJson(r["seed"], origin, rp + ".seed");
    } else if (!hasAnchor) {
      fail(origin, rp + ".seed", "is required for mode boundary: a point inside the boundary");
    }
  }
}

scene::Placement placementFromJson(const json& j, const std::string& origin, const std::string& path) {
  checkKeys(j, origin, path, {"pattern", "params", "points", "anchor", "scale", "rotation_deg", "region", "svg", "mirror"});
  scene::Placement p;
  if (!j.contains("pattern") || !j["pattern"].is_string())
    fail(origin, path + ".pattern", "is required and must be a pattern id string");
  p.pattern = j["pattern"].get<std::string>();
  try {
    (void)pattern::patternInfo(p.pattern);
  } catch (const Error& e) {
    fail(origin, path + ".pattern", e.what());
  }
  if (j.contains("params")) {
    if (!j["params"].is_object()) fail(origin, path + ".params", "must be an object");
    const pattern::PatternInfo& info = pattern::patternInfo(p.pattern);
    for (const auto& [k, v] : j["params"].items()) {
      p.params[k] = number(v, origin, path + ".params." + k);
      // A count given as 7.5 is a mistake, not a request for 8.
      const pattern::ParamSpec* spec = pattern::findParam(info, k);
      if (spec && spec->integer && p.params[k] != std::floor(p.params[k]))
        fail(origin, path + ".params." + k,
             "must be a whole number (it is a count), got " + pattern::formatNumber(p.params[k]));
    }
    try {
      (void)pattern::resolveParams(p.pattern, p.params);
    } catch (const Error& e) {
      fail(origin, path + ".params", e.what());
    }
  }
  if (j.contains("svg")) {
    if (!j["svg"].is_string() || j["svg"].get<std::string>().empty())
      fail(origin, path + ".svg", "must be the path of an SVG file (relative to the scene's folder)");
    if (p.pattern != pattern::kSvgPatternId) fail(origin, path + ".svg", "only goes with \"pattern\": \"svg\"");
    p.svg = j["svg"].get<std::string>();
  } else if (p.pattern == pattern::kSvgPatternId) {
    fail(origin, path + ".svg", "is required for \"pattern\": \"svg\": the design file");
  }
  if (j.contains("mirror")) p.mirror = mirrorFromJson(j["mirror"], origin, path + ".mirror");
  if (j.contains("points")) {
    if (!j["points"].is_array()) fail(origin, path + ".points", "must be an array of [x, y]");
    for (std::size_t i = 0; i < j["points"].size(); ++i)
      p.points.push_back(vec2(j["points"][i], origin, path + ".points[" + std::to_string(i) + "]"));
  }
  if (j.contains("anchor")) p.anchor = anchorFromJson(j["anchor"], origin, path + ".anchor");
  if (j.contains("scale")) {
    p.scale = number(j["scale"], origin, path + ".scale");
    if (!(p.scale > 0)) fail(origin, path + ".scale", "must be > 0");
  }
  if (j.contains("rotation_deg")) p.rotationDeg = number(j["rotation_deg"], origin, path + ".rotation_deg");
  if (j.contains("region")) regionFromJson(j["region"], p, j.contains("anchor"), origin, path);
  if (!p.anchor.pixel && !p.anchor.surface) fail(origin, path + ".anchor", "is required");
  if (!p.points.empty() && p.region.mode == "strip")
    fail(origin, path + ".points", "does not go with region mode strip: the curve is the central line");
  if (!p.points.empty() && p.region.mode == "boundary")
    fail(origin, path + ".points", "does not go with region mode boundary: the boundary is the region");
  return p;
}

}  // namespace

scene::Scene sceneFromJson(const json& j, const std::string& origin) {
  checkKeys(j, origin, "", {"version", "mesh", "camera", "placements", "look", "animation"});
  scene::Scene s;
  if (j.contains("look")) s.look = lookFromJson(j["look"], origin);
  if (j.contains("version") && (!j["version"].is_number_integer() || j["version"].get<int>() != 1))
    fail(origin, "version", "must be 1");
  if (!j.contains("mesh") || !j["mesh"].is_string() || j["mesh"].get<std::string>().empty())
    fail(origin, "mesh", "is required: the path of the base mesh");
  s.meshPath = j["mesh"].get<std::string>();
  if (!j.contains("camera")) fail(origin, "camera", "is required");
  s.camera = cameraFromJson(j["camera"], origin);
  if (j.contains("placements")) {
    if (!j["placements"].is_array()) fail(origin, "placements", "must be an array");
    for (std::size_t i = 0; i < j["placements"].size(); ++i)
      s.placements.push_back(placementFromJson(j["placements"][i], origin, "placements[" + std::to_string(i) + "]"));
  }
  auto inView = [&](const std::optional<scene::PixelAnchor>& px, const std::string& key) {
    if (px && (px->x < 0 || px->y < 0 || px->x >= s.camera.width || px->y >= s.camera.height))
      fail(origin, key,
           "lies outside the camera's " + std::to_string(s.camera.width) + "x" +
               std::to_string(s.camera.height) + " viewport");
  };
  for (std::size_t i = 0; i < s.placements.size(); ++i) {
    const std::string pp = "placements[" + std::to_string(i) + "]";
    const scene::RegionSpec& r = s.placements[i].region;
    const bool anchorFromCurve = r.mode == "strip" && !r.curve.empty() && s.placements[i].anchor == r.curve.front();
    if (!anchorFromCurve) inView(s.placements[i].anchor.pixel, pp + ".anchor.pixel");
    for (std::size_t k = 0; k < r.curve.size(); ++k)
      inView(r.curve[k].pixel, pp + ".region.curve[" + std::to_string(k) + "]");
    for (std::size_t k = 0; k < r.boundary.size(); ++k)
      inView(r.boundary[k].pixel, pp + ".region.boundary[" + std::to_string(k) + "]");
  }
  if (j.contains("animation")) s.animation = animationFromJson(j["animation"], origin, s);
  return s;
}

json cameraToJson(const Camera& c) {
  json j = {{"eye", {c.eye.x, c.eye.y, c.eye.z}},
            {"target", {c.target.x, c.target.y, c.target.z}},
            {"up", {c.up.x, c.up.y, c.up.z}},
            {"fov_deg", c.fovYDeg},
            {"width", c.width},
            {"height", c.height}};
  if (!c.fitPlanes) j["near"] = c.nearPlane, j["far"] = c.farPlane;  // else fitted where drawn
  return j;
}

json surfaceAnchorToJson(const scene::SurfaceAnchor& a) {
  return {{"face", a.face}, {"barycentric", {a.bary.x, a.bary.y, a.bary.z}}};
}

json sceneToJson(const scene::Scene& s) {
  json j;
  j["version"] = 1;
  j["mesh"] = s.meshPath.generic_string();
  j["camera"] = cameraToJson(s.camera);
  j["placements"] = json::array();
  for (const auto& p : s.placements) {
    json pj;
    pj["pattern"] = p.pattern;
    pj["params"] = json::object();
    for (const auto& [k, v] : p.params) pj["params"][k] = v;
    if (!p.points.empty()) {
      pj["points"] = json::array();
      for (const Vec2& q : p.points) pj["points"].push_back({q.x, q.y});
    }
    if (p.anchor.pixel)
      pj["anchor"] = {{"pixel", {p.anchor.pixel->x, p.anchor.pixel->y}}};
    else if (p.anchor.surface)
      pj["anchor"] = {{"face", p.anchor.surface->face},
                      {"barycentric", {p.anchor.surface->bary.x, p.anchor.surface->bary.y,
                                       p.anchor.surface->bary.z}}};
    pj["scale"] = p.scale;
    pj["rotation_deg"] = p.rotationDeg;
    pj["region"] = {{"mode", p.region.mode}};
    auto curveJson = [](const std::vector<scene::Anchor>& c) {
      json a = json::array();
      for (const auto& q : c)
        if (q.pixel)
          a.push_back({q.pixel->x, q.pixel->y});
        else
          a.push_back({{"face", q.surface->face},
                       {"barycentric", {q.surface->bary.x, q.surface->bary.y, q.surface->bary.z}}});
      return a;
    };
    if (p.region.mode == "circle") pj["region"]["k"] = p.region.k;
    if (p.region.mode == "strip") {
      pj["region"]["width"] = p.region.width;
      pj["region"]["curve"] = curveJson(p.region.curve);
    }
    if (p.region.mode == "boundary") pj["region"]["boundary"] = curveJson(p.region.boundary);
    if (p.region.camera) pj["region"]["camera"] = cameraToJson(*p.region.camera);
    if (!p.region.distance.empty()) pj["region"]["distance"] = p.region.distance;
    if (!p.svg.empty()) pj["svg"] = p.svg;
    if (p.mirror) {
      json mj{{"plane", p.mirror->plane}};
      if (p.mirror->plane == "principal") mj["axis"] = p.mirror->axis;
      if (p.mirror->plane == "given") {
        mj["point"] = {p.mirror->point.x, p.mirror->point.y, p.mirror->point.z};
        mj["normal"] = {p.mirror->normal.x, p.mirror->normal.y, p.mirror->normal.z};
      }
      pj["mirror"] = mj;
    }
    j["placements"].push_back(pj);
  }
  if (s.look != Look{}) j["look"] = lookToJson(s.look);
  if (!s.animation.empty()) j["animation"] = animationToJson(s.animation);
  return j;
}

namespace {

// nlohmann's DOM parser plus the key path of the value being read, so that an error the
// lexer finds (a number like 1e999 that overflows a double) names its key and line instead
// of escaping as an internal error.
class KeyPathSax {
 public:
  explicit KeyPathSax(json& out) : dom_(out, /*allow_exceptions=*/false) {}
  bool null() { return value() && dom_.null(); }
  bool boolean(bool v) { return value() && dom_.boolean(v); }
  bool number_integer(json::number_integer_t v) { return value() && dom_.number_integer(v); }
  bool number_unsigned(json::number_unsigned_t v) { return value() && dom_.number_unsigned(v); }
  bool number_float(json::number_float_t v, const json::string_t& s) { return value() && dom_.number_float(v, s); }
  bool string(json::string_t& v) { return value() && dom_.string(v); }
  bool binary(json::binary_t& v) { return value() && dom_.binary(v); }
  bool start_object(std::size_t n) {
    value();
    frames_.push_back({false, 0, {}});
    return dom_.start_object(n);
  }
  bool key(json::string_t& k) {
    frames_.back().key = k;
    return dom_.key(k);
  }
  bool end_object() {
    frames_.pop_back();
    return dom_.end_object();
  }
  bool start_array(std::size_t n) {
    value();
    frames_.push_back({true, 0, {}});
    return dom_.start_array(n);
  }
  bool end_array() {
    frames_.pop_back();
    return dom_.end_array();
  }
  bool parse_error(std::size_t position, const std::string& token, const nlohmann::detail::exception& e) {
    error = true;
    errorPosition = position;
    errorPath = path();
    errorToken = token;
    errorId = e.id;
    errorWhat = e.what();
    return false;
  }
  bool error = false;
  std::size_t errorPosition = 0;
  int errorId = 0;
  std::string errorPath, errorToken, errorWhat;

 private:
  struct Frame {
    bool array;
    std::size_t started;  // elements begun so far (arrays)
    std::string key;      // current key (objects)
  };
  bool value() {
    if (!frames_.empty() && frames_.back().array) ++frames_.back().started;
    return true;
  }
  // The path of the value being read; in an array whose next element failed to parse, the
  // index of that element.
  std::string path() const {
    std::string p;
    for (std::size_t i = 0; i < frames_.size(); ++i) {
      const Frame& f = frames_[i];
      if (f.array) {
        const bool top = i + 1 == frames_.size();
        // append, not "[" + string: GCC 12's -Wrestrict warns falsely on that form.
        p.append("[").append(std::to_string(top ? f.started : f.started - 1)).append("]");
      } else if (!f.key.empty()) {
        p += (p.empty() ? "" : ".") + f.key;
      }
    }
    return p;
  }
  nlohmann::detail::json_sax_dom_parser<json> dom_;
  std::vector<Frame> frames_;
};

}  // namespace

scene::Scene readScene(const std::filesystem::path& path) {
  const std::string name = path.string();
  std::string ext = path.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return char(std::tolower(c)); });
  if (ext == ".obj" || ext == ".ply" || ext == ".off" || ext == ".stl")
    throw Error(ErrorCode::InvalidArgument,
                name + ": expected a scene JSON, got a mesh (" + ext +
                    "); a scene names its mesh in \"mesh\" (see README, Scene files)");
  std::error_code ec;
  if (!std::filesystem::exists(path, ec)) throw Error(ErrorCode::IoError, name + ": no such file");
  std::ifstream f(path, std::ios::binary);
  if (!f) throw Error(ErrorCode::IoError, name + ": cannot open scene file");
  const std::string text((std::istreambuf_iterator<char>(f)), std::istreambuf_iterator<char>());
  scene::Scene s = parseScene(text, name);
  loadSvgDesigns(s, path.parent_path(), name);
  return s;
}

scene::Scene parseScene(const std::string& text, const std::string& name) {
  json j;
  KeyPathSax sax(j);
  json::sax_parse(text, &sax);
  if (sax.error) {
    // nlohmann reports the byte offset; turn it into a line for the user.
    const std::size_t upto = std::min<std::size_t>(sax.errorPosition, text.size());
    const long line = 1 + std::count(text.begin(), text.begin() + long(upto), '\n');
    const std::string where = name + ":" + std::to_string(line) + ": ";
    if (sax.errorId == 406)  // number overflow
      throw Error(ErrorCode::ParseError, where + (sax.errorPath.empty() ? "" : sax.errorPath + ": ") +
                                             "number '" + sax.errorToken + "' overflows a double");
    throw Error(ErrorCode::ParseError, where + "invalid JSON" +
                                           (sax.errorPath.empty() ? "" : " at " + sax.errorPath) + " (" +
                                           sax.errorWhat + ")");
  }
  return sceneFromJson(j, name);
}

void loadSvgDesigns(scene::Scene& s, const std::filesystem::path& sceneDir, const std::string& origin) {
  for (std::size_t i = 0; i < s.placements.size(); ++i) {
    scene::Placement& p = s.placements[i];
    if (p.svg.empty()) continue;
    const std::filesystem::path file = std::filesystem::path(p.svg).is_absolute() ? std::filesystem::path(p.svg) : sceneDir / p.svg;
    try {
      p.svgDesign = std::make_shared<const pattern::SvgDesign>(readSvgDesign(file));
    } catch (const Error& e) {
      throw Error(e.code(), origin + ": placements[" + std::to_string(i) + "].svg: " + e.what());
    }
  }
}

void writeScene(const std::filesystem::path& path, const scene::Scene& s) {
  writeTextAtomically(path, sceneToJson(s).dump(2) + "\n");
}

std::filesystem::path resolveMeshPath(const std::filesystem::path& sceneFile, const scene::Scene& s) {
  if (s.meshPath.is_absolute()) return s.meshPath;
  return sceneFile.parent_path() / s.meshPath;
}

std::filesystem::path existingMeshPath(const std::filesystem::path& sceneFile, const scene::Scene& s) {
  const std::filesystem::path p = resolveMeshPath(sceneFile, s);
  std::error_code ec;
  if (std::filesystem::exists(p, ec)) return p;
  std::vector<std::string> meshes;  // the folder's mesh files, for "did you mean"
  for (const auto& e : std::filesystem::directory_iterator(p.parent_path().empty() ? "." : p.parent_path(), ec))
    if (isReadableMeshExtension(lowerExtension(e.path()))) meshes.push_back(e.path().filename().string());
  std::sort(meshes.begin(), meshes.end());
  throw Error(ErrorCode::IoError, sceneFile.string() + ": mesh: \"" + s.meshPath.string() + "\": no such file (tried " +
                                      std::filesystem::absolute(p).lexically_normal().string() + ")" +
                                      didYouMean(p.filename().string(), meshes));
}

Look resolveLook(const std::filesystem::path& sceneFile, const scene::Scene& s) {
  Look look = s.look;
  if (!look.background.empty() && look.background.is_relative())
    look.background = sceneFile.parent_path() / look.background;
  return look;
}

}  // namespace jz::io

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
#include "io/json_reader.h"
#include "io/look_json.h"
#include "io/mesh_io.h"
#include "io/output_set.h"
#include "io/svg_reader.h"
#include "pattern/svg_design.h"
#include "scene/validate.h"

namespace jz::io {
namespace {

using nlohmann::json;

std::string stringOr(const json& j, const std::string& otherwise = {}) {
  return j.is_string() ? j.get<std::string>() : otherwise;
}

// The scene's camera (under = ""), or a drawn region's own (under = "region").
Camera cameraFromJson(const json& j, const JsonWhere& w, const std::string& under = {}) {
  const std::string path = (under.empty() ? "" : under + ".") + "camera";
  checkKeys(j, w, path, {"eye", "target", "up", "fov_deg", "width", "height", "near", "far"});
  Camera c;
  for (const char* req : {"eye", "target", "width", "height"})
    if (!j.contains(req)) fail(w, path + "." + req, "is required");
  c.eye = vec3(j["eye"], w, path + ".eye");
  c.target = vec3(j["target"], w, path + ".target");
  if (j.contains("up")) c.up = vec3(j["up"], w, path + ".up");
  if (j.contains("fov_deg")) c.fovYDeg = number(j["fov_deg"], w, path + ".fov_deg");
  auto pixels = [&](const char* k) {
    const double v = number(j[k], w, path + "." + k);
    // A whole number that fits an int; its range is scene::validate's.
    if (v != std::floor(v) || v < 0 || v > 1e9)
      fail(w, path + "." + k, "must be a whole number of pixels in [16, 16384]");
    return int(v);
  };
  c.width = pixels("width");
  c.height = pixels("height");
  if (j.contains("near")) c.nearPlane = number(j["near"], w, path + ".near");
  if (j.contains("far")) c.farPlane = number(j["far"], w, path + ".far");
  c.fitPlanes = !j.contains("near") && !j.contains("far");
  try {
    scene::validate(c);
  } catch (Error& e) {
    rethrow(w, e, under);
  }
  return c;
}

scene::MirrorSpec mirrorFromJson(const json& j, const JsonWhere& w, const std::string& path) {
  checkKeys(j, w, path, {"plane", "axis", "point", "normal"});
  scene::MirrorSpec m;
  const std::string planes = "must be \"auto\", \"principal\" or \"given\"";
  if (j.contains("plane")) {
    if (!j["plane"].is_string()) fail(w, path + ".plane", planes);
    const auto kind = scene::mirrorPlaneNamed(j["plane"].get<std::string>());
    if (!kind)
      fail(w, path + ".plane", planes + ", got \"" + j["plane"].get<std::string>() + "\"" +
                                  didYouMean(j["plane"].get<std::string>(), {"auto", "principal", "given"}));
    m.plane = *kind;
  } else if (j.contains("normal")) {
    m.plane = scene::MirrorPlaneKind::Given;
  }
  const bool given = m.plane == scene::MirrorPlaneKind::Given;
  if (j.contains("axis")) {
    if (m.plane != scene::MirrorPlaneKind::Principal) fail(w, path + ".axis", "only goes with \"plane\": \"principal\"");
    const double a = number(j["axis"], w, path + ".axis");
    m.axis = a == std::floor(a) && std::abs(a) < 1e9 ? int(a) : -1;  // scene::validate says which are allowed
  }
  if (given) {
    if (!j.contains("point") || !j.contains("normal"))
      fail(w, path, "a given plane needs \"point\": [x, y, z] and \"normal\": [x, y, z]");
    m.point = vec3(j["point"], w, path + ".point");
    m.normal = vec3(j["normal"], w, path + ".normal");
  } else if (j.contains("point") || j.contains("normal")) {
    fail(w, path + (j.contains("point") ? ".point" : ".normal"), "only goes with \"plane\": \"given\"");
  }
  return m;
}

scene::Anchor anchorFromJson(const json& a, const JsonWhere& w, const std::string& ap) {
  scene::Anchor out;
  checkKeys(a, w, ap, {"pixel", "face", "barycentric"});
  if (a.contains("pixel") == a.contains("face"))
    fail(w, ap, "needs either \"pixel\": [x, y] or \"face\" with \"barycentric\"");
  if (a.contains("pixel")) {
    if (a.contains("barycentric")) fail(w, ap + ".barycentric", "only goes with \"face\"");
    const Vec2 px = vec2(a["pixel"], w, ap + ".pixel");
    out.pixel = scene::PixelAnchor{px.x, px.y};
  } else {
    const double f = number(a["face"], w, ap + ".face");
    // A whole number that fits an int; its sign is scene::validate's.
    if (f != std::floor(f) || std::abs(f) > double(std::numeric_limits<int>::max()))
      fail(w, ap + ".face", "must be a face index >= 0");
    scene::SurfaceAnchor s;
    s.face = surface::FaceId(f);
    if (a.contains("barycentric")) s.bary = vec3(a["barycentric"], w, ap + ".barycentric");
    out.surface = s;
  }
  // The values (weights that sum to 1, ...) as for an anchor made in code, named where the
  // file has them (a boundary's seed is the placement's anchor).
  try {
    scene::validate(out);
  } catch (Error& e) {
    rethrow(w, e, ap);
  }
  return out;
}

// A curve drawn on the model: an array of points, each a pixel [x, y] (or {"pixel": [x, y]})
// or a surface point {"face": f, "barycentric": [...]}; scene::validate checks how many and
// that they are of one kind.
std::vector<scene::Anchor> curveFromJson(const json& c, const JsonWhere& w, const std::string& path,
                                         std::size_t minPoints) {
  if (!c.is_array())
    fail(w, path, "must be an array of at least " + std::to_string(minPoints) +
                     " points ([x, y] pixels or {\"face\", \"barycentric\"} surface points)");
  std::vector<scene::Anchor> out;
  for (std::size_t i = 0; i < c.size(); ++i) {
    const std::string ip = path + "[" + std::to_string(i) + "]";
    if (c[i].is_array()) {
      const Vec2 px = vec2(c[i], w, ip);
      scene::Anchor a;
      a.pixel = scene::PixelAnchor{px.x, px.y};
      out.push_back(a);
    } else {
      out.push_back(anchorFromJson(c[i], w, ip));
    }
  }
  return out;
}

// The region's keys: which go with which mode, and those a mode needs; the values are
// scene::validate's.
void regionFromJson(const json& r, scene::Placement& p, bool hasAnchor, const JsonWhere& w) {
  const std::string rp = "region";
  checkKeys(r, w, rp, {"mode", "k", "width", "curve", "boundary", "seed", "distance", "camera"});
  if (r.contains("mode")) {
    const std::string name = stringOr(r["mode"]);
    const auto mode = scene::regionModeNamed(name);
    if (!mode)
      fail(w, rp + ".mode", "must be \"circle\", \"strip\" or \"boundary\", got " + r["mode"].dump() +
                               didYouMean(name, {"circle", "strip", "boundary"}));
    p.region.mode = *mode;
  }
  const scene::RegionMode mode = p.region.mode;
  auto onlyWith = [&](const char* key, scene::RegionMode m) {
    if (r.contains(key) && mode != m)
      fail(w, rp + "." + key, "only goes with \"mode\": \"" + std::string(scene::toString(m)) + "\"");
  };
  onlyWith("k", scene::RegionMode::Circle);
  onlyWith("width", scene::RegionMode::Strip);
  onlyWith("curve", scene::RegionMode::Strip);
  onlyWith("boundary", scene::RegionMode::Boundary);
  onlyWith("seed", scene::RegionMode::Boundary);
  if (r.contains("camera")) {
    if (mode == scene::RegionMode::Circle)
      fail(w, rp + ".camera", "only goes with \"mode\": \"strip\" or \"boundary\" (the camera of their pixels)");
    p.region.camera = cameraFromJson(r["camera"], w, rp);
  }
  if (r.contains("k")) p.region.k = number(r["k"], w, rp + ".k");
  if (r.contains("distance")) {
    const std::string name = stringOr(r["distance"]);
    const auto d = scene::regionDistanceNamed(name);
    if (!d)
      fail(w, rp + ".distance", "must be \"euclidean\" or \"geodesic\", got " + r["distance"].dump() +
                                   didYouMean(name, {"euclidean", "geodesic"}));
    p.region.distance = *d;
  }
  if (mode == scene::RegionMode::Strip) {
    if (!r.contains("curve")) fail(w, rp + ".curve", "is required for mode strip: the central line's points");
    if (!r.contains("width")) fail(w, rp + ".width", "is required for mode strip: the strip's width w_g (model units)");
    p.region.curve = curveFromJson(r["curve"], w, rp + ".curve", 2);
    p.region.width = number(r["width"], w, rp + ".width");
    if (!hasAnchor && !p.region.curve.empty()) p.anchor = p.region.curve.front();
  }
  if (mode == scene::RegionMode::Boundary) {
    if (!r.contains("boundary")) fail(w, rp + ".boundary", "is required for mode boundary: the closed curve's points");
    p.region.boundary = curveFromJson(r["boundary"], w, rp + ".boundary", 3);
    if (r.contains("seed")) {
      if (hasAnchor) fail(w, rp + ".seed", "give either the seed or the placement's anchor (they are the same point)");
      p.anchor = anchorFromJson(r["seed"], w, rp + ".seed");
    } else if (!hasAnchor) {
      fail(w, rp + ".seed", "is required for mode boundary: a point inside the boundary");
    }
  }
}

// Placement i: the file's shape here, its values by scene::validate (with the camera, for
// pixels), the same checks a placement made in code passes.
scene::Placement placementFromJson(const json& j, const JsonWhere& w, const Camera& camera) {
  checkKeys(j, w, "", {"pattern", "params", "points", "anchor", "scale", "rotation_deg", "region", "svg", "mirror"});
  scene::Placement p;
  if (!j.contains("pattern") || !j["pattern"].is_string())
    fail(w, "pattern", "is required and must be a pattern id string");
  p.pattern = j["pattern"].get<std::string>();
  if (j.contains("params")) {
    if (!j["params"].is_object()) fail(w, "params", "must be an object");
    for (const auto& [k, v] : j["params"].items()) p.params[k] = number(v, w, "params." + k);
  }
  if (j.contains("svg")) {
    if (!j["svg"].is_string() || j["svg"].get<std::string>().empty())
      fail(w, "svg", "must be the path of an SVG file (relative to the scene's folder)");
    p.svg = j["svg"].get<std::string>();
  }
  if (j.contains("mirror")) p.mirror = mirrorFromJson(j["mirror"], w, "mirror");
  if (j.contains("points")) {
    if (!j["points"].is_array()) fail(w, "points", "must be an array of [x, y]");
    for (std::size_t i = 0; i < j["points"].size(); ++i)
      p.points.push_back(vec2(j["points"][i], w, "points[" + std::to_string(i) + "]"));
  }
  if (j.contains("anchor")) p.anchor = anchorFromJson(j["anchor"], w, "anchor");
  if (j.contains("scale")) p.scale = number(j["scale"], w, "scale");
  if (j.contains("rotation_deg")) p.rotationDeg = number(j["rotation_deg"], w, "rotation_deg");
  if (j.contains("region")) regionFromJson(j["region"], p, j.contains("anchor"), w);
  if (!p.anchor.pixel && !p.anchor.surface) fail(w, "anchor", "is required");
  try {
    (void)scene::validate(p, &camera);
  } catch (Error& e) {
    rethrow(w, e);
  }
  return p;
}

}  // namespace

scene::Scene sceneFromJson(const json& j, const std::string& origin) {
  const JsonWhere top{origin, std::nullopt};
  checkKeys(j, top, "", {"version", "mesh", "camera", "placements", "look", "animation"});
  scene::Scene s;
  if (j.contains("look")) s.look = lookFromJson(j["look"], origin);
  if (j.contains("version") && (!j["version"].is_number_integer() || j["version"].get<int>() != 1))
    fail(top, "version", "must be 1");
  if (!j.contains("mesh") || !j["mesh"].is_string() || j["mesh"].get<std::string>().empty())
    fail(top, "mesh", "is required: the path of the base mesh");
  s.meshPath = j["mesh"].get<std::string>();
  if (!j.contains("camera")) fail(top, "camera", "is required");
  s.camera = cameraFromJson(j["camera"], top);
  if (j.contains("placements")) {
    if (!j["placements"].is_array()) fail(top, "placements", "must be an array");
    for (std::size_t i = 0; i < j["placements"].size(); ++i)
      s.placements.push_back(placementFromJson(j["placements"][i], JsonWhere{origin, i}, s.camera));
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
    pj["region"] = {{"mode", std::string(scene::toString(p.region.mode))}};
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
    if (p.region.mode == scene::RegionMode::Circle) pj["region"]["k"] = p.region.k;
    if (p.region.mode == scene::RegionMode::Strip) {
      pj["region"]["width"] = p.region.width;
      pj["region"]["curve"] = curveJson(p.region.curve);
    }
    if (p.region.mode == scene::RegionMode::Boundary) pj["region"]["boundary"] = curveJson(p.region.boundary);
    if (p.region.camera) pj["region"]["camera"] = cameraToJson(*p.region.camera);
    if (p.region.distance != scene::RegionDistance::ModeDefault)
      pj["region"]["distance"] = std::string(scene::toString(p.region.distance));
    if (!p.svg.empty()) pj["svg"] = p.svg;
    if (p.mirror) {
      json mj{{"plane", std::string(scene::toString(p.mirror->plane))}};
      if (p.mirror->plane == scene::MirrorPlaneKind::Principal) mj["axis"] = p.mirror->axis;
      if (p.mirror->plane == scene::MirrorPlaneKind::Given) {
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
    ErrorContext where;
    where.origin = name;
    where.line = std::size_t(1 + std::count(text.begin(), text.begin() + long(upto), '\n'));
    if (sax.errorId == 406) {  // number overflow
      where.key = sax.errorPath;
      throw Error(ErrorCode::ParseError, "number '" + sax.errorToken + "' overflows a double", std::move(where));
    }
    throw Error(ErrorCode::ParseError,
                "invalid JSON" + (sax.errorPath.empty() ? "" : " at " + sax.errorPath) + " (" + sax.errorWhat + ")",
                std::move(where));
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
      ErrorContext c;
      c.origin = origin;
      c.placement = PlacementRef{i, false, {}};
      c.key = "svg";
      throw Error(e.code(), e.what(), std::move(c));  // the design's own error, in the scene's context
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

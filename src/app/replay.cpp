#include "app/replay.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <set>
#include <sstream>

#include <nlohmann/json.hpp>

#include "core/error.h"
#include "io/json_reader.h"

namespace jz::app {
namespace {

using nlohmann::json;

// j[key], a number that must be there.
double numberAt(const json& j, const std::string& key, const io::JsonWhere& w, const std::string& path) {
  return io::number(io::required(j, w, path, key), w, path + "." + key);
}

Vec2 point(const json& j, const std::string& key, const io::JsonWhere& w, const std::string& path) {
  if (!j.contains(key) || !j[key].is_array() || j[key].size() != 2 || !j[key][0].is_number() ||
      !j[key][1].is_number())
    fail(w, path + "." + key, "must be [x, y] in pixels");
  return {j[key][0].get<double>(), j[key][1].get<double>()};
}

int button(const json& j, const io::JsonWhere& w, const std::string& path) {
  if (!j.contains("button")) return 0;
  const std::string b = j["button"].is_string() ? j["button"].get<std::string>() : "";
  if (b == "left") return 0;
  if (b == "right") return 1;
  if (b == "middle") return 2;
  fail(w, path + ".button", "must be \"left\", \"middle\" or \"right\"");
}

int mods(const json& j, const io::JsonWhere& w, const std::string& path) {
  if (!j.contains("mods")) return 0;
  if (!j["mods"].is_array()) fail(w, path + ".mods", "must be a list such as [\"ctrl\"]");
  int m = 0;
  for (const auto& s : j["mods"]) {
    const std::string v = s.is_string() ? s.get<std::string>() : "";
    if (v == "shift") m |= kModShift;
    else if (v == "ctrl") m |= kModCtrl;
    else if (v == "alt") m |= kModAlt;
    else fail(w, path + ".mods", "unknown modifier (known: shift, ctrl, alt)");
  }
  return m;
}

// A stroke event's "points": at least two [x, y] pixels.
std::vector<Vec2> strokePixels(const json& e, const io::JsonWhere& w, const std::string& path) {
  if (!e.contains("points") || !e["points"].is_array() || e["points"].size() < 2)
    fail(w, path + ".points", "must be a list of at least two [x, y] pixels");
  std::vector<Vec2> pts;
  for (std::size_t k = 0; k < e["points"].size(); ++k) {
    const json& q = e["points"][k];
    if (!q.is_array() || q.size() != 2 || !q[0].is_number() || !q[1].is_number())
      fail(w, path + ".points[" + std::to_string(k) + "]", "must be [x, y] in pixels");
    pts.push_back({q[0].get<double>(), q[1].get<double>()});
  }
  return pts;
}

// s's button pressed at along.front(), moved through the rest of along and released there.
void pressedAlong(ReplayStep s, const std::vector<Vec2>& along, std::vector<ReplayStep>& out) {
  using K = ReplayStep::Kind;
  s.kind = K::Move;
  s.pos = along.front();
  out.push_back(s);
  s.kind = K::Down;
  out.push_back(s);
  for (std::size_t k = 1; k < along.size(); ++k) {
    s.kind = K::Move;
    s.pos = along[k];
    out.push_back(s);
  }
  s.kind = K::Up;
  out.push_back(s);
}

// A pointer event (move, down, up, click, drag, wheel) as its steps; false for another type.
bool pointerEvent(const json& e, const std::string& type, const io::JsonWhere& w, const std::string& path,
                  std::vector<ReplayStep>& out) {
  using K = ReplayStep::Kind;
  ReplayStep s;
  if (type == "move") {
    checkKeys(e, w, path, {"type", "x", "y", "mods"});
    s.kind = K::Move;
    s.pos = {numberAt(e, "x", w, path), numberAt(e, "y", w, path)};
    s.mods = mods(e, w, path);
    out.push_back(s);
  } else if (type == "down" || type == "up") {
    checkKeys(e, w, path, {"type", "button", "mods"});
    s.kind = type == "down" ? K::Down : K::Up;
    s.button = button(e, w, path);
    s.mods = mods(e, w, path);
    out.push_back(s);
  } else if (type == "click") {
    checkKeys(e, w, path, {"type", "x", "y", "button", "mods"});
    s.pos = {numberAt(e, "x", w, path), numberAt(e, "y", w, path)};
    s.button = button(e, w, path);
    s.mods = mods(e, w, path);
    for (K k : {K::Move, K::Down, K::Up}) {
      s.kind = k;
      out.push_back(s);
    }
  } else if (type == "drag") {
    checkKeys(e, w, path, {"type", "from", "to", "steps", "button", "mods"});
    const Vec2 from = point(e, "from", w, path), to = point(e, "to", w, path);
    const int steps = e.contains("steps") ? int(numberAt(e, "steps", w, path)) : 10;
    if (steps < 1 || steps > 10000) fail(w, path + ".steps", "must be in [1, 10000]");
    std::vector<Vec2> along;
    for (int k = 0; k <= steps; ++k) along.push_back(from + (to - from) * (double(k) / steps));
    s.button = button(e, w, path);
    s.mods = mods(e, w, path);
    pressedAlong(s, along, out);
  } else if (type == "stroke") {
    checkKeys(e, w, path, {"type", "points", "button", "mods"});
    const std::vector<Vec2> pts = strokePixels(e, w, path);
    // As a hand moves: at most 8 pixels a frame along each segment.
    std::vector<Vec2> along{pts.front()};
    for (std::size_t k = 1; k < pts.size(); ++k) {
      const int n = std::max(1, int(std::ceil(glm::length(pts[k] - pts[k - 1]) / 8.0)));
      for (int j = 1; j <= n; ++j) along.push_back(pts[k - 1] + (pts[k] - pts[k - 1]) * (double(j) / n));
    }
    s.button = button(e, w, path);
    s.mods = mods(e, w, path);
    pressedAlong(s, along, out);
  } else if (type == "wheel") {
    checkKeys(e, w, path, {"type", "x", "y", "dy", "mods"});
    s.kind = K::Wheel;
    s.pos = {numberAt(e, "x", w, path), numberAt(e, "y", w, path)};
    s.wheel = numberAt(e, "dy", w, path);
    s.mods = mods(e, w, path);
    out.push_back(s);
  } else {
    return false;
  }
  return true;
}

// A key, widget, timing, screenshot or window event as its step; false for another type.
bool otherEvent(const json& e, const std::string& type, const io::JsonWhere& w, const std::string& path,
                std::vector<ReplayStep>& out) {
  using K = ReplayStep::Kind;
  ReplayStep s;
  if (type == "key") {
    checkKeys(e, w, path, {"type", "key", "mods"});
    if (!e.contains("key") || !e["key"].is_string() || e["key"].get<std::string>().empty())
      fail(w, path + ".key", "is required: a key name such as \"z\" or \"delete\"");
    s.kind = K::Key;
    s.name = e["key"].get<std::string>();
    s.mods = mods(e, w, path);
    out.push_back(s);
  } else if (type == "slider" || type == "button") {
    checkKeys(e, w, path, {"type", "label", "value"});
    if (!e.contains("label") || !e["label"].is_string())
      fail(w, path + ".label", "is required: the widget's label");
    s.kind = type == "slider" ? K::Slider : K::Button;
    s.name = e["label"].get<std::string>();
    if (type == "slider") s.value = numberAt(e, "value", w, path);
    out.push_back(s);
  } else if (type == "text") {
    checkKeys(e, w, path, {"type", "text"});
    if (!e.contains("text") || !e["text"].is_string())
      fail(w, path + ".text", "is required: the characters to type");
    s.kind = K::Text;
    s.name = e["text"].get<std::string>();
    out.push_back(s);
  } else if (type == "wait") {
    checkKeys(e, w, path, {"type", "frames"});
    s.kind = K::Wait;
    s.frames = e.contains("frames") ? int(numberAt(e, "frames", w, path)) : 1;
    if (s.frames < 1) fail(w, path + ".frames", "must be >= 1");
    out.push_back(s);
  } else if (type == "idle") {
    checkKeys(e, w, path, {"type", "seconds"});
    s.kind = K::Idle;
    s.seconds = numberAt(e, "seconds", w, path);
    if (!(s.seconds > 0 && s.seconds <= 600)) fail(w, path + ".seconds", "must be in (0, 600]");
    out.push_back(s);
  } else if (type == "screenshot") {
    checkKeys(e, w, path, {"type", "path"});
    if (!e.contains("path") || !e["path"].is_string() || e["path"].get<std::string>().empty())
      fail(w, path + ".path", "is required: the PNG file to write");
    s.kind = K::Screenshot;
    s.name = e["path"].get<std::string>();
    out.push_back(s);
  } else if (type == "export") {
    checkKeys(e, w, path, {"type", "path", "live"});
    if (!e.contains("path") || !e["path"].is_string() || e["path"].get<std::string>().empty())
      fail(w, path + ".path", "is required: the mesh file to write");
    if (e.contains("live") && !e["live"].is_boolean()) fail(w, path + ".live", "must be true or false");
    s.kind = K::Export;
    s.name = e["path"].get<std::string>();
    s.live = e.value("live", false);
    out.push_back(s);
  } else if (type == "resize") {
    checkKeys(e, w, path, {"type", "width", "height"});
    s.kind = K::Resize;
    const double width = numberAt(e, "width", w, path), height = numberAt(e, "height", w, path);
    if (!(width >= 64 && width <= 8192 && width == std::floor(width)))
      fail(w, path + ".width", "must be a whole number in [64, 8192]");
    if (!(height >= 64 && height <= 8192 && height == std::floor(height)))
      fail(w, path + ".height", "must be a whole number in [64, 8192]");
    s.width = int(width);
    s.height = int(height);
    out.push_back(s);
  } else {
    return false;
  }
  return true;
}

}  // namespace

std::vector<ReplayStep> parseReplay(const std::string& text, const std::string& origin) {
  const io::JsonWhere w(origin, std::nullopt, ErrorCode::ParseError);
  json root;
  try {
    root = json::parse(text);
  } catch (const json::parse_error& e) {
    throw Error(ErrorCode::ParseError, origin + ": " + e.what());
  }
  if (!root.is_object() || !root.contains("events") || !root["events"].is_array())
    fail(w, "events", "is required: a list of input events");
  std::vector<ReplayStep> out;
  for (std::size_t i = 0; i < root["events"].size(); ++i) {
    const json& e = root["events"][i];
    const std::string path = "events[" + std::to_string(i) + "]";
    if (!e.is_object() || !e.contains("type") || !e["type"].is_string())
      fail(w, path + ".type", "is required (move, down, up, click, drag, stroke, wheel, key, slider, button, text, wait, idle, screenshot, export, resize)");
    const std::string type = e["type"].get<std::string>();
    if (!pointerEvent(e, type, w, path, out) && !otherEvent(e, type, w, path, out))
      fail(w, path + ".type",
           "unknown '" + type +
               "' (known: move, down, up, click, drag, stroke, wheel, key, slider, button, text, wait, idle, screenshot, export, resize)");
  }
  return out;
}

std::vector<ReplayStep> readReplay(const std::filesystem::path& path) {
  std::ifstream f(path, std::ios::binary);
  if (!f) throw Error(ErrorCode::IoError, path.string() + ": cannot read the replay file");
  std::ostringstream os;
  os << f.rdbuf();
  return parseReplay(os.str(), path.string());
}

}  // namespace jz::app

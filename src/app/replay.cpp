#include "app/replay.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <set>
#include <sstream>

#include <nlohmann/json.hpp>

#include "core/error.h"

namespace jz::app {
namespace {

using nlohmann::json;

[[noreturn]] void fail(const std::string& origin, const std::string& path, const std::string& what) {
  throw Error(ErrorCode::ParseError, origin + ": " + path + ": " + what);
}

double number(const json& j, const std::string& key, const std::string& origin,
              const std::string& path) {
  if (!j.contains(key)) fail(origin, path + "." + key, "is required");
  if (!j[key].is_number()) fail(origin, path + "." + key, "must be a number");
  return j[key].get<double>();
}

Vec2 point(const json& j, const std::string& key, const std::string& origin, const std::string& path) {
  if (!j.contains(key) || !j[key].is_array() || j[key].size() != 2 || !j[key][0].is_number() ||
      !j[key][1].is_number())
    fail(origin, path + "." + key, "must be [x, y] in pixels");
  return {j[key][0].get<double>(), j[key][1].get<double>()};
}

int button(const json& j, const std::string& origin, const std::string& path) {
  if (!j.contains("button")) return 0;
  const std::string b = j["button"].is_string() ? j["button"].get<std::string>() : "";
  if (b == "left") return 0;
  if (b == "right") return 1;
  if (b == "middle") return 2;
  fail(origin, path + ".button", "must be \"left\", \"middle\" or \"right\"");
}

int mods(const json& j, const std::string& origin, const std::string& path) {
  if (!j.contains("mods")) return 0;
  if (!j["mods"].is_array()) fail(origin, path + ".mods", "must be a list such as [\"ctrl\"]");
  int m = 0;
  for (const auto& s : j["mods"]) {
    const std::string v = s.is_string() ? s.get<std::string>() : "";
    if (v == "shift") m |= kModShift;
    else if (v == "ctrl") m |= kModCtrl;
    else if (v == "alt") m |= kModAlt;
    else fail(origin, path + ".mods", "unknown modifier (known: shift, ctrl, alt)");
  }
  return m;
}

void checkKeys(const json& j, const std::set<std::string>& allowed, const std::string& origin,
               const std::string& path) {
  for (auto it = j.begin(); it != j.end(); ++it)
    if (!allowed.count(it.key())) fail(origin, path + "." + it.key(), "unknown key");
}

// A pointer event (move, down, up, click, drag, wheel) as its steps; false for another type.
bool pointerEvent(const json& e, const std::string& type, const std::string& origin, const std::string& path,
                  std::vector<ReplayStep>& out) {
  using K = ReplayStep::Kind;
  ReplayStep s;
  if (type == "move") {
    checkKeys(e, {"type", "x", "y", "mods"}, origin, path);
    s.kind = K::Move;
    s.pos = {number(e, "x", origin, path), number(e, "y", origin, path)};
    s.mods = mods(e, origin, path);
    out.push_back(s);
  } else if (type == "down" || type == "up") {
    checkKeys(e, {"type", "button", "mods"}, origin, path);
    s.kind = type == "down" ? K::Down : K::Up;
    s.button = button(e, origin, path);
    s.mods = mods(e, origin, path);
    out.push_back(s);
  } else if (type == "click") {
    checkKeys(e, {"type", "x", "y", "button", "mods"}, origin, path);
    s.pos = {number(e, "x", origin, path), number(e, "y", origin, path)};
    s.button = button(e, origin, path);
    s.mods = mods(e, origin, path);
    for (K k : {K::Move, K::Down, K::Up}) {
      s.kind = k;
      out.push_back(s);
    }
  } else if (type == "drag") {
    checkKeys(e, {"type", "from", "to", "steps", "button", "mods"}, origin, path);
    const Vec2 from = point(e, "from", origin, path), to = point(e, "to", origin, path);
    const int steps = e.contains("steps") ? int(number(e, "steps", origin, path)) : 10;
    if (steps < 1 || steps > 10000) fail(origin, path + ".steps", "must be in [1, 10000]");
    s.button = button(e, origin, path);
    s.mods = mods(e, origin, path);
    s.kind = K::Move;
    s.pos = from;
    out.push_back(s);
    s.kind = K::Down;
    out.push_back(s);
    for (int k = 1; k <= steps; ++k) {
      s.kind = K::Move;
      s.pos = from + (to - from) * (double(k) / steps);
      out.push_back(s);
    }
    s.kind = K::Up;
    out.push_back(s);
  } else if (type == "stroke") {
    checkKeys(e, {"type", "points", "button", "mods"}, origin, path);
    if (!e.contains("points") || !e["points"].is_array() || e["points"].size() < 2)
      fail(origin, path + ".points", "must be a list of at least two [x, y] pixels");
    std::vector<Vec2> pts;
    for (std::size_t k = 0; k < e["points"].size(); ++k) {
      const json& q = e["points"][k];
      if (!q.is_array() || q.size() != 2 || !q[0].is_number() || !q[1].is_number())
        fail(origin, path + ".points[" + std::to_string(k) + "]", "must be [x, y] in pixels");
      pts.push_back({q[0].get<double>(), q[1].get<double>()});
    }
    s.button = button(e, origin, path);
    s.mods = mods(e, origin, path);
    s.kind = K::Move;
    s.pos = pts.front();
    out.push_back(s);
    s.kind = K::Down;
    out.push_back(s);
    // As a hand moves: at most 8 pixels a frame along each segment.
    for (std::size_t k = 1; k < pts.size(); ++k) {
      const int n = std::max(1, int(std::ceil(glm::length(pts[k] - pts[k - 1]) / 8.0)));
      for (int j = 1; j <= n; ++j) {
        s.kind = K::Move;
        s.pos = pts[k - 1] + (pts[k] - pts[k - 1]) * (double(j) / n);
        out.push_back(s);
      }
    }
    s.kind = K::Up;
    out.push_back(s);
  } else if (type == "wheel") {
    checkKeys(e, {"type", "x", "y", "dy", "mods"}, origin, path);
    s.kind = K::Wheel;
    s.pos = {number(e, "x", origin, path), number(e, "y", origin, path)};
    s.wheel = number(e, "dy", origin, path);
    s.mods = mods(e, origin, path);
    out.push_back(s);
  } else {
    return false;
  }
  return true;
}

// A key, widget, timing, screenshot or window event as its step; false for another type.
bool otherEvent(const json& e, const std::string& type, const std::string& origin, const std::string& path,
                std::vector<ReplayStep>& out) {
  using K = ReplayStep::Kind;
  ReplayStep s;
  if (type == "key") {
    checkKeys(e, {"type", "key", "mods"}, origin, path);
    if (!e.contains("key") || !e["key"].is_string() || e["key"].get<std::string>().empty())
      fail(origin, path + ".key", "is required: a key name such as \"z\" or \"delete\"");
    s.kind = K::Key;
    s.name = e["key"].get<std::string>();
    s.mods = mods(e, origin, path);
    out.push_back(s);
  } else if (type == "slider" || type == "button") {
    checkKeys(e, {"type", "label", "value"}, origin, path);
    if (!e.contains("label") || !e["label"].is_string())
      fail(origin, path + ".label", "is required: the widget's label");
    s.kind = type == "slider" ? K::Slider : K::Button;
    s.name = e["label"].get<std::string>();
    if (type == "slider") s.value = number(e, "value", origin, path);
    out.push_back(s);
  } else if (type == "text") {
    checkKeys(e, {"type", "text"}, origin, path);
    if (!e.contains("text") || !e["text"].is_string())
      fail(origin, path + ".text", "is required: the characters to type");
    s.kind = K::Text;
    s.name = e["text"].get<std::string>();
    out.push_back(s);
  } else if (type == "wait") {
    checkKeys(e, {"type", "frames"}, origin, path);
    s.kind = K::Wait;
    s.frames = e.contains("frames") ? int(number(e, "frames", origin, path)) : 1;
    if (s.frames < 1) fail(origin, path + ".frames", "must be >= 1");
    out.push_back(s);
  } else if (type == "idle") {
    checkKeys(e, {"type", "seconds"}, origin, path);
    s.kind = K::Idle;
    s.seconds = number(e, "seconds", origin, path);
    if (!(s.seconds > 0 && s.seconds <= 600)) fail(origin, path + ".seconds", "must be in (0, 600]");
    out.push_back(s);
  } else if (type == "screenshot") {
    checkKeys(e, {"type", "path"}, origin, path);
    if (!e.contains("path") || !e["path"].is_string() || e["path"].get<std::string>().empty())
      fail(origin, path + ".path", "is required: the PNG file to write");
    s.kind = K::Screenshot;
    s.name = e["path"].get<std::string>();
    out.push_back(s);
  } else if (type == "export") {
    checkKeys(e, {"type", "path", "live"}, origin, path);
    if (!e.contains("path") || !e["path"].is_string() || e["path"].get<std::string>().empty())
      fail(origin, path + ".path", "is required: the mesh file to write");
    if (e.contains("live") && !e["live"].is_boolean()) fail(origin, path + ".live", "must be true or false");
    s.kind = K::Export;
    s.name = e["path"].get<std::string>();
    s.live = e.value("live", false);
    out.push_back(s);
  } else if (type == "resize") {
    checkKeys(e, {"type", "width", "height"}, origin, path);
    s.kind = K::Resize;
    const double w = number(e, "width", origin, path), h = number(e, "height", origin, path);
    if (!(w >= 64 && w <= 8192 && w == std::floor(w))) fail(origin, path + ".width", "must be a whole number in [64, 8192]");
    if (!(h >= 64 && h <= 8192 && h == std::floor(h))) fail(origin, path + ".height", "must be a whole number in [64, 8192]");
    s.width = int(w);
    s.height = int(h);
    out.push_back(s);
  } else {
    return false;
  }
  return true;
}

}  // namespace

std::vector<ReplayStep> parseReplay(const std::string& text, const std::string& origin) {
  json root;
  try {
    root = json::parse(text);
  } catch (const json::parse_error& e) {
    throw Error(ErrorCode::ParseError, origin + ": " + e.what());
  }
  if (!root.is_object() || !root.contains("events") || !root["events"].is_array())
    fail(origin, "events", "is required: a list of input events");
  std::vector<ReplayStep> out;
  for (std::size_t i = 0; i < root["events"].size(); ++i) {
    const json& e = root["events"][i];
    const std::string path = "events[" + std::to_string(i) + "]";
    if (!e.is_object() || !e.contains("type") || !e["type"].is_string())
      fail(origin, path + ".type", "is required (move, down, up, click, drag, stroke, wheel, key, slider, button, text, wait, idle, screenshot, export, resize)");
    const std::string type = e["type"].get<std::string>();
    if (!pointerEvent(e, type, origin, path, out) && !otherEvent(e, type, origin, path, out))
      fail(origin, path + ".type",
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

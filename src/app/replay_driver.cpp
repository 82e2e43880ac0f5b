#include "app/replay_driver.h"

#include <map>

#include "core/error.h"

namespace jz::app {

int keyFromName(const std::string& name) {
  if (name.size() == 1 && ((name[0] >= 'a' && name[0] <= 'z') || (name[0] >= '0' && name[0] <= '9')))
    return name[0];
  static const std::map<std::string, int> named = {
      {"delete", kKeyDelete}, {"backspace", kKeyBackspace}, {"home", kKeyHome},
      {"escape", kKeyEscape}, {"enter", kKeyEnter},         {"f1", kKeyF1}, {"space", ' '}};
  const auto it = named.find(name);
  if (it == named.end())
    throw Error(ErrorCode::ParseError, "replay: unknown key '" + name +
                                           "' (known: a-z, 0-9, delete, backspace, home, escape, enter, f1, space)");
  return it->second;
}

ReplayDriver::ReplayDriver(std::vector<ReplayStep> steps, const Vec2& startMouse)
    : steps_(steps.begin(), steps.end()) {
  held_.mouse = startMouse;
}

std::optional<double> ReplayDriver::takeIdle() {
  if (waitFrames_ != 0 || steps_.empty() || steps_.front().kind != ReplayStep::Kind::Idle) return std::nullopt;
  const double s = steps_.front().seconds;
  steps_.pop_front();
  return s;
}

std::filesystem::path ReplayDriver::takeScreenshot() {
  std::filesystem::path p;
  std::swap(p, screenshot_);
  return p;
}

std::optional<ReplayDriver::ExportStep> ReplayDriver::takeExport() {
  std::optional<ExportStep> e;
  std::swap(e, export_);
  return e;
}

void ReplayDriver::expandWidgetStep(const ReplayStep& s, const Screen& screen) {
  using K = ReplayStep::Kind;
  const auto it = screen.widgets ? screen.widgets->find(s.name) : WidgetRects::const_iterator{};
  if (!screen.widgets || it == screen.widgets->end())
    throw Error(ErrorCode::InvalidArgument, "replay: no widget labelled '" + s.name + "' is on screen now");
  if (!isVisible(it->second)) {
    // Scrolled out of its panel: the wheel over the panel first, as a person would, then the
    // step again (the panels record where it is after each frame).
    if (++scrolls_ > kMaxScrolls)
      throw Error(ErrorCode::InvalidArgument, "replay: the widget labelled '" + s.name + "' cannot be scrolled into view");
    const WidgetRect& r = it->second;
    ReplayStep w;
    w.kind = K::Wheel;
    w.pos = Vec2(0.5 * (r.visibleMin.x + r.visibleMax.x), 0.5 * (r.visibleMin.y + r.visibleMax.y)) *
            Vec2(screen.scaleX, screen.scaleY);
    w.wheel = scrollTowards(r);
    steps_.push_front(s);
    steps_.push_front(w);
    return;
  }
  scrolls_ = 0;
  Vec2 at = s.kind == K::Slider ? sliderClickPoint(it->second, s.value, screen.grabMinSize)
                                : buttonClickPoint(it->second);
  at *= Vec2(screen.scaleX, screen.scaleY);
  ReplayStep m;
  m.kind = K::Move;
  m.pos = at;
  ReplayStep d = m, u = m;
  d.kind = K::Down;
  u.kind = K::Up;
  if (s.kind == K::Slider) {
    // The press sets the exact value (the click point only lands on a pixel's value).
    d.setsSlider = true;
    d.name = s.name;
    d.value = s.value;
  }
  steps_.push_front(u);
  steps_.push_front(d);
  steps_.push_front(m);
}

InputFrame ReplayDriver::next(const Screen& screen, const Hooks& hooks) {
  InputFrame in = held_;
  in.wheel = 0;
  in.keys.clear();
  in.sliderValue.reset();
  in.text.clear();
  if (waitFrames_ > 0) {
    --waitFrames_;
    return in;
  }
  using K = ReplayStep::Kind;
  while (!steps_.empty()) {
    const ReplayStep s = steps_.front();
    if (hooks.beforeStep) hooks.beforeStep(s);
    steps_.pop_front();
    if (s.kind == K::Slider || s.kind == K::Button) {
      expandWidgetStep(s, screen);
      continue;
    }
    in.mods = s.mods;
    switch (s.kind) {
      case K::Move: in.mouse = s.pos; break;
      case K::Down:
        in.down[s.button] = true;
        if (s.setsSlider) in.sliderValue = InputFrame::SliderValue{s.name, s.value};
        break;
      case K::Up: in.down[s.button] = false; break;
      case K::Wheel:
        in.mouse = s.pos;
        in.wheel = s.wheel;
        break;
      case K::Key: in.keys.push_back({keyFromName(s.name), s.mods}); break;
      case K::Text: in.text = s.name; break;
      case K::Wait: waitFrames_ = s.frames - 1; break;
      case K::Screenshot: screenshot_ = s.name; break;
      case K::Export: export_ = ExportStep{s.name, s.live}; break;
      case K::Resize:
        if (hooks.resize) hooks.resize(s.width, s.height);
        break;
      default: break;
    }
    break;
  }
  held_ = in;
  held_.wheel = 0;
  held_.keys.clear();
  held_.sliderValue.reset();
  held_.text.clear();
  return in;
}

}  // namespace jz::app

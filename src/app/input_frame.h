#pragma once
// One frame of input as the viewer's tools see it, whether it came from the window or from a
// replay file (app/replay.h): the cursor in framebuffer pixels, the buttons held, the modifier
// bits, wheel steps and the keys pressed. Keys are the viewer's own codes, so nothing past the
// window's edge (app/window_input.h) knows GLFW's.
#include <optional>
#include <string>
#include <vector>

#include "core/math.h"

namespace jz::app {

enum Mod : int { kModShift = 1, kModCtrl = 2, kModAlt = 4 };

/// A key: a lowercase letter, a digit or the space bar is its own character ('z', '0', ' ');
/// the rest are below.
enum Key : int {
  kKeyNone = 0,
  kKeyDelete = 256,
  kKeyBackspace,
  kKeyHome,
  kKeyEscape,
  kKeyEnter,
  kKeyF1,
};

struct KeyPress {
  int key = kKeyNone;  // a Key
  int mods = 0;        // Mod bits
};

struct InputFrame {
  Vec2 mouse{0};                         // framebuffer pixels
  bool down[3] = {false, false, false};  // left, right, middle (GLFW's numbering)
  int mods = 0;                          // Mod bits
  double wheel = 0;                      // steps, > 0 away from the user
  std::vector<KeyPress> keys;            // presses and repeats since the last frame
  /// A replay's "slider" step, on the frame its press takes hold of the slider: the exact
  /// value it names (a click can only land on a pixel's value).
  struct SliderValue {
    std::string label;
    double value = 0;
  };
  std::optional<SliderValue> sliderValue;
  std::string text;                      // characters typed (a replay's "text" step)
};

}  // namespace jz::app

#pragma once
// Scripted input for the viewer (`jianzhi view SCENE --replay events.json`): the same mouse,
// wheel and key input a person gives, one step per frame, so tests and benchmarks drive the
// real interaction code. Coordinates are framebuffer pixels (x = column, y = row from the
// top), the pixels of the scene camera's viewport.
//
//   {"events": [
//     {"type": "click", "x": 585, "y": 285},                       left click (move, press, release)
//     {"type": "drag", "from": [585, 285], "to": [600, 300], "steps": 10, "mods": ["ctrl"]},
//     {"type": "stroke", "points": [[585, 285], [600, 300], ...], "mods": []}  press at the
//                                                                   first, move through each
//                                                                   (at most 8 pixels a frame),
//                                                                   release at the last
//     {"type": "move", "x": 10, "y": 20},
//     {"type": "down", "button": "left"}, {"type": "up", "button": "left"},
//     {"type": "wheel", "x": 600, "y": 300, "dy": 1, "mods": ["ctrl"]},
//     {"type": "key", "key": "z", "mods": ["ctrl"]},
//     {"type": "slider", "label": "l_w", "value": 0.1},             clicks the panel's slider
//     {"type": "button", "label": "eye2"},                          clicks a panel button
//     {"type": "text", "text": "out.obj"},                          types into the field that
//                                                                   has the keyboard
//     {"type": "wait", "frames": 3},                                draws 3 frames
//     {"type": "idle", "seconds": 2},                               no input: the viewer
//                                                                   sleeps in the event wait
//     {"type": "screenshot", "path": "mid.png"},                    this frame as drawn, to a
//                                                                   PNG (a drag holds on)
//     {"type": "export", "path": "t1.obj", "live": true}            the cut mesh now: as File >
//   ]}                                                              Export writes it, or with
//                                                                   "live" the live mesh as cut
// Buttons: left, middle, right. Mods: shift, ctrl, alt. Keys: a-z, 0-9, delete, home,
// escape, enter, f1, space.
#include <filesystem>
#include <string>
#include <vector>

#include "app/input_frame.h"
#include "core/math.h"

namespace jz::app {

struct ReplayStep {
  enum class Kind { Move, Down, Up, Wheel, Key, Slider, Button, Text, Wait, Idle, Screenshot, Export, Resize };
  Kind kind = Kind::Wait;
  Vec2 pos{0};        // Move, Wheel
  int button = 0;     // Down, Up: 0 left, 1 right, 2 middle (GLFW's numbering)
  int mods = 0;       // Mod bits, held during this step
  double wheel = 0;   // Wheel: notches, > 0 away from the user
  std::string name;   // Key: key name; Slider, Button: widget label; Screenshot, Export: path; Text
  bool live = false;  // Export: the live mesh (not the document cut afresh)
  double value = 0;   // Slider; a Down that presses a slider: the value it is set to
  bool setsSlider = false;  // Down: the press of a "slider" step (name, value)
  int frames = 1;     // Wait
  double seconds = 0; // Idle
  int width = 0, height = 0;  // Resize: the window's new size, screen coordinates
};

/// Parses and expands a replay file into one step per frame. Throws jz::Error(IoError) if it
/// cannot be read, ParseError naming the file and key path ("events.json: events[2].x: must
/// be a number").
std::vector<ReplayStep> readReplay(const std::filesystem::path& path);
std::vector<ReplayStep> parseReplay(const std::string& text, const std::string& origin);

}  // namespace jz::app

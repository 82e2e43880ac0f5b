#pragma once
// The viewer's commands and the keys bound to them: what a key press means, apart from doing
// it, so the table is read and tested in one place. The main menu names the same commands.
#include "app/input_frame.h"

namespace jz::app {

enum class Command {
  None,
  Undo,            // Ctrl+Z
  Redo,            // Ctrl+Shift+Z, Ctrl+Y
  Save,            // Ctrl+S: to the scene's file, or ask for one
  SaveAs,          // Ctrl+Shift+S
  Open,            // Ctrl+O: a scene or a mesh
  Export,          // Ctrl+E
  PlayPause,       // Space: the timeline
  Quit,
  DeleteSelected,  // Delete, Backspace
  FrameAll,        // F, Home
  NamedView,       // 1-6: front, back, right, left, top, bottom
  SceneCamera,     // 0: the view back to the document's camera
  SetSceneCamera,  // Shift+C: the document's camera from the view
  ToggleMirror,    // M: of the selected placement, else of the next one
  StartStroke,     // D
  FinishStroke,    // Enter, while a region is drawn
  CancelStroke,    // Esc, while a region is drawn
  Deselect,        // Esc
};

struct CommandCall {
  Command command = Command::None;
  int view = 0;  // NamedView: 0..5 in the order above
};

/// The names of the views NamedView selects, in key order (ViewCamera::setNamedView).
extern const char* const kNamedViews[6];

/// What key press k does; drawing: a region is being drawn (Enter and Esc act on it).
CommandCall commandForKey(const KeyPress& k, bool drawing);

}  // namespace jz::app
